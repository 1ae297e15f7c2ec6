// Turntable animations (io/Animation.h): 36 frames of 800 x 600, as `lightlab` would write a
// turntable, encoded as GIF and as WebP, the file written included. The frames are made once
// beforehand: a shaded sphere on black (ambient, diffuse and a specular highlight) with smooth
// stripes of two colours that turn with the frame, its rim anti-aliased, so that the colours, their
// count and the runs of background are those of a render. "add_ms" is the time the 36 add() calls
// take (GIF: counting colours and keeping the frame; WebP: encoding it), "finish_ms" finish()'s.
#include "core/Image.h"
#include "io/Animation.h"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

using namespace lightlab;

constexpr int WIDTH = 800, HEIGHT = 600, FRAMES = 36;

core::Image turntableFrame(int frame) {
    core::Image image(WIDTH, HEIGHT);
    const double cx = WIDTH / 2.0, cy = HEIGHT / 2.0, radius = 250;
    const double turn = 2 * std::numbers::pi * frame / FRAMES;
    const double light[3] = {-0.45, 0.55, 0.70};  // towards the light, unit length
    const double gold[3] = {0.95, 0.75, 0.30}, teal[3] = {0.15, 0.55, 0.60};
    for (int y = 0; y < HEIGHT; ++y)
        for (int x = 0; x < WIDTH; ++x) {
            const double dx = (x + 0.5 - cx) / radius, dy = (cy - y - 0.5) / radius;
            const double r = std::sqrt(dx * dx + dy * dy);
            const double coverage = std::clamp((1 - r) * radius + 0.5, 0.0, 1.0);
            std::uint8_t* p = image.pixels.data() + (std::size_t(y) * WIDTH + std::size_t(x)) * 4;
            if (coverage <= 0) {
                p[3] = 255;
                continue;
            }
            const double nz = std::sqrt(std::max(0.0, 1 - std::min(r, 1.0) * std::min(r, 1.0)));
            const double diffuse = std::max(0.0, dx * light[0] + dy * light[1] + nz * light[2]);
            // Blinn-Phong with the eye on +z: the half vector of the light and (0, 0, 1).
            const double h[3] = {light[0], light[1], light[2] + 1};
            const double hl = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
            const double specular = std::pow(std::max(0.0, (dx * h[0] + dy * h[1] + nz * h[2]) / hl), 40);
            const double t = 0.5 + 0.5 * std::sin(6 * (std::atan2(dx, nz) + turn));
            for (int c = 0; c < 3; ++c) {
                const double albedo = gold[c] * t + teal[c] * (1 - t);
                const double v = (albedo * (0.08 + 0.85 * diffuse) + 0.5 * specular) * coverage;
                p[c] = std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255));
            }
            p[3] = 255;
        }
    return image;
}

const std::vector<core::Image>& turntable() {
    static const std::vector<core::Image> frames = [] {
        std::vector<core::Image> v;
        for (int f = 0; f < FRAMES; ++f) v.push_back(turntableFrame(f));
        return v;
    }();
    return frames;
}

void encodeTurntable(benchmark::State& state, io::AnimationFormat format, const char* extension) {
    const std::vector<core::Image>& frames = turntable();
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / ("lightlab-animation-bench-" + std::to_string(getpid()) + extension);
    using Clock = std::chrono::steady_clock;
    double addSeconds = 0, finishSeconds = 0;
    for (auto _ : state) {
        try {
            const auto start = Clock::now();
            io::AnimationWriter writer(file, format, WIDTH, HEIGHT, 25, false);
            for (const core::Image& frame : frames) writer.add(frame);
            const auto added = Clock::now();
            writer.finish();
            addSeconds += std::chrono::duration<double>(added - start).count();
            finishSeconds += std::chrono::duration<double>(Clock::now() - added).count();
        } catch (const std::exception& e) {
            state.SkipWithError(e.what());
            break;
        }
    }
    std::error_code error;
    const auto bytes = std::filesystem::file_size(file, error);
    std::filesystem::remove(file, error);
    const double n = double(std::max<benchmark::IterationCount>(state.iterations(), 1));
    state.counters["add_ms"] = addSeconds / n * 1e3;
    state.counters["finish_ms"] = finishSeconds / n * 1e3;
    if (bytes != static_cast<std::uintmax_t>(-1)) state.counters["file_MB"] = double(bytes) / 1e6;
}

void BM_EncodeTurntableGif(benchmark::State& state) { encodeTurntable(state, io::AnimationFormat::Gif, ".gif"); }
void BM_EncodeTurntableWebp(benchmark::State& state) { encodeTurntable(state, io::AnimationFormat::WebP, ".webp"); }
BENCHMARK(BM_EncodeTurntableGif)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EncodeTurntableWebp)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
