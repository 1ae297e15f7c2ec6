#include "app/SceneView.h"

#include "app/Explain.h"
#include "core/Gizmos.h"

#include <iostream>
#include <sstream>

namespace lightlab::app {

void SceneView::drawScene(const core::SceneState& state, int width, int height) { mRenderer.render(state, width, height); }

void SceneView::picture(const core::SceneState& state, int width, int height, GLuint target) {
    if (!mOffscreen || mOffscreen->width() != width || mOffscreen->height() != height ||
        mOffscreenSamples != offscreenSamples(state)) {
        mOffscreenSamples = offscreenSamples(state);
        mOffscreen.emplace(width, height, mOffscreenSamples);
        mDrawn.reset();
    }
    if (!pictureIsFor(state)) {
        mOffscreen->bind();
        drawScene(state, width, height);
        mOffscreen->resolve(mRenderer.drawnRegion());
        mDrawn = state;
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    if (target == 0) render::drawToBackBuffer();
    mOffscreen->copyInto(0);
}

void SceneView::overlay(const core::SceneState& state, int width, int height, unsigned kinds) {
    if (!mProbe && kinds == 0) return;
    if (!mOverlay || !(*mOverlayFor == state) || mOverlayKinds != kinds || mOverlayProbe != bool(mProbe)) {
        core::Mesh lines = core::lightGizmos(state, kinds);
        if (mProbe) core::append(lines, core::probeArrows(state, *mProbe));
        mOverlay.emplace(lines);
        mOverlayFor = state;
        mOverlayKinds = kinds;
        mOverlayProbe = bool(mProbe);
    }
    mRenderer.drawOverlay(*mOverlay, state, width, height);
}

const core::Mesh& SceneView::meshOf(const core::SceneState& state) { return mMeshes.get(state); }

core::SceneState shownAt(const core::SceneState& state, int width, int height) {
    core::SceneState shown = state;
    if (width >= core::MIN_SIZE && height >= core::MIN_SIZE) {
        shown.width = width;
        shown.height = height;
    }
    return shown;
}

std::string SceneView::probeText(const core::SceneState& state, int width, int height, int x, int y) {
    mProbedFor = state;
    std::ostringstream text;
    const auto px = mOffscreen->pixel(x, y);
    writeProbe(text, shownAt(state, width, height), meshOf(state), x, y, glm::vec3(px[0], px[1], px[2]));
    return text.str();
}

std::string SceneView::click(const core::SceneState& state, int width, int height, int x, int y) {
    mProbe = core::castPixel(meshOf(state), shownAt(state, width, height), x, y);
    return probeText(state, width, height, x, y);
}

std::optional<std::string> SceneView::followProbe(const core::SceneState& state, int width, int height) {
    if (!mProbe || (mProbedFor && *mProbedFor == state)) return std::nullopt;
    const glm::vec4 clip = core::projectionMatrix(width, height, state.zoom) * core::viewMatrix(state.eye) *
                           glm::vec4(core::surfacePoint(state, *mProbe).position, 1.0f);
    const int x = int((clip.x / clip.w + 1.0f) * 0.5f * float(width));
    const int y = int((1.0f - clip.y / clip.w) * 0.5f * float(height));
    if (clip.w > 0.0f && x >= 0 && x < width && y >= 0 && y < height) return probeText(state, width, height, x, y);
    mProbedFor = state;  // out of the picture: the last text stays
    return std::nullopt;
}

}  // namespace lightlab::app
