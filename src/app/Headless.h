#pragma once
// Headless drawing (EGL, llvmpipe where there is no GPU): the pictures `render`, `probe`, `check`
// and `eggs --plot` write, exactly as the window shows them.
#include "app/WindowFrame.h"
#include "core/Comparison.h"
#include "core/MeshCache.h"
#include "core/SceneState.h"
#include "platform/EglContext.h"
#include "render/Framebuffer.h"
#include "render/Renderer.h"

#include <optional>
#include <string>
#include <utility>

namespace lightlab::app {

// Where the driver offers fewer samples a pixel than asked: what is drawn instead.
std::string fewerSamples(int asked, int offered);

// What a figure draws over the picture (render's --show-vectors and --gizmos): the window's lines.
struct FigureLines {
    std::optional<std::pair<int, int>> vectorsAt;  // the pixel whose surface point shows its vectors
    bool gizmos = false;
};

// One context, renderer and framebuffer, renderer and framebuffer for every picture of a command
// (a turntable's frames).
class Headless {
public:
    explicit Headless(const core::SceneState& state, bool comparison = false);
    // The state's picture, as `lightlab render` writes it (the background's alpha 0 where it is
    // transparent, edge pixels multiplied by their coverage); with a figure's lines over it, and
    // the vectors' labels.
    core::Image draw(const core::SceneState& state, const std::optional<core::Comparison>& comparison = std::nullopt,
                     const FigureLines& figure = {});
    // The object's mesh for a state (built again only when its parameters change).
    const core::Mesh& mesh(const core::SceneState& state) { return mMeshes.get(state); }

private:
    platform::EglContext mContext;  // before any GL object
    render::Renderer mRenderer;
    render::Framebuffer mFramebuffer;
    Halves mHalves;
    core::MeshCache mMeshes;
};

// Renders the state headless into an image (what `lightlab render` writes); `driver` gets
// GL_RENDERER / GL_VERSION while the context is still there.
core::Image renderHeadless(const core::SceneState& state, std::string* driver = nullptr,
                           const std::optional<core::Comparison>& comparison = std::nullopt);

}  // namespace lightlab::app
