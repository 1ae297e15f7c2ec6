#include "platform/GlfwWindow.h"

#include "core/Translate.h"
#include "platform/MemoryLimit.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>
#include <epoxy/gl.h>
#include <algorithm>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <utility>

namespace lightlab::platform {
namespace {

std::string gLastError;

std::optional<core::Key> translate(int key, int mods) {
    if (key == GLFW_KEY_S) return mods & GLFW_MOD_CONTROL ? std::optional(core::Key::CtrlS) : std::nullopt;
    switch (key) {
        case GLFW_KEY_UP: return core::Key::Up;
        case GLFW_KEY_DOWN: return core::Key::Down;
        case GLFW_KEY_LEFT: return core::Key::Left;
        case GLFW_KEY_RIGHT: return core::Key::Right;
        case GLFW_KEY_F1: return core::Key::F1;
        case GLFW_KEY_F2: return core::Key::F2;
        case GLFW_KEY_F3: return core::Key::F3;
        case GLFW_KEY_F4: return core::Key::F4;
        case GLFW_KEY_F5: return core::Key::F5;
        case GLFW_KEY_F6: return core::Key::F6;
        case GLFW_KEY_F7: return core::Key::F7;
        case GLFW_KEY_1: case GLFW_KEY_KP_1: return core::Key::Digit1;
        case GLFW_KEY_2: case GLFW_KEY_KP_2: return core::Key::Digit2;
        case GLFW_KEY_3: case GLFW_KEY_KP_3: return core::Key::Digit3;
        case GLFW_KEY_4: case GLFW_KEY_KP_4: return core::Key::Digit4;
        case GLFW_KEY_5: case GLFW_KEY_KP_5: return core::Key::Digit5;
        case GLFW_KEY_6: case GLFW_KEY_KP_6: return core::Key::Digit6;
        case GLFW_KEY_7: case GLFW_KEY_KP_7: return core::Key::Digit7;
        case GLFW_KEY_8: case GLFW_KEY_KP_8: return core::Key::Digit8;
        case GLFW_KEY_9: case GLFW_KEY_KP_9: return core::Key::Digit9;
        case GLFW_KEY_0: case GLFW_KEY_KP_0: return core::Key::Digit0;
        case GLFW_KEY_N: return core::Key::N;
        case GLFW_KEY_O: return core::Key::O;
        case GLFW_KEY_E: return core::Key::E;
        case GLFW_KEY_P: return core::Key::P;
        case GLFW_KEY_M: return core::Key::M;
        case GLFW_KEY_V: return core::Key::V;
        case GLFW_KEY_G: return core::Key::G;
        case GLFW_KEY_HOME: return core::Key::Home;
        case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: return core::Key::Plus;  // + is Shift and = on most keyboards
        case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT: return core::Key::Minus;
        case GLFW_KEY_T: return core::Key::T;
        case GLFW_KEY_A: return core::Key::A;
        case GLFW_KEY_F11: return core::Key::F11;
        case GLFW_KEY_F9: return core::Key::F9;
        case GLFW_KEY_LEFT_BRACKET: return core::Key::BracketLeft;
        case GLFW_KEY_RIGHT_BRACKET: return core::Key::BracketRight;
        case GLFW_KEY_TAB: return core::Key::Tab;
        case GLFW_KEY_L: return core::Key::L;
        case GLFW_KEY_K: return core::Key::K;
        case GLFW_KEY_H: return core::Key::H;
        case GLFW_KEY_F12: return mods & GLFW_MOD_SHIFT ? core::Key::ShiftF12 : core::Key::F12;
        case GLFW_KEY_ESCAPE: return core::Key::Escape;
        default: return std::nullopt;
    }
}

GlfwWindow* owner(GLFWwindow* w) { return static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w)); }

}  // namespace

