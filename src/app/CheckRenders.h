#pragma once
// The pictures `lightlab check` asks for (core::CheckRender), drawn headless (EGL): one context and
// renderer for every screenshot, a framebuffer of the last size, and the pictures kept within a
// budget of memory, so that a folder of submissions with one scene draws each state once.
#include "core/Check.h"
#include "platform/EglContext.h"
#include "render/Framebuffer.h"
#include "render/Renderer.h"

#include <deque>
#include <optional>

namespace lightlab::app {

class CheckRenders {
public:
    // The state's picture at its size, one sample a pixel (the caller sets the transparent
    // background); valid until it is evicted, at least until the next call.
    const core::Image& operator()(const core::SceneState& state);
    core::CheckRender function() {
        return [this](const core::SceneState& s) -> const core::Image& { return (*this)(s); };
    }
    std::size_t drawn() const { return mDrawn; }
    std::size_t reused() const { return mReused; }
    // Forgets the kept pictures (a benchmark's cold start).
    void forget() {
        mKept.clear();
        mBytes = 0;
    }
    static constexpr std::size_t BUDGET = std::size_t(256) << 20;

private:
    struct Kept {
        core::SceneState state;
        core::Image image;
    };
    platform::EglContext mContext;  // before any GL object
    render::Renderer mRenderer;
    std::optional<render::Framebuffer> mFramebuffer;
    std::deque<Kept> mKept;  // a deque: references to the others stay valid as the first goes
    std::size_t mBytes = 0, mDrawn = 0, mReused = 0;
};

}  // namespace lightlab::app
