#include "app/SceneView.h"

#include "app/Explain.h"
#include "core/Gizmos.h"
#include "core/Translate.h"

#include <iostream>
#include <sstream>

namespace lightlab::app {

void SceneView::drawScene(const core::SceneState& state, int width, int height) { mRenderer.render(state, width, height); }

void SceneView::picture(const core::SceneState& state, int targetWidth, int height, GLuint target) {
    const int width = sceneWidth(targetWidth);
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
    if (mAside > 0) {  // the columns aside in the scene's background (under the panel, and where it is resized)
        glViewport(0, 0, targetWidth, height);
        glClearColor(state.background.r, state.background.g, state.background.b, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    mOffscreen->copyInto(mAside);
}

int SceneView::partAt(int width, int x) const {
    for (int i = parts() - 1; i > 0; --i)
        if (x >= part(width, i).x0) return i;
    return 0;
}

void SceneView::overlay(const core::SceneState& state, int targetWidth, int height, unsigned kinds, float lineWidth) {
    if (!mProbe && kinds == 0) return;
    const int width = sceneWidth(targetWidth);
    for (int i = 0; i < parts(); ++i) {
        const bool probe = mProbe && mProbePart == i;
        Overlay& o = mOverlay[i];
        if (!probe && kinds == 0) continue;
        const PicturePart where = part(width, i);
        // The whole picture's state as it is (a frame copies nothing), a half's as its side.
        std::optional<core::SceneState> side;
        if (parts() > 1) side = partState(state, i);
        const core::SceneState& shown = side ? *side : state;
        if (!o.lines || !(*o.madeFor == shown) || o.kinds != kinds || o.probe != probe) {
            core::Mesh lines = core::lightGizmos(shown, kinds);
            if (probe) core::append(lines, core::probeArrows(shown, *mProbe));
            o.lines.emplace(lines);
            o.madeFor = shown;
            o.kinds = kinds;
            o.probe = probe;
        }
        mRenderer.drawOverlay(*o.lines, shown, where.width, height, lineWidth, mAside + where.x0);
    }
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
    const PicturePart where = part(width, mProbePart);
    const core::SceneState side = partState(state, mProbePart);
    std::ostringstream text;
    const std::string windowX = std::to_string(mAside + where.x0 + x), windowY = std::to_string(y);
    if (parts() > 1)
        text << core::fill(mProbePart == 0 ? core::tr("the left half, %s (the window's pixel %s, %s):")
                                           : core::tr("the right half, %s (the window's pixel %s, %s):"),
                           {partName(mProbePart), windowX, windowY})
             << "\n";
    else if (mAside > 0)
        text << core::fill(core::tr("the picture beside the panel (the window's pixel %s, %s):"), {windowX, windowY}) << "\n";
    const auto px = mOffscreen->pixel(where.x0 + x, y);
    writeProbe(text, shownAt(side, where.width, height), meshOf(side), x, y, glm::vec3(px[0], px[1], px[2]));
    return text.str();
}

std::string SceneView::click(const core::SceneState& state, int targetWidth, int height, int targetX, int y) {
    const int width = sceneWidth(targetWidth), x = std::clamp(targetX - mAside, 0, width - 1);
    mProbePart = partAt(width, x);
    const PicturePart where = part(width, mProbePart);
    const core::SceneState side = partState(state, mProbePart);
    mProbe = core::castPixel(meshOf(side), shownAt(side, where.width, height), x - where.x0, y);
    return probeText(state, width, height, x - where.x0, y);
}

std::optional<std::string> SceneView::followProbe(const core::SceneState& state, int targetWidth, int height) {
    const int width = sceneWidth(targetWidth);
    if (!mProbe || (mProbedFor && *mProbedFor == state)) return std::nullopt;
    const PicturePart where = part(width, mProbePart);
    const core::SceneState side = partState(state, mProbePart);
    const glm::vec4 clip = core::projectionMatrix(where.width, height, side.zoom) * core::viewMatrix(side.eye) *
                           glm::vec4(core::surfacePoint(side, *mProbe).position, 1.0f);
    const int x = int((clip.x / clip.w + 1.0f) * 0.5f * float(where.width));
    const int y = int((1.0f - clip.y / clip.w) * 0.5f * float(height));
    if (clip.w > 0.0f && x >= 0 && x < where.width && y >= 0 && y < height)
        return probeText(state, width, height, x, y);
    mProbedFor = state;  // out of the picture: the last text stays
    return std::nullopt;
}

}  // namespace lightlab::app
