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

#include <algorithm>
#include <optional>
#include <string>

namespace lightlab::app {

// One part of the picture: the whole of it, or one half of a comparison, `x0` pixels from the
// left and `width` wide.
struct PicturePart {
    int x0 = 0, width = 0;
};

class SceneView {
public:
    // Needs a current OpenGL 3.3 core (or WebGL 2) context for its whole life.
    SceneView() = default;
    virtual ~SceneView() = default;
    SceneView(const SceneView&) = delete;
    SceneView& operator=(const SceneView&) = delete;

    // Columns at the target's left that a panel takes: the picture (and all below: its lines, the
    // probe's pixels) lies beside them, a picture of the rest of the width; 0: the whole target.
    void setAside(int columns) { mAside = std::max(0, columns); }
    int aside() const { return mAside; }
    // The picture for `state` at this size (less the columns aside), copied into the draw
    // framebuffer `target` (0: the window's back buffer), beside the columns aside.
    void picture(const core::SceneState& state, int width, int height, GLuint target);
    // Whether the offscreen picture is the state's (nothing left to draw).
    bool pictureIsFor(const core::SceneState& state) const { return mDrawn && *mDrawn == state; }
    // The next picture() draws anew even for the same state (a benchmark's frames).
    void redraw() { mDrawn.reset(); }
    // The lines over the picture, in each part seen as that part's camera sees: the lights of
    // these kinds (core::lightGizmos's bits), and the probe's arrows in the part it was pinned in.
    void overlay(const core::SceneState& state, int width, int height, unsigned kinds, float lineWidth = 1.0f);
    // Ctrl+click on pixel (x, y) from the top-left corner: pins a probe where the ray through the
    // clicked part's own camera meets its object (none on the background) and returns what
    // `lightlab probe --at X,Y` prints there for that part's state at the part's size (named
    // first where the picture has two parts). The picture must be the state's.
    std::string click(const core::SceneState& state, int width, int height, int x, int y);
    // After the state changed: the probe's text where its point is now (nothing where there is
    // no probe, the state is the one it was written for, or the point left the picture).
    std::optional<std::string> followProbe(const core::SceneState& state, int width, int height);
    bool probed() const { return mProbe.has_value(); }
    // The probe's point and the part of the picture it was pinned in.
    const std::optional<core::RayHit>& probeHit() const { return mProbe; }
    int probePart() const { return mProbePart; }
    void unpin() { mProbe.reset(); }

    const render::Framebuffer& offscreen() const { return *mOffscreen; }
    // The width the picture has in a target `width` wide.
    int sceneWidth(int width) const { return std::max(1, width - mAside); }

    // The parts of the picture (a comparison's two halves), the part that column x of a picture
    // `width` wide lies in, and what each shows.
    virtual int parts() const { return 1; }
    virtual PicturePart part(int width, int) const { return {0, width}; }
    int partAt(int width, int x) const;
    virtual core::SceneState partState(const core::SceneState& state, int) const { return state; }
    virtual std::string partName(int) const { return {}; }

protected:
    // The picture of the state into the bound framebuffer (the window's draws a comparison).
    virtual void drawScene(const core::SceneState& state, int width, int height);
    // The samples a pixel of the offscreen picture drawScene draws into.
    virtual int offscreenSamples(const core::SceneState& state) const { return state.samples; }
    render::Renderer& renderer() { return mRenderer; }

private:
    const core::Mesh& meshOf(const core::SceneState& state);
    // The probe's text for pixel (x, y) of the part mProbePart (x from the part's left edge).
    std::string probeText(const core::SceneState& state, int width, int height, int x, int y);

    render::Renderer mRenderer;
    int mAside = 0;
    std::optional<render::Framebuffer> mOffscreen;
    int mOffscreenSamples = 1;  // the samples asked of it (it may have fewer)
    std::optional<core::SceneState> mDrawn;  // the state the offscreen picture shows
    // The probe: a surface point (kept in object space, so it turns with the object).
    std::optional<core::RayHit> mProbe;
    int mProbePart = 0;  // the part it was pinned in
    std::optional<core::SceneState> mProbedFor;  // the state its text is for
    core::MeshCache mMeshes;                     // the mesh its ray was cast on
    // The lines over each part of the picture and what they were made for.
    struct Overlay {
        std::optional<render::GpuMesh> lines;
        std::optional<core::SceneState> madeFor;
        unsigned kinds = 0;
        bool probe = false;
    };
    Overlay mOverlay[2];
};

// The state as the window shows it: its size is the framebuffer's (where that is a picture's size).
core::SceneState shownAt(const core::SceneState& state, int width, int height);

}  // namespace lightlab::app