GlfwWindow::GlfwWindow(int width, int height, const std::string& title) {
    checkAddressSpaceForGl();
    glfwSetErrorCallback([](int, const char* description) { gLastError = description; });
    if (!glfwInit())
        throw std::runtime_error(core::fill(
            core::tr("cannot open a window: no display (%s); set DISPLAY, or draw headless with 'lightlab render -o FILE.png'"),
            {gLastError}));
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 0);  // no multisampling: the same pixels as `lightlab render`
    mWindow = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!mWindow) {
        glfwTerminate();
        throw std::runtime_error(core::fill(
            core::tr("cannot open an OpenGL 3.3 core window (%s); lightlab needs OpenGL 3.3 (Mesa's llvmpipe provides it)"),
            {gLastError}));
    }
    glfwSetWindowUserPointer(mWindow, this);
    glfwMakeContextCurrent(mWindow);
    glfwSwapInterval(1);
    mKeys.reserve(64);
    mPointer.reserve(256);
    glfwSetKeyCallback(mWindow, keyEvent);
    glfwSetMouseButtonCallback(mWindow, [](GLFWwindow* w, int button, int action, int mods) {
        GlfwWindow& self = *owner(w);
        self.mActive = true;
        if (action == GLFW_RELEASE) {
            self.mDragging.reset();
            return;
        }
        if (button != GLFW_MOUSE_BUTTON_LEFT && button != GLFW_MOUSE_BUTTON_RIGHT) return;
        glfwGetCursorPos(w, &self.mCursorX, &self.mCursorY);
        if (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_CONTROL)) {  // a click, not a drag
            const auto [sx, sy] = self.framebufferScale();
            self.mPointer.push_back({Pointer::Kind::Click, core::Drag::Orbit, 0.0, 0.0, 0.0,
                                     int(self.mCursorX * sx), int(self.mCursorY * sy)});
            return;
        }
        self.mDragging = mods & GLFW_MOD_SHIFT                ? core::Drag::MoveLight
                         : button == GLFW_MOUSE_BUTTON_LEFT ? core::Drag::Orbit
                                                            : core::Drag::Turn;
    });
    glfwSetCursorPosCallback(mWindow, [](GLFWwindow* w, double x, double y) {
        GlfwWindow& self = *owner(w);
        self.mActive = true;
        if (self.mDragging) {
            const auto [sx, sy] = self.framebufferScale();
            self.mPointer.push_back({Pointer::Kind::Drag, *self.mDragging, (x - self.mCursorX) * sx, (y - self.mCursorY) * sy});
        }
        self.mCursorX = x;
        self.mCursorY = y;
    });
    glfwSetDropCallback(mWindow, [](GLFWwindow* w, int count, const char** paths) {
        for (int i = 0; i < count; ++i) owner(w)->mDropped.emplace_back(paths[i]);
        owner(w)->mActive = true;
    });
    glfwSetScrollCallback(mWindow, [](GLFWwindow* w, double, double steps) {
        owner(w)->mActive = true;
        owner(w)->mPointer.push_back({Pointer::Kind::Wheel, core::Drag::Orbit, 0.0, 0.0, steps});
    });
    glfwSetFramebufferSizeCallback(mWindow, [](GLFWwindow* w, int, int) { owner(w)->mDamaged = owner(w)->mActive = true; });
    glfwSetWindowRefreshCallback(mWindow, [](GLFWwindow* w) { owner(w)->mDamaged = owner(w)->mActive = true; });
}

GlfwWindow::~GlfwWindow() {
    glfwDestroyWindow(mWindow);
    glfwTerminate();
}

bool GlfwWindow::shouldClose() const { return glfwWindowShouldClose(mWindow); }
void GlfwWindow::close() { glfwSetWindowShouldClose(mWindow, GLFW_TRUE); }
void GlfwWindow::setTitle(const std::string& title) { glfwSetWindowTitle(mWindow, title.c_str()); }
void GlfwWindow::framebufferSize(int& width, int& height) const { glfwGetFramebufferSize(mWindow, &width, &height); }
void GlfwWindow::swapBuffers() { glfwSwapBuffers(mWindow); }
void GlfwWindow::waitEvents() { glfwWaitEvents(); }
void GlfwWindow::pollEvents() { glfwPollEvents(); }
void GlfwWindow::waitEvents(double seconds) { glfwWaitEventsTimeout(seconds); }
std::pair<double, double> GlfwWindow::cursor() const {
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(mWindow, &x, &y);
    const auto [sx, sy] = framebufferScale();
    return {x * sx, y * sy};
}

std::vector<std::string> GlfwWindow::takeDroppedFiles() {
    std::vector<std::string> files;
    files.swap(mDropped);
    return files;
}

std::vector<core::Key> GlfwWindow::takeKeys() {
    std::vector<core::Key> keys;
    keys.swap(mKeys);
    mKeys.reserve(64);
    return keys;
}

std::vector<Pointer> GlfwWindow::takePointer() {
    std::vector<Pointer> events;
    events.swap(mPointer);
    mPointer.reserve(256);
    return events;
}

