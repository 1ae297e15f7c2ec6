// The teacher's panel: every parameter of the table has a widget (drawn in a real ImGui frame,
// with no window), the equation carries the state's numbers, and the panel draws through the
// OpenGL renderer on a real headless context without a GL object or an allocation more per frame
// after the first.
#include "core/Parameters.h"
#include "core/Presentation.h"
#include "platform/EglContext.h"
#include "render/Framebuffer.h"
#include "support/GlObjects.h"
#include "ui/ImGuiLayer.h"
#include "ui/Panel.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <imgui.h>
#include <set>

using namespace lightlab;

namespace {

// A bare ImGui context (no renderer: the font atlas built by hand), for frames without GL.
struct BareImGui {
    BareImGui() {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
        io.DisplaySize = ImVec2(1280, 2000);
        io.DeltaTime = 1.0f / 60.0f;
    }
    ~BareImGui() { ImGui::DestroyContext(); }
    // One frame of the panel; returns what it showed.
    std::vector<std::string> frame(ui::Panel& panel, core::SceneState& s) {
        ImGui::NewFrame();
        panel.draw(s);
        ImGui::Render();
        return panel.shown();
    }
};

}  // namespace

TEST(Panel, ShowsEveryParameterOfTheTable) {
    BareImGui imgui;
    ui::Panel panel;
    std::set<std::string> shown;
    // Light 0 shows the fields of its kind: a directional, a point and a spot light between them
    // show every light-zero parameter.
    for (core::LightKind kind : {core::LightKind::Directional, core::LightKind::Point, core::LightKind::Spot}) {
        core::SceneState s;
        s.lights[0].kind = kind;
        s.lights[0].position = {0, 3, 0};
        const core::SceneState start = s;
        for (int i = 0; i < 2; ++i) {  // the first frame lays the window out
            const std::vector<std::string> names = imgui.frame(panel, s);
            shown.insert(names.begin(), names.end());
        }
        EXPECT_TRUE(s == start) << "drawing alone changed the state";
    }
    for (const core::Parameter& p : core::parameters())
        EXPECT_TRUE(shown.count(std::string(p.name))) << "the panel shows no widget for --" << p.name;
    for (const std::string& name : shown) EXPECT_TRUE(core::findParameter(name)) << name << " is not the table's";
}

TEST(Panel, TheEquationCarriesTheStatesNumbers) {
    core::SceneState s;
    s.lights[0].ambient = 0.3f;
    std::string text = core::equationText(s);
    EXPECT_NE(text.find("C_f = C_m * C_l * (A_l + A_d)"), std::string::npos) << text;
    EXPECT_NE(text.find("A_l = 0.3"), std::string::npos) << text;
    EXPECT_NE(text.find("l = -L = (0, 1, 0)"), std::string::npos) << text;  // no "-0"
    s.stage = core::Stage::Ambient;
    EXPECT_NE(core::equationText(s).find("(eq. 1)"), std::string::npos);
    core::applyStage(s, core::Stage::Lights);
    s.gamma = 2.2f;
    text = core::equationText(s);
    EXPECT_NE(text.find("k_s = 0.5"), std::string::npos) << text;
    EXPECT_NE(text.find("light 2: spot"), std::string::npos) << text;
    EXPECT_NE(text.find("C_out = C_f^(1 / 2.2)"), std::string::npos) << text;
}

TEST(Panel, DrawsThroughTheOpenGlRendererAndKeepsItsObjects) {
    platform::EglContext context;
    render::Framebuffer framebuffer(640, 480);
    framebuffer.bind();
    ui::ImGuiLayer imgui(1.0f);
    ui::Panel panel;
    core::SceneState s;
    const auto frame = [&] {
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        imgui.beginFrame(640, 480);
        panel.draw(s);
        imgui.endFrame();
        glFinish();
    };
    for (int i = 0; i < 3; ++i) frame();
    const core::Image image = render::readPixels(640, 480);
    // The panel's window is at the left: most of its pixels are not the black clear colour.
    int lit = 0, total = 0;
    for (int y = 40; y < 440; y += 4)
        for (int x = 10; x < 300; x += 4, ++total) {
            const std::uint8_t* p = image.pixels.data() + (std::size_t(y) * 640 + std::size_t(x)) * 4;
            lit += p[0] + p[1] + p[2] > 0;
        }
    EXPECT_GT(lit, total / 2) << "the panel did not draw";
    // No GL object more after 100 frames: the live names of every kind, counted.
    const int before = test::liveGlObjects();
    EXPECT_GT(before, 0);
    for (int i = 0; i < 100; ++i) frame();
    EXPECT_EQ(test::liveGlObjects(), before);
}
