#include "core/CheckSearch.h"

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
// The area (turned over where `flip`, as check's aligned() gives it) shrunk to width x height.
Small shrink(const Image& picture, const Area& area, int width, int height, int tolerance, bool flip) {
    const std::vector<std::uint8_t> rgb = aligned(picture, area, flip, 0, 0);
    Image whole(area.width, area.height);
    for (std::size_t i = 0; i < rgb.size() / 3; ++i) std::copy(&rgb[i * 3], &rgb[i * 3] + 3, &whole.pixels[i * 4]);
    const Image small = shrunk(whole, width, height);
    Small s{width, height, std::vector<std::uint8_t>(std::size_t(width) * std::size_t(height) * 3), {}};
    for (std::size_t i = 0; i < s.rgb.size() / 3; ++i) std::copy(&small.pixels[i * 4], &small.pixels[i * 4] + 3, &s.rgb[i * 3]);
    s.drawn = drawnMask(s.rgb, area.background, tolerance);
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

namespace {

// The screenshot's drawing shrunk, and the state's pictures at that size scored against it: the
// share of agreement of what is drawn (the axes' pixels left out: they stay put while the object
// turns, and a thin line shrunk is faint), then the colours' mean difference over it.
class SmallFit {
public:
    SmallFit(const Image& picture, const Area& area, const SceneState& scene, const CheckRender& render, int tolerance, bool flip)
        : mArea(area), mRender(render), mTolerance(tolerance) {
        const int width = std::min(SEARCH_WIDTH, area.width);
        const int height = std::max(MIN_SIZE, int(std::lround(double(width) * area.height / area.width)));
        mStudent = shrink(picture, area, width, height, tolerance, flip);
        mState = scene;
        mState.width = width;
        mState.height = height;
        mState.mistake = Mistake::None;
        mState.samples = 1;
        mState.transparentBackground = true;
        mState.background = glm::vec3(area.background[0], area.background[1], area.background[2]) / 255.0f;
        mAxes.assign(mStudent.drawn.size(), 0);
        if (scene.axes) {
            mState.axes = true;
            const Image withAxes = render(mState);
            mState.axes = false;
            const Image& without = render(mState);
            mAxes = drawnMask(withAxes, area.background, tolerance);
            for (std::size_t i = 0; i < mAxes.size(); ++i)
                mAxes[i] = mAxes[i] && channelDifference(&withAxes.pixels[i * 4], &without.pixels[i * 4]) > 0;
            mAxes = morph(morph(mAxes, width, height, true), width, height, true);
        }
        mState.axes = false;
    }
    // The state the scores start from (the scene's at the small size, without axes).
    SceneState& state() { return mState; }
    Score score() const {
        const Image& drawn = mRender(mState);
        std::size_t both = 0, either = 0;
        double error = 0.0;
        for (std::size_t i = 0; i < mStudent.drawn.size(); ++i) {
            if (mAxes[i]) continue;
            const std::uint8_t* r = &drawn.pixels[i * 4];
            const bool d = r[3] > 0 && channelDifference(r, mArea.background) > mTolerance;
            both += d && mStudent.drawn[i];
            either += d || mStudent.drawn[i];
            if (d || mStudent.drawn[i])
                error += r[3] > 0 ? channelDifference(&mStudent.rgb[i * 3], r) : channelDifference(&mStudent.rgb[i * 3], mArea.background);
        }
        return Score{either ? double(both) / double(either) : 0.0, either ? error / double(either) : 1e9,
                     {mState.rotateX, mState.rotateY}};
    }

private:
    const Area& mArea;
    const CheckRender& mRender;
    int mTolerance;
    Small mStudent;
    SceneState mState;
    Mask mAxes;
};

}  // namespace

FoundRotations findRotations(const Image& picture, const Area& area, const SceneState& scene, const CheckRender& render,
                             int drawnTolerance, bool flip) {
    SmallFit fit(picture, area, scene, render, drawnTolerance, flip);
    const auto score = [&](float rx, float ry) {
        fit.state().rotateX = rx;
        fit.state().rotateY = ry;
        return fit.score();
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

std::pair<double, double> findEllipsoid(const Image& picture, const Area& area, const SceneState& scene, const CheckRender& render,
                                        int drawnTolerance, bool flip) {
    SmallFit fit(picture, area, scene, render, drawnTolerance, flip);
    Score best;
    std::pair<double, double> shape{scene.eggA, scene.eggB};
    for (int a = 5; a <= 30; ++a)
        for (int b = 2; b <= 15; ++b) {
            fit.state().eggA = a / 10.0;
            fit.state().eggB = b / 10.0;
            const Score c = fit.score();
            if (better(c, best)) {
                best = c;
                shape = {a / 10.0, b / 10.0};
            }
        }
    return shape;
}

}  // namespace lightlab::core
