#include "app/WindowFrame.h"

#include "app/VectorLabels.h"
#include "core/Gizmos.h"
#include "core/Text.h"
#include "ui/Label.h"

#include <algorithm>
#include <iostream>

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
                 const std::optional<core::Comparison>& comparison, int width, int height, Halves& halves,
                 std::span<const glm::vec3> alsoDrawn) {
    if (!comparison) {
        renderer.render(state, width, height, alsoDrawn);
        return;
    }
    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    for (bool right : {false, true}) {
        const core::SceneState side = core::comparedSide(state, *comparison, right);
        const int w = right ? core::rightWidth(width) : core::leftWidth(width);
        std::optional<render::Framebuffer>& half = halves.side[right];
        if (!half || half->width() != w || half->height() != height || halves.samples[right] != side.samples) {
            half.emplace(w, height, side.samples);
            halves.samples[right] = side.samples;
        }
        half->bind();
        renderer.render(side, w, height);
        half->resolve(renderer.drawnRegion());
        glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
        half->copyInto(right ? core::leftWidth(width) : 0);
    }
    renderer.drawImage(labelBand(*comparison, width, height), height);
}


WindowFrame::WindowFrame(std::optional<core::Comparison> comparison, float uiScale)
    : mComparison(std::move(comparison)), mBaseScale(uiScale), mImGui(uiScale) {}

void WindowFrame::scaleInterface(bool larger) {
    mFactor = std::clamp(larger ? mFactor * INTERFACE_STEP : mFactor / INTERFACE_STEP, 0.4f, 4.0f);
}

float WindowFrame::interfaceScale(int height) const {
    // ImGui's font is 13 pixels at scale 1.
    const float room = mPresenting ? std::max(mBaseScale, float(height) * PRESENT_TEXT_SHARE / 13.0f) : mBaseScale;
    return std::clamp(room * mFactor, 0.5f, 8.0f);
}

void WindowFrame::fitInterface(int height) {
    const float scale = interfaceScale(height);
    if (std::abs(scale - mImGui.scale()) < 1e-3f * scale) return;
    mImGui.setScale(scale);
    mPanel.rescaled();
}

float WindowFrame::overlayLineWidth(const core::SceneState& state, int height) const {
    const float figure = state.figureLineWidth();
    return mPresenting ? std::max(figure, presentLineWidth(height)) * std::min(mFactor, 2.0f) : figure;
}

void WindowFrame::drawScene(const core::SceneState& state, int width, int height) {
    try {
        drawPicture(renderer(), state, mComparison, width, height, mHalves);
    } catch (const core::ParameterError& e) {  // the panel made one side invalid: the scene alone
        std::cerr << "lightlab: --compare " << e.what() << std::endl;
        SceneView::drawScene(state, width, height);
    }
}

void WindowFrame::overlay(const core::SceneState& state, int width, int height) {
    SceneView::overlay(state, width, height, mPanel.lightGizmos, overlayLineWidth(state, height));
    if (const auto& hit = probeHit()) {
        // The vectors' names beside their tips, as `render --show-vectors` writes them, larger
        // in presentation mode.
        const PicturePart where = part(sceneWidth(width), probePart());
        const core::SceneState side = partState(state, probePart());
        const int scale = std::max(mPresenting ? 2 : 1, int(std::lround(float(height) / (mPresenting ? 270.0f : 300.0f))));
        for (const VectorLabel& label :
             placeVectorLabels(side, where.width, height, core::probeVectors(side, *hit), scale)) {
            const core::Image image = vectorLabelImage(label, scale);
            const int x = aside() + where.x0 + label.box.x - scale, top = label.box.y - scale;
            // Whole inside the part (a blit has no clipping of its own).
            if (x < aside() + where.x0 || top < 0 || x + image.width > aside() + where.x0 + where.width ||
                top + image.height > height)
                continue;
            renderer().drawImage(image, height, x, top);
        }
    }
    if (mComparison && (probed() || mPanel.lightGizmos))
        renderer().drawImage(labelBand(*mComparison, sceneWidth(width), height), height, aside());
}

PicturePart WindowFrame::part(int width, int i) const {
    if (!mComparison) return {0, width};
    return i == 0 ? PicturePart{0, core::leftWidth(width)} : PicturePart{core::leftWidth(width), core::rightWidth(width)};
}

core::SceneState WindowFrame::partState(const core::SceneState& state, int i) const {
    if (!mComparison) return state;
    try {
        return core::comparedSide(state, *mComparison, i == 1);
    } catch (const core::ParameterError&) {  // the panel made this side invalid: drawn as the scene alone
        return state;
    }
}

bool WindowFrame::panel(core::SceneState& state, int width, int height, bool panelShown, bool keys, bool fresh) {
    mImGui.beginFrame(width, height);
    const bool changed = panelShown && mPanel.draw(state);
    setAside(panelShown ? std::min(mPanel.width(), width * 3 / 5) : 0);
    if (keys) ui::drawKeyHelp();
    mImGui.endFrame(fresh);
    return changed;
}

std::string WindowFrame::click(const core::SceneState& state, int width, int height, int x, int y) {
    std::string text = SceneView::click(state, width, height, x, y);
    mPanel.setProbe(probed() ? text : std::string());
    return text;
}

void WindowFrame::followProbe(const core::SceneState& state, int width, int height) {
    if (auto text = SceneView::followProbe(state, width, height)) mPanel.setProbe(std::move(*text));
}

}  // namespace lightlab::app
