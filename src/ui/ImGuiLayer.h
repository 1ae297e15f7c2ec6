#pragma once
// Dear ImGui's context and its OpenGL 3 renderer (the backend Debian's libimgui-dev ships), for a
// current OpenGL 3.3 core context: the window's, or the headless EGL context of the tests and the
// benchmark. The window's input reaches it through platform::GlfwImGui.
namespace lightlab::ui {

class ImGuiLayer {
public:
    // `scale` enlarges the font and every size (a projector: 2); no imgui.ini is written.
    explicit ImGuiLayer(float scale);
    ~ImGuiLayer();
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;

    // Starts a frame of the given size in pixels (the window's platform layer sets it too, with
    // the input; headless, this is all there is), then the panel draws.
    void beginFrame(int width, int height);
    // Draws the frame's windows into the bound framebuffer, over what is there.
    void endFrame();
    // Whether the panel has the keyboard (a field being typed into) or the mouse (over it).
    static bool wantsKeyboard();
    static bool wantsMouse();
};

}  // namespace lightlab::ui
