#pragma once
// The scene as the window and the web page show it: the picture (offscreen, exactly as `lightlab
// render` draws it, again only when the state or the size changed), copied into the target; the
// lines over it (the probe's arrows, the lights); and the probe, pinned by Ctrl+click, which
// follows the surface as the object turns. No panel, no window: those are the caller's.
#include "core/MeshCache.h"
#include "core/Mesh.h"
#include "core/RayCast.h"
#include "core/SceneState.h"
#include "render/Framebuffer.h"
#include "render/GpuMesh.h"
#include "render/Renderer.h"

#include <optional>
#include <string>

namespace lightlab::app {

class SceneView {
public:
    // Needs a current OpenGL 3.3 core (or WebGL 2) context for its whole life.
    SceneView() = default;
    virtual ~SceneView() = default;
    SceneView(const SceneView&) = delete;
    SceneView& operator=(const SceneView&) = delete;

    // The picture for `state` at this size, copied into the draw framebuffer `target` (0: the
    // window's back buffer).
    void picture(const core::SceneState& state, int width, int height, GLuint target);
    // Whether the offscreen picture is the state's (nothing left to draw).
    bool pictureIsFor(const core::SceneState& state) const { return mDrawn && *mDrawn == state; }
    // The next picture() draws anew even for the same state (a benchmark's frames).
    void redraw() { mDrawn.reset(); }
    // The lines over the picture: the probe's arrows and the lights of these kinds
    // (core::lightGizmos's bits).
    void overlay(const core::SceneState& state, int width, int height, unsigned kinds);
    // Ctrl+click on pixel (x, y) from the top-left corner: pins a probe where the ray meets the
    // object (none on the background) and returns what `lightlab probe --at X,Y` prints there
    // for the state at this size. The picture must be the state's.
    std::string click(const core::SceneState& state, int width, int height, int x, int y);
    // After the state changed: the probe's text where its point is now (nothing where there is
    // no probe, the state is the one it was written for, or the point left the picture).
    std::optional<std::string> followProbe(const core::SceneState& state, int width, int height);
    bool probed() const { return mProbe.has_value(); }
    void unpin() { mProbe.reset(); }

    const render::Framebuffer& offscreen() const { return *mOffscreen; }

protected:
    // The picture of the state into the bound framebuffer (the window's draws a comparison).
    virtual void drawScene(const core::SceneState& state, int width, int height);
    // The samples a pixel of the offscreen picture drawScene draws into.
    virtual int offscreenSamples(const core::SceneState& state) const { return state.samples; }
    render::Renderer& renderer() { return mRenderer; }

private:
    const core::Mesh& meshOf(const core::SceneState& state);
    std::string probeText(const core::SceneState& state, int width, int height, int x, int y);

    render::Renderer mRenderer;
    std::optional<render::Framebuffer> mOffscreen;
    int mOffscreenSamples = 1;  // the samples asked of it (it may have fewer)
    std::optional<core::SceneState> mDrawn;  // the state the offscreen picture shows
    // The probe: a surface point (kept in object space, so it turns with the object).
    std::optional<core::RayHit> mProbe;
    std::optional<core::SceneState> mProbedFor;  // the state its text is for
    core::MeshCache mMeshes;                     // the mesh its ray was cast on
    // The lines over the picture and what they were made for.
    std::optional<render::GpuMesh> mOverlay;
    std::optional<core::SceneState> mOverlayFor;
    unsigned mOverlayKinds = 0;
    bool mOverlayProbe = false;
};

// The state as the window shows it: its size is the framebuffer's (where that is a picture's size).
core::SceneState shownAt(const core::SceneState& state, int width, int height);

}  // namespace lightlab::app
