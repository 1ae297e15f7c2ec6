#pragma once
// Dear ImGui's context and its OpenGL 3 renderer (the backend Debian's libimgui-dev ships), for a
// current OpenGL 3.3 core context: the window's, or the headless EGL context of the tests and the
// benchmark. The window's input reaches it through platform::GlfwImGui.
//
// On llvmpipe, drawing the panel costs about as much as the picture (every pixel of it textured
// and blended), so the panel's window is opaque and drawn into a layer of its own, which is
// copied over the picture each frame; the layer is drawn again at once while the user works in
// the panel (or it is not the panel alone: a popup), and otherwise at most every 100 ms, so a
// turning object does not redraw the panel's numbers at every frame.
#include "render/Framebuffer.h"

#include <chrono>
#include <optional>

namespace lightlab::ui {

class ImGuiLayer {
public:
    // `scale` enlarges the font and every size (a projector: 2); no imgui.ini is written.
    explicit ImGuiLayer(float scale);
    ~ImGuiLayer();
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;

    // The font and every size at another scale, between frames (presentation mode, [ and ]).
    void setScale(float scale);
    float scale() const { return mScale; }

    // Starts a frame of the given size in pixels (the window's platform layer sets it too, with
    // the input; headless, this is all there is), then the panel draws.
    void beginFrame(int width, int height);
    // Draws the frame's windows into the bound draw framebuffer, over what is there: through the
    // layer where that is the panel alone, drawn again if `fresh`, if the user works in it, or if
    // the layer is 100 ms old.
    void endFrame(bool fresh = false);
    // Instead of a frame: copies the layer over the picture again, where it is the panel alone,
    // less than LAYER_AGE old, the user did not work in it last frame and the cursor (framebuffer
    // pixels from the top-left corner) is not over it. True when it did.
    bool reuseLayer(double cursorX, double cursorY);
    // Whether what is on the screen may be older than the panel would be now (a layer kept): the
    // window draws again within LAYER_AGE.
    bool stale() const { return mStale; }
    // Whether the panel has the keyboard (a field being typed into) or the mouse (over it).
    static bool wantsKeyboard();
    static bool wantsMouse();

    static constexpr std::chrono::milliseconds LAYER_AGE{100};
    // How many times the panel has been drawn (into the layer or over the picture) in this process.
    static std::size_t draws();

private:
    std::optional<render::Framebuffer> mLayer;
    float mScale = 1.0f;
    void copyLayer() const;
    void applyScale(float scale);  // the font atlas's and the style's, before the renderer's font texture

    bool mLayerValid = false, mStale = false, mWorking = false;
    int mRect[4] = {0, 0, 0, 0};  // x, y from the bottom, width, height of the panel in the layer
    std::chrono::steady_clock::time_point mDrawn;
};

}  // namespace lightlab::ui
