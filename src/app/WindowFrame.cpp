#include "app/WindowFrame.h"

#include "core/Gizmos.h"
#include "core/Text.h"
#include "ui/Label.h"

#include <algorithm>
#include <iostream>
#include <sstream>

namespace lightlab::app {

core::Image labelBand(const core::Comparison& comparison, int width, int height) {
    const int scale = std::max(1, height / 400), margin = 3 * scale;
    core::Image band(width, ui::labelHeight(scale) + 2 * margin);
    for (std::size_t i = 0; i < band.pixels.size(); i += 4) {
        band.pixels[i] = band.pixels[i + 1] = band.pixels[i + 2] = 48;
        band.pixels[i + 3] = 255;
    }
    for (bool right : {false, true}) {
        const int half = right ? core::rightWidth(width) : core::leftWidth(width), x0 = right ? core::leftWidth(width) : 0;
        std::string text = core::escaped(comparison.label(right));
        if (ui::labelWidth(text, scale) > half - 2 * margin)  // too long for its half: the value alone
            text = core::escaped(right ? comparison.rightText : comparison.leftText);
        ui::drawLabel(band, x0 + std::max(0, (half - ui::labelWidth(text, scale)) / 2), margin, text, scale, x0, x0 + half);
    }
    return band;
}

void drawPicture(render::Renderer& renderer, const core::SceneState& state,
                 const std::optional<core::Comparison>& comparison, int width, int height, Halves& halves) {
    if (!comparison) {
        renderer.render(state, width, height);
        return;
    }
    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    for (bool right : {false, true}) {
        const core::SceneState side = core::comparedSide(state, *comparison, right);
        const int w = right ? core::rightWidth(width) : core::leftWidth(width);
        std::optional<render::Framebuffer>& half = halves.side[right];
        if (!half || half->width() != w || half->height() != height) half.emplace(w, height);
        half->bind();
        renderer.render(side, w, height);
        glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
        half->copyInto(right ? core::leftWidth(width) : 0);
    }
    renderer.drawImageAtTop(labelBand(*comparison, width, height), height);
}


WindowFrame::WindowFrame(std::optional<core::Comparison> comparison, float uiScale)
    : mComparison(std::move(comparison)), mImGui(uiScale) {}

void WindowFrame::picture(const core::SceneState& state, int width, int height, GLuint target) {
    if (!mOffscreen || mOffscreen->width() != width || mOffscreen->height() != height) {
        mOffscreen.emplace(width, height);
        mDrawn.reset();
    }
    if (!pictureIsFor(state)) {
        mOffscreen->bind();
        try {
            drawPicture(mRenderer, state, mComparison, width, height, mHalves);
        } catch (const core::ParameterError& e) {  // the panel made one side invalid: the scene alone
            std::cerr << "lightlab: --compare " << e.what() << std::endl;
            mRenderer.render(state, width, height);
        }
        mDrawn = state;
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    if (target == 0) glDrawBuffer(GL_BACK);
    mOffscreen->copyInto(0);
}

void WindowFrame::overlay(const core::SceneState& state, int width, int height) {
    const unsigned kinds = mPanel.lightGizmos;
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

bool WindowFrame::panel(core::SceneState& state, int width, int height, bool panelShown, bool keys, bool fresh) {
    mImGui.beginFrame(width, height);
    const bool changed = panelShown && mPanel.draw(state);
    if (keys) ui::drawKeyHelp();
    mImGui.endFrame(fresh);
    return changed;
}

const core::Mesh& WindowFrame::meshOf(const core::SceneState& state) {
    const core::MeshParams params = core::meshParams(state);
    if (!mMesh || !(mMeshParams == params)) {
        mMesh = core::makeObjectMesh(params);
        mMeshParams = params;
    }
    return *mMesh;
}

core::SceneState shownAt(const core::SceneState& state, int width, int height) {
    core::SceneState shown = state;
    if (width >= core::MIN_SIZE && height >= core::MIN_SIZE) {
        shown.width = width;
        shown.height = height;
    }
    return shown;
}

std::string WindowFrame::probeText(const core::SceneState& state, int width, int height, int x, int y) {
    mProbedFor = state;
    std::ostringstream text;
    const auto px = mOffscreen->pixel(x, y);
    writeProbe(text, shownAt(state, width, height), meshOf(state), x, y, glm::vec3(px[0], px[1], px[2]));
    return text.str();
}

std::string WindowFrame::click(const core::SceneState& state, int width, int height, int x, int y) {
    mProbe = core::castPixel(meshOf(state), shownAt(state, width, height), x, y);
    std::string text = probeText(state, width, height, x, y);
    mPanel.setProbe(mProbe ? text : std::string());
    return text;
}

void WindowFrame::followProbe(const core::SceneState& state, int width, int height) {
    if (!mProbe || (mProbedFor && *mProbedFor == state)) return;
    const glm::vec4 clip = core::projectionMatrix(width, height, state.zoom) * core::viewMatrix(state.eye) *
                           glm::vec4(core::surfacePoint(state, *mProbe).position, 1.0f);
    const int x = int((clip.x / clip.w + 1.0f) * 0.5f * float(width));
    const int y = int((1.0f - clip.y / clip.w) * 0.5f * float(height));
    if (clip.w > 0.0f && x >= 0 && x < width && y >= 0 && y < height) mPanel.setProbe(probeText(state, width, height, x, y));
    else mProbedFor = state;  // out of the picture: the last text stays
}

}  // namespace lightlab::app
