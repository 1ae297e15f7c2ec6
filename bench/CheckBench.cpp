// `lightlab check` without the process around it: an 800 x 600 screenshot checked against every
// mistake with the field-of-view search (required: under 2 s), from a cold start; and a folder of
// 100 submissions of one scene, the context and the pictures drawn for the first reused; and one
// whose rotations and colour are searched.
#include "app/CheckRenders.h"
#include "core/Check.h"

#include <benchmark/benchmark.h>
#include <random>

using namespace lightlab;

namespace {

core::SceneState scene() {
    core::SceneState s;
    core::applyStage(s, core::Stage::Specular);
    s.rotateX = 20.0f;
    s.rotateY = 30.0f;
    return s;
}

// A student's screenshot: lightlab's picture with the mistake, opaque over the background.
core::Image screenshot(app::CheckRenders& renders, core::Mistake mistake, std::uint32_t seed) {
    core::SceneState s = scene();
    s.mistake = mistake;
    s.background = {0.2f, 0.3f, 0.3f};
    core::Image image = renders(s);
    std::mt19937 rng(seed);  // a little noise: every screenshot differs
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = i % 4 == 3 ? 255 : std::uint8_t(std::clamp(int(image.pixels[i]) + int(rng() % 3) - 1, 0, 255));
    return image;
}

void BM_CheckScreenshot800x600(benchmark::State& state) {
    app::CheckRenders renders;
    const core::Image picture = screenshot(renders, core::Mistake::NormalMatrix, 1);
    std::size_t drawn = 0;
    for (auto _ : state) {
        renders.forget();  // cold: every picture drawn again
        const std::size_t before = renders.drawn();
        const core::CheckResult r = core::checkPicture(picture, scene(), renders.function());
        if (r.mistake != core::Mistake::NormalMatrix) state.SkipWithError("not diagnosed as normal-matrix");
        drawn = renders.drawn() - before;
    }
    state.counters["pictures_drawn"] = double(drawn);
    state.SetLabel(render::Renderer::contextDescription());
}
BENCHMARK(BM_CheckScreenshot800x600)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CheckFolderOf100(benchmark::State& state) {
    app::CheckRenders renders;
    std::vector<core::Image> folder;
    for (std::uint32_t i = 0; i < 100; ++i) folder.push_back(screenshot(renders, core::Mistake(i % core::MISTAKES), i));
    std::size_t drawn = 0, reused = 0;
    for (auto _ : state) {
        renders.forget();
        const std::size_t drawnBefore = renders.drawn(), reusedBefore = renders.reused();
        for (const core::Image& picture : folder) benchmark::DoNotOptimize(core::checkPicture(picture, scene(), renders.function()));
        drawn = renders.drawn() - drawnBefore;
        reused = renders.reused() - reusedBefore;
    }
    state.counters["pictures_drawn"] = double(drawn);
    state.counters["pictures_reused"] = double(reused);
    state.SetLabel(render::Renderer::contextDescription());
}
BENCHMARK(BM_CheckFolderOf100)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// What the sheet leaves open, searched: a student's green of 0.8 at rotations the student did not
// give (required: the whole command under 1 s), from a cold start.
void BM_CheckScreenshotSearched(benchmark::State& state) {
    app::CheckRenders renders;
    core::SceneState drawn = scene();
    drawn.objectColor = glm::vec3(0.0f, 0.8f, 0.0f);
    drawn.background = {0.2f, 0.3f, 0.3f};
    const core::Image picture = renders(drawn);
    core::SceneState given = scene();
    given.rotateX = given.rotateY = 0.0f;
    core::CheckOptions options;
    options.searchRotations = true;
    std::size_t pictures = 0;
    for (auto _ : state) {
        renders.forget();
        const std::size_t before = renders.drawn();
        const core::CheckResult r = core::checkPicture(picture, given, renders.function(), options);
        if (r.verdict != core::Verdict::Correct) state.SkipWithError("the searched picture is not right");
        pictures = renders.drawn() - before;
    }
    state.counters["pictures_drawn"] = double(pictures);
    state.SetLabel(render::Renderer::contextDescription());
}
BENCHMARK(BM_CheckScreenshotSearched)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
