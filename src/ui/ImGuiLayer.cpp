#include "ui/ImGuiLayer.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <stdexcept>

namespace lightlab::ui {

ImGuiLayer::ImGuiLayer(float scale) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini left in the user's folder
    io.LogFilename = nullptr;
    ImFontConfig font;
    font.SizePixels = 13.0f * scale;
    io.Fonts->AddFontDefault(&font);
    ImGui::StyleColorsDark();
    ImGui::GetStyle().ScaleAllSizes(scale);
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
        ImGui::DestroyContext();
        throw std::runtime_error("cannot start the panel's OpenGL renderer (Dear ImGui)");
    }
}

ImGuiLayer::~ImGuiLayer() {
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

void ImGuiLayer::endFrame() {
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

bool ImGuiLayer::wantsKeyboard() { return ImGui::GetIO().WantCaptureKeyboard; }
bool ImGuiLayer::wantsMouse() { return ImGui::GetIO().WantCaptureMouse; }

}  // namespace lightlab::ui
