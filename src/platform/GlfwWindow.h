#pragma once
// A GLFW window with a current OpenGL 3.3 core context. It hands the app keys as core::Key, the
// mouse as Pointer events and its framebuffer size in pixels; nothing of GLFW leaves this file
// pair.
#include "core/Input.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

struct GLFWwindow;

namespace lightlab::platform {

class GlfwImGui;

// What the mouse did: a movement with a button held (in framebuffer pixels, y down), a turn of
// the wheel (steps, positive away from the user), or a click with Ctrl held (where).
struct Pointer {
    enum class Kind { Drag, Wheel, Click } kind = Kind::Drag;
    core::Drag drag = core::Drag::Orbit;  // left: Orbit, right: Turn, either with Shift: MoveLight
    double dx = 0.0, dy = 0.0;            // Drag
    double steps = 0.0;                   // Wheel
    int x = 0, y = 0;                     // Click: the framebuffer pixel, from the top-left corner
};

class GlfwWindow {
public:
    // Throws std::runtime_error: with no display, "cannot open a window: no display ..." .
    GlfwWindow(int width, int height, const std::string& title);
    ~GlfwWindow();
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;

    bool shouldClose() const;
    void close();
    void setTitle(const std::string& title);
    void framebufferSize(int& width, int& height) const;
    void swapBuffers();
    // Blocks until something happens (a key, a resize, an expose, a close).
    void waitEvents();
    // Takes what has happened without waiting.
    void pollEvents();
    // Waits at most `seconds` for something to happen.
    void waitEvents(double seconds);
    // The cursor in framebuffer pixels from the top-left corner.
    std::pair<double, double> cursor() const;
    // Keys pressed (and auto-repeated while held) since the last call, in order.
    std::vector<core::Key> takeKeys();
    // The files dropped onto the window since the last call (their paths, in the order dropped).
    std::vector<std::string> takeDroppedFiles();
    // What the mouse did since the last call, in order.
    std::vector<Pointer> takePointer();
    // Fills the monitor the window is on, or comes back to the size and place it had.
    void toggleFullScreen();
    // The monitor's content scale (2 on a high-density screen), for the panel's size.
    float contentScale() const;
    void resize(int width, int height);
    // True once after the window needs redrawing (resized or exposed).
    bool takeDamage();
    // True once after any input or change of the window since the last call.
    bool takeActivity();

private:
    friend class GlfwImGui;
    static void keyEvent(GLFWwindow* w, int key, int scancode, int action, int mods);
    // Framebuffer pixels per screen unit, across and down (2 on a high-density screen).
    std::pair<double, double> framebufferScale() const;
    GLFWwindow* mWindow = nullptr;
    std::vector<core::Key> mKeys;
    std::vector<std::string> mDropped;
    std::vector<Pointer> mPointer;
    std::optional<core::Drag> mDragging;  // the drag of the button held, if one is
    double mCursorX = 0.0, mCursorY = 0.0;
    int mWindowedX = 0, mWindowedY = 0, mWindowedWidth = 0, mWindowedHeight = 0;  // before full screen
    bool mDamaged = true;
    bool mActive = true;
    GlfwImGui* mImGui = nullptr;  // the panel's input, while it is connected
};

// Dear ImGui's input from the window (its GLFW backend, which calls the window's own handlers
// after its own), for the life of this object: made after ui::ImGuiLayer, gone before it.
class GlfwImGui {
public:
    explicit GlfwImGui(GlfwWindow& window);
    ~GlfwImGui();
    GlfwImGui(const GlfwImGui&) = delete;
    GlfwImGui& operator=(const GlfwImGui&) = delete;
    void newFrame();  // before ui::ImGuiLayer::beginFrame: the keys queued for it, up to a release
    bool pending() const;  // keys still queued: another frame must take them
    void discardKeys();  // the keys queued and held forgotten (the panel hidden, or shown again)

private:
    friend class GlfwWindow;
    struct KeyEvent {
        int key;
        bool down;
    };
    GlfwWindow& mWindow;
    std::vector<KeyEvent> mKeys;  // pressed and released since the last frame took them
};

}  // namespace lightlab::platform
