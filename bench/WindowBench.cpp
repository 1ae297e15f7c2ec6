// The window's frame without the window (app::WindowFrame on the headless context, the panel's
// ImGui draw lists rendered offscreen): the picture of a turning object copied into the target,
// the lights drawn over it, and with the panel open the panel too. Required: the frame with the
// panel within 20% of the frame without it. Two scenes: the window's start (the diffuse cube) and
// BM_RenderFrameSpecular's 14,280-triangle ellipsoid. BM_WindowFramePresenting: the cube with the
// panel in presentation mode (F9: the interface scaled, the lines thick); required: within 1.2 x
// BM_WindowFrameWithPanel. The *Probed pair: the same two with a probe pinned (its text followed
// as the cube turns, its arrows drawn and labelled), what a probe costs in either mode.
// BM_WindowFrameWithPanelPolish: the panel in Polish (--lang pl: every label, header and the
// equation's words looked up in the catalogue each frame, Polish letters from the merged font).
#include "app/WindowFrame.h"
#include "core/Translate.h"
#include "platform/EglContext.h"

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>

using namespace lightlab;

namespace {

void windowFrames(benchmark::State& state, core::SceneState s, bool panel, bool presenting = false, bool probed = false) {
    platform::EglContext context;  // before any GL object
    app::WindowFrame frame(std::nullopt, 1.0f);
    render::Framebuffer target(800, 600);
    if (presenting) {  // as F9 makes it: the interface scaled, the lines thick, the vectors longer
        frame.setPresenting(true);
        s.lineWidth = app::WindowFrame::presentLineWidth(600);
        s.vectorLength = 2.0f * core::DEFAULT_VECTOR_LENGTH;
    }
    if (probed) {  // a probe pinned on the cube's top face: its text followed, its arrows drawn and labelled
        frame.picture(s, 800, 600, target.id());
        frame.click(s, 800, 600, 400, 200);
    }
    const auto once = [&] {
        s.rotateY += 1.0f;  // a turning object: the picture is drawn again every frame
        frame.picture(s, 800, 600, target.id());
        frame.followProbe(s, 800, 600);
        frame.overlay(s, 800, 600);
        if (panel && !frame.reusePanel(-1, -1)) {  // the cursor elsewhere
            frame.fitInterface(600);
            frame.panel(s, 800, 600);
        }
        glFinish();
    };
    for (int i = 0; i < 3; ++i) once();  // programs built, the panel laid out
    const std::size_t draws = ui::ImGuiLayer::draws();
    for (auto _ : state) once();
    state.counters["panel_draws_per_frame"] = double(ui::ImGuiLayer::draws() - draws) / double(state.iterations());
    state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

core::SceneState ellipsoid() {
    core::SceneState s;
    s.object = core::ObjectKind::Ellipsoid;
    s.stacks = 120;
    s.slices = 60;
    s.lights[0].direction = glm::normalize(glm::vec3(0.45f, -0.6f, 0.45f));
    s.specular = 0.5f;
    return s;
}

void BM_WindowFrame(benchmark::State& state) { windowFrames(state, core::SceneState{}, false); }
void BM_WindowFrameWithPanel(benchmark::State& state) { windowFrames(state, core::SceneState{}, true); }
void BM_WindowFramePresenting(benchmark::State& state) { windowFrames(state, core::SceneState{}, true, true); }
void BM_WindowFrameWithPanelProbed(benchmark::State& state) { windowFrames(state, core::SceneState{}, true, false, true); }
void BM_WindowFramePresentingProbed(benchmark::State& state) { windowFrames(state, core::SceneState{}, true, true, true); }
void BM_WindowFrameWithPanelPolish(benchmark::State& state) {
    core::setLanguage("pl");
    windowFrames(state, core::SceneState{}, true);
    core::setLanguage("en");
}
void BM_WindowFrameEllipsoid(benchmark::State& state) { windowFrames(state, ellipsoid(), false); }
void BM_WindowFrameEllipsoidWithPanel(benchmark::State& state) { windowFrames(state, ellipsoid(), true); }
BENCHMARK(BM_WindowFrame)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WindowFrameWithPanel)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WindowFrameWithPanelPolish)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WindowFramePresenting)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WindowFrameWithPanelProbed)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WindowFramePresentingProbed)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WindowFrameEllipsoid)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WindowFrameEllipsoidWithPanel)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
