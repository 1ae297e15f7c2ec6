#pragma once
// What the window draws, apart from the window: the picture (offscreen, exactly as `lightlab
// render` draws it, again only when the state or the size changed), copied into the target; the
// lines over it (the probe's arrows, the lights); the panel; and the probe, pinned by Ctrl+click.
// The window (runView) drives it with GLFW's input; a test and a benchmark drive it on the
// headless context, with the panel's draw lists rendered offscreen.
#include "app/SceneView.h"
#include "core/Comparison.h"
#include "render/Framebuffer.h"
#include "render/Renderer.h"
#include "ui/ImGuiLayer.h"
#include "ui/Panel.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <string>

namespace lightlab::app {

// The halves of a comparison, each drawn in a framebuffer of its own (a viewport moved across
// would round the interpolated values differently on llvmpipe), then copied side by side.
struct Halves {
    std::optional<render::Framebuffer> side[2];
    int samples[2] = {1, 1};  // asked of each
};
// The labels of a comparison: a dark band as wide as the picture with NAME=A centred over the
// left half and NAME=B over the right (the value alone where the name does not fit), larger on a
// taller picture.
core::Image labelBand(const core::Comparison& comparison, int width, int height);
// The picture of a state into the bound framebuffer: the scene, or with a comparison its two
// halves, each exactly the picture of its own width, and their labels over the top.
void drawPicture(render::Renderer& renderer, const core::SceneState& state,
                 const std::optional<core::Comparison>& comparison, int width, int height, Halves& halves,
                 std::span<const glm::vec3> alsoDrawn = {});

// The window's frame: the scene view (a comparison in two halves where --compare asks), and the
// panel with the probe's text.
class WindowFrame : public SceneView {
public:
    // Needs a current OpenGL 3.3 core context for its whole life. `uiScale`: the interface's
    // scale outside presentation mode (--ui-scale, or the monitor's content scale).
    WindowFrame(std::optional<core::Comparison> comparison, float uiScale);

    // Presentation mode (F9, --present): the interface scaled for a room, so that the panel's
    // text is at least 1/40 of the window's height (PRESENT_TEXT_SHARE; 27 pixels at 1080 rows)
    // and never smaller than the monitor's scale gives; the lines over the picture thick
    // (presentLineWidth) and the probe's vectors labelled large. [ and ] scale the interface by
    // INTERFACE_STEP in either mode; leaving the mode restores the scale it had.
    void setPresenting(bool on) { mPresenting = on; }
    bool presenting() const { return mPresenting; }
    void scaleInterface(bool larger);
    // The interface's scale for a window `height` rows high, applied before the panel is drawn.
    float interfaceScale(int height) const;
    void fitInterface(int height);
    // The width of the lines over the picture: a figure's (2 pixels at 600 rows, --line-width),
    // in presentation mode at least presentLineWidth.
    float overlayLineWidth(const core::SceneState& state, int height) const;
    static float presentLineWidth(int height) { return std::max(4.0f, std::round(float(height) / 180.0f)); }
    static constexpr float PRESENT_TEXT_SHARE = 1.0f / 40.0f, INTERFACE_STEP = 1.25f;

    // The lines over the picture: the probe's arrows and the lights of the kinds the panel keeps,
    // in each half of a comparison, under its labels; the probe's vectors named at their tips.
    void overlay(const core::SceneState& state, int width, int height);
    // The panel and, with `keys`, the list of keys over it all (the window's ImGui input frame
    // begun first), `fresh`: not from an older layer (a screenshot); true when an edit changed the
    // state.
    bool panel(core::SceneState& state, int width, int height, bool panelShown = true, bool keys = false,
               bool fresh = false);
    // Instead of panel(): the panel's last layer again, where ui::ImGuiLayer::reuseLayer allows.
    bool reusePanel(double cursorX, double cursorY) { return mImGui.reuseLayer(cursorX, cursorY); }
    // Whether the panel on the screen may be older than the state: draw again within 100 ms.
    bool panelStale() const { return mImGui.stale(); }
    // SceneView's, with the probe's text in the panel too.
    std::string click(const core::SceneState& state, int width, int height, int x, int y);
    void followProbe(const core::SceneState& state, int width, int height);

    ui::Panel& panelWidgets() { return mPanel; }

    // A comparison's halves.
    int parts() const override { return mComparison ? 2 : 1; }
    PicturePart part(int width, int i) const override;
    core::SceneState partState(const core::SceneState& state, int i) const override;
    std::string partName(int i) const override { return mComparison ? mComparison->label(i == 1) : std::string(); }

private:
    void drawScene(const core::SceneState& state, int width, int height) override;
    // A comparison's halves are multisampled each, then copied into a plain picture.
    int offscreenSamples(const core::SceneState& state) const override { return mComparison ? 1 : state.samples; }

    std::optional<core::Comparison> mComparison;
    float mBaseScale = 1.0f, mFactor = 1.0f;  // the scale outside presentation mode, and [ and ]'s
    bool mPresenting = false;
    ui::ImGuiLayer mImGui;
    ui::Panel mPanel;
    Halves mHalves;
};

}  // namespace lightlab::app
