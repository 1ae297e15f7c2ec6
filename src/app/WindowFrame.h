#pragma once
// What the window draws, apart from the window: the picture (offscreen, exactly as `lightlab
// render` draws it, again only when the state or the size changed), copied into the target; the
// lines over it (the probe's arrows, the lights); the panel; and the probe, pinned by Ctrl+click.
// The window (runView) drives it with GLFW's input; a test and a benchmark drive it on the
// headless context, with the panel's draw lists rendered offscreen.
#include "core/Comparison.h"
#include "core/Mesh.h"
#include "core/RayCast.h"
#include "render/Framebuffer.h"
#include "render/GpuMesh.h"
#include "render/Renderer.h"
#include "ui/ImGuiLayer.h"
#include "ui/Panel.h"

#include <optional>
#include <string>

namespace lightlab::app {

// The halves of a comparison, each drawn in a framebuffer of its own (a viewport moved across
// would round the interpolated values differently on llvmpipe), then copied side by side.
struct Halves {
    std::optional<render::Framebuffer> side[2];
};
// The labels of a comparison: a dark band as wide as the picture with NAME=A centred over the
// left half and NAME=B over the right (the value alone where the name does not fit), larger on a
// taller picture.
core::Image labelBand(const core::Comparison& comparison, int width, int height);
// The picture of a state into the bound framebuffer: the scene, or with a comparison its two
// halves, each exactly the picture of its own width, and their labels over the top.
void drawPicture(render::Renderer& renderer, const core::SceneState& state,
                 const std::optional<core::Comparison>& comparison, int width, int height, Halves& halves);

class WindowFrame {
public:
    // Needs a current OpenGL 3.3 core context for its whole life.
    WindowFrame(std::optional<core::Comparison> comparison, float uiScale);

    // The picture for `state` at this size, copied into the draw framebuffer `target` (0: the
    // window's back buffer).
    void picture(const core::SceneState& state, int width, int height, GLuint target);
    // Whether the offscreen picture is the state's (nothing left to draw).
    bool pictureIsFor(const core::SceneState& state) const { return mDrawn && *mDrawn == state; }
    // The lines over the picture: the probe's arrows and the lights of the kinds the panel keeps.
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
    // Ctrl+click on pixel (x, y) from the top-left corner: pins a probe where the ray meets the
    // object (none on the background) and returns what `lightlab probe --at X,Y` prints there
    // for the state at this size. The picture must be the state's.
    std::string click(const core::SceneState& state, int width, int height, int x, int y);
    // After the state changed: the probe's text for the panel, where its point is now.
    void followProbe(const core::SceneState& state, int width, int height);
    bool probed() const { return mProbe.has_value(); }

    ui::Panel& panelWidgets() { return mPanel; }
    const render::Framebuffer& offscreen() const { return *mOffscreen; }

private:
    const core::Mesh& meshOf(const core::SceneState& state);
    std::string probeText(const core::SceneState& state, int width, int height, int x, int y);

    std::optional<core::Comparison> mComparison;
    render::Renderer mRenderer;
    ui::ImGuiLayer mImGui;
    ui::Panel mPanel;
    std::optional<render::Framebuffer> mOffscreen;
    Halves mHalves;
    std::optional<core::SceneState> mDrawn;  // the state the offscreen picture shows
    // The probe: a surface point (kept in object space, so it turns with the object).
    std::optional<core::RayHit> mProbe;
    std::optional<core::SceneState> mProbedFor;  // the state its text is for
    std::optional<core::Mesh> mMesh;             // the mesh its ray was cast on
    core::MeshParams mMeshParams;
    // The lines over the picture and what they were made for.
    std::optional<render::GpuMesh> mOverlay;
    std::optional<core::SceneState> mOverlayFor;
    unsigned mOverlayKinds = 0;
    bool mOverlayProbe = false;
};

// The state as the window shows it: its size is the framebuffer's (where that is a picture's size).
core::SceneState shownAt(const core::SceneState& state, int width, int height);

// What `lightlab probe --at X,Y` prints for the pixel (x, y) of the state's picture, which holds
// `rendered` there, with the mesh the state draws (src/app/Commands.cpp).
void writeProbe(std::ostream& out, const core::SceneState& s, const core::Mesh& mesh, int x, int y, glm::vec3 rendered);

}  // namespace lightlab::app
