#include "ui/ImGuiLayer.h"

#include "core/Translate.h"
#include "ui/Fonts.h"

#include <algorithm>
#include <backends/imgui_impl_opengl3.h>
#include <cmath>
#include <imgui.h>
#include <stdexcept>

namespace lightlab::ui {
namespace {
std::size_t gDraws = 0;
}  // namespace

std::size_t ImGuiLayer::draws() { return gDraws; }

ImGuiLayer::ImGuiLayer(float scale) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini left in the user's folder
    io.LogFilename = nullptr;
    applyScale(scale);
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
        ImGui::DestroyContext();
        throw std::runtime_error(core::tr("cannot start the panel's OpenGL renderer (Dear ImGui)"));
    }
}

void ImGuiLayer::applyScale(float scale) {
    mScale = scale;
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    addFont(*io.Fonts, std::round(13.0f * scale), false);
    ImGuiStyle& style = ImGui::GetStyle();
    style = ImGuiStyle();
    ImGui::StyleColorsDark();
    style.ScaleAllSizes(scale);
    style.Colors[ImGuiCol_WindowBg].w = 1.0f;  // opaque: the layer's panel is copied, not blended
    style.WindowRounding = 0.0f;
}

void ImGuiLayer::setScale(float scale) {
    if (scale == mScale) return;
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    applyScale(scale);
    ImGui_ImplOpenGL3_CreateFontsTexture();
    mLayerValid = false;
}

ImGuiLayer::~ImGuiLayer() {
    mLayer.reset();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
}

void ImGuiLayer::beginFrame(int width, int height) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    if (!io.BackendPlatformName) {  // headless: no window says the size and the time
        io.DisplaySize = ImVec2(float(width), float(height));
        io.DeltaTime = 1.0f / 60.0f;
    }
    ImGui::NewFrame();
}

void ImGuiLayer::endFrame(bool fresh) {
    ImGui::Render();
    ImDrawData* data = ImGui::GetDrawData();
    mStale = false;
    if (data->CmdListsCount != 1) {  // nothing, or more than the panel (a popup): drawn as it is
        if (data->CmdListsCount > 0) ImGui_ImplOpenGL3_RenderDrawData(data);
        ++gDraws;
        mLayerValid = false;
        return;
    }
    // The panel's rectangle in framebuffer pixels, y from the bottom as GL counts.
    const int width = int(data->DisplaySize.x * data->FramebufferScale.x);
    const int height = int(data->DisplaySize.y * data->FramebufferScale.y);
    if (width <= 0 || height <= 0) return;
    // The bounds of what the panel draws, its vertices (not its commands' clip rectangles: a
    // window's frame is clipped to the whole screen, and copying that much of the layer would
    // cover the picture with the layer's clear colour).
    ImVec2 lo(1e9f, 1e9f), hi(-1e9f, -1e9f);
    for (const ImDrawVert& v : data->CmdLists[0]->VtxBuffer) {
        lo = ImVec2(std::min(lo.x, v.pos.x), std::min(lo.y, v.pos.y));
        hi = ImVec2(std::max(hi.x, v.pos.x), std::max(hi.y, v.pos.y));
    }
    const ImVec2 scale = data->FramebufferScale, origin = data->DisplayPos;
    const int x0 = std::clamp(int(std::floor((lo.x - origin.x) * scale.x)), 0, width);
    const int x1 = std::clamp(int(std::ceil((hi.x - origin.x) * scale.x)), 0, width);
    const int top = std::clamp(int(std::floor((lo.y - origin.y) * scale.y)), 0, height);
    const int bottom = std::clamp(int(std::ceil((hi.y - origin.y) * scale.y)), 0, height);
    const int rect[4] = {x0, height - bottom, x1 - x0, bottom - top};
    if (rect[2] <= 0 || rect[3] <= 0) return;

    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    const ImGuiIO& io = ImGui::GetIO();
    const bool working = io.WantCaptureMouse || io.WantCaptureKeyboard || ImGui::IsAnyItemActive();
    mWorking = working;
    const auto now = std::chrono::steady_clock::now();
    const bool sameSize = mLayer && mLayer->width() == width && mLayer->height() == height &&
                          std::equal(rect, rect + 4, mRect);
    if (fresh || working || !mLayerValid || !sameSize || now - mDrawn >= LAYER_AGE) {
        if (!mLayer || mLayer->width() != width || mLayer->height() != height) mLayer.emplace(width, height);
        mLayer->bind();
        glDisable(GL_SCISSOR_TEST);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(data);
        ++gDraws;
        std::copy(rect, rect + 4, mRect);
        mLayerValid = true;
        mDrawn = now;
        glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
    } else {
        mStale = true;  // the panel's numbers may have changed: the layer is drawn again soon
    }
    copyLayer();
}

void ImGuiLayer::copyLayer() const {
    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, mLayer->id());
    glBlitFramebuffer(mRect[0], mRect[1], mRect[0] + mRect[2], mRect[1] + mRect[3], mRect[0], mRect[1],
                      mRect[0] + mRect[2], mRect[1] + mRect[3], GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
}

bool ImGuiLayer::reuseLayer(double cursorX, double cursorY) {
    if (!mLayerValid || mWorking || std::chrono::steady_clock::now() - mDrawn >= LAYER_AGE) return false;
    const double y = mLayer->height() - cursorY;  // GL's rows count from the bottom
    if (cursorX >= mRect[0] && cursorX < mRect[0] + mRect[2] && y >= mRect[1] && y < mRect[1] + mRect[3]) return false;
    copyLayer();
    mStale = true;
    return true;
}

bool ImGuiLayer::wantsKeyboard() { return ImGui::GetIO().WantCaptureKeyboard; }
bool ImGuiLayer::wantsMouse() { return ImGui::GetIO().WantCaptureMouse; }

}  // namespace lightlab::ui
