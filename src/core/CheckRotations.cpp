#include "core/CheckRotations.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace lightlab::core {

namespace {

using namespace checking;

constexpr int SEARCH_WIDTH = 128;      // the small pictures compared
constexpr float COARSE_STEP = 20.0f;   // degrees, over [-180, 180) about both axes
constexpr std::size_t REFINED = 6;     // the coarse grid's best, refined on the keys' grid
constexpr double OUTLINE_TIE = 0.03;   // outlines within this agree as well: the colours decide

struct Small {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;
    Mask drawn;
};

// The area shrunk to `width` pixels across by a box filter.
Small shrink(const Image& picture, const Area& area, int width, int height, const Rgb& background, int tolerance, bool flip) {
    Small s{width, height, std::vector<std::uint8_t>(std::size_t(width) * std::size_t(height) * 3), {}};
    const double kx = double(area.width) / width, ky = double(area.height) / height;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int x0 = int(x * kx), x1 = std::max(x0 + 1, int((x + 1) * kx));
            const int y0 = int(y * ky), y1 = std::max(y0 + 1, int((y + 1) * ky));
            unsigned sum[3] = {};
            unsigned n = 0;
            for (int sy = y0; sy < std::min(y1, area.height); ++sy)
                for (int sx = x0; sx < std::min(x1, area.width); ++sx, ++n) {
                    const int row = flip ? area.height - 1 - sy : sy;
                    const std::uint8_t* c =
                        &picture.pixels[(std::size_t(area.y + row) * std::size_t(picture.width) + std::size_t(area.x + sx)) * 4];
                    for (int k = 0; k < 3; ++k) sum[k] += c[k];
                }
            for (int k = 0; k < 3; ++k)
                s.rgb[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3 + std::size_t(k)] = std::uint8_t(sum[k] / std::max(1u, n));
        }
    s.drawn = drawnMask(s.rgb, background, tolerance);
    return s;
}

struct Score {
    double outline = -1.0, colour = 1e9;
    Reveal at;
};

bool better(const Score& a, const Score& b) {
    if (a.outline > b.outline + OUTLINE_TIE) return true;
    if (b.outline > a.outline + OUTLINE_TIE) return false;
    return a.colour < b.colour;
}

}  // namespace

FoundRotations findRotations(const Image& picture, const Area& area, const SceneState& scene, const CheckRender& render,
                             int drawnTolerance, bool flip) {
    const int width = std::min(SEARCH_WIDTH, area.width);
    const int height = std::max(MIN_SIZE, int(std::lround(double(width) * area.height / area.width)));
    const Small student = shrink(picture, area, width, height, area.background, drawnTolerance, flip);
    SceneState s = scene;
    s.width = width;
    s.height = height;
    s.mistake = Mistake::None;
    s.samples = 1;
    s.transparentBackground = true;
    s.background = glm::vec3(area.background[0], area.background[1], area.background[2]) / 255.0f;
    // The axes stay put while the object turns, and a thin line shrunk is faint: their pixels (where
    // they show beside the unturned object) are left out, and the object drawn without them.
    Mask axes(student.drawn.size());
    if (scene.axes) {
        s.axes = true;
        const Image withAxes = render(s);
        s.axes = false;
        const Image& without = render(s);
        axes = drawnMask(withAxes, area.background, drawnTolerance);
        for (std::size_t i = 0; i < axes.size(); ++i)
            axes[i] = axes[i] && channelDifference(&withAxes.pixels[i * 4], &without.pixels[i * 4]) > 0;
        axes = morph(morph(axes, width, height, true), width, height, true);
    }
    s.axes = false;
    const auto score = [&](float rx, float ry) {
        s.rotateX = rx;
        s.rotateY = ry;
        const Image& drawn = render(s);
        std::size_t both = 0, either = 0;
        double error = 0.0;
        for (std::size_t i = 0; i < student.drawn.size(); ++i) {
            if (axes[i]) continue;
            const std::uint8_t* r = &drawn.pixels[i * 4];
            const bool d = r[3] > 0 && channelDifference(r, area.background) > drawnTolerance;
            both += d && student.drawn[i];
            either += d || student.drawn[i];
            if (d || student.drawn[i])
                error += r[3] > 0 ? channelDifference(&student.rgb[i * 3], r) : channelDifference(&student.rgb[i * 3], area.background);
        }
        return Score{either ? double(both) / double(either) : 0.0, either ? error / double(either) : 1e9, {rx, ry}};
    };
    std::vector<Score> coarse;
    for (float rx = -180.0f; rx < 180.0f; rx += COARSE_STEP)
        for (float ry = -180.0f; ry < 180.0f; ry += COARSE_STEP) coarse.push_back(score(rx, ry));
    std::sort(coarse.begin(), coarse.end(), [](const Score& a, const Score& b) { return a.outline > b.outline; });
    Score best = coarse.front();
    for (std::size_t k = 0; k < std::min(REFINED, coarse.size()); ++k)
        for (float dx = -10.0f; dx <= 10.0f; dx += ROTATION_STEP_DEGREES)
            for (float dy = -10.0f; dy <= 10.0f; dy += ROTATION_STEP_DEGREES) {
                const auto wrap = [](float a) { return a >= 180.0f ? a - 360.0f : a < -180.0f ? a + 360.0f : a; };
                const Score c = score(wrap(coarse[k].at.rotateX + dx), wrap(coarse[k].at.rotateY + dy));
                if (better(c, best)) best = c;
            }
    return {best.at, best.outline};
}

}  // namespace lightlab::core