void GlfwWindow::toggleFullScreen() {
    if (glfwGetWindowMonitor(mWindow)) {
        glfwSetWindowMonitor(mWindow, nullptr, mWindowedX, mWindowedY, mWindowedWidth, mWindowedHeight, GLFW_DONT_CARE);
        return;
    }
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    if (!mode) return;
    glfwGetWindowPos(mWindow, &mWindowedX, &mWindowedY);
    glfwGetWindowSize(mWindow, &mWindowedWidth, &mWindowedHeight);
    glfwSetWindowMonitor(mWindow, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
}

float GlfwWindow::contentScale() const {
    float x = 1.0f, y = 1.0f;
    glfwGetWindowContentScale(mWindow, &x, &y);
    return std::max(x, y) > 0.0f ? std::max(x, y) : 1.0f;
}

void GlfwWindow::resize(int width, int height) { glfwSetWindowSize(mWindow, width, height); }

void GlfwWindow::keyEvent(GLFWwindow* w, int key, int, int action, int mods) {
    GlfwWindow& self = *owner(w);
    self.mActive = true;
    if (self.mImGui && key >= 0 && key < int(std::size(ImGui::GetIO().KeysDown)))
        self.mImGui->mKeys.push_back({key, action != GLFW_RELEASE});
    if (action == GLFW_RELEASE) return;  // a press, or a repeat while the key is held
    if (auto k = translate(key, mods)) self.mKeys.push_back(*k);
}

GlfwImGui::GlfwImGui(GlfwWindow& window) : mWindow(window) {
    if (!ImGui_ImplGlfw_InitForOpenGL(window.mWindow, true))
        throw std::runtime_error(core::tr("cannot connect the panel (Dear ImGui) to the window"));
    // The backend's own key handler sets io.KeysDown as the events come: a key pressed and
    // released between two frames (a quick tap, xdotool's 12 ms) would never be seen down. The
    // window's handler queues them instead, and each frame takes them up to the release of a key
    // it has just seen pressed (chars, the mouse and the rest stay the backend's).
    glfwSetKeyCallback(window.mWindow, GlfwWindow::keyEvent);
    mKeys.reserve(64);
    window.mImGui = this;
}

GlfwImGui::~GlfwImGui() {
    mWindow.mImGui = nullptr;
    ImGui_ImplGlfw_Shutdown();  // gives the key handler back to the window (the one it found)
}

void GlfwImGui::newFrame() {
    ImGuiIO& io = ImGui::GetIO();
    std::size_t taken = 0;
    for (; taken < mKeys.size(); ++taken) {
        const int key = mKeys[taken].key;
        const bool down = mKeys[taken].down;
        const bool pressedThisFrame = std::any_of(mKeys.begin(), mKeys.begin() + std::ptrdiff_t(taken),
                                                  [&](const KeyEvent& e) { return e.key == key && e.down; });
        if (!down && pressedThisFrame) break;  // released in the next frame, after this one has seen it down
        io.KeysDown[key] = down;
    }
    mKeys.erase(mKeys.begin(), mKeys.begin() + std::ptrdiff_t(taken));
    const auto held = [&](int a, int b) { return io.KeysDown[a] || io.KeysDown[b]; };
    io.KeyCtrl = held(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL);
    io.KeyShift = held(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT);
    io.KeyAlt = held(GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT);
    io.KeySuper = held(GLFW_KEY_LEFT_SUPER, GLFW_KEY_RIGHT_SUPER);
    ImGui_ImplGlfw_NewFrame();
}

bool GlfwImGui::pending() const { return !mKeys.empty(); }

void GlfwImGui::discardKeys() {
    mKeys.clear();
    ImGuiIO& io = ImGui::GetIO();
    std::fill(std::begin(io.KeysDown), std::end(io.KeysDown), false);
    io.KeyCtrl = io.KeyShift = io.KeyAlt = io.KeySuper = false;
}

std::pair<double, double> GlfwWindow::framebufferScale() const {
    int windowWidth = 1, windowHeight = 1, width = 1, height = 1;
    glfwGetWindowSize(mWindow, &windowWidth, &windowHeight);
    glfwGetFramebufferSize(mWindow, &width, &height);
    return {windowWidth > 0 ? double(width) / windowWidth : 1.0, windowHeight > 0 ? double(height) / windowHeight : 1.0};
}

bool GlfwWindow::takeActivity() { return std::exchange(mActive, false); }

bool GlfwWindow::takeDamage() { return std::exchange(mDamaged, false); }

}  // namespace lightlab::platform
