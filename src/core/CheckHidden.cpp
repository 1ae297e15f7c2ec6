#include "core/CheckHidden.h"

#include "core/CheckMasks.h"
#include "core/Translate.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace lightlab::core {

namespace {

constexpr int SMALL_WIDTH = 160;         // the pictures drawn to find a revealing state
constexpr int SHOWN_DIFFERENCE = 8;      // a pixel shows a mistake: a channel differs by more than this (of 255)
constexpr double SHOWN_SHARE = 0.02;     // and this share of what either picture draws does
constexpr int REVEAL_CANDIDATES = 48;    // states tried, fewest key presses first
constexpr std::size_t RELEVANCE_STATES = 8;  // a mistake none of the first of them shows: not one of this stage

// The states tried: rotations on the arrow keys' steps, spread over the sphere's views, the
// fewest key presses from (0, 0) first (the README's 35, 40 among them).
std::vector<Reveal> candidates() {
    std::vector<Reveal> out;
    for (float x : {-40.0f, -25.0f, -10.0f, 10.0f, 20.0f, 35.0f})
        for (float y : {-60.0f, -35.0f, -15.0f, 15.0f, 40.0f, 60.0f, 135.0f, 200.0f}) out.push_back({x, y});
    std::stable_sort(out.begin(), out.end(), [](const Reveal& a, const Reveal& b) {
        return std::abs(a.rotateX) + std::abs(a.rotateY) < std::abs(b.rotateX) + std::abs(b.rotateY);
    });
    out.resize(std::min<std::size_t>(out.size(), REVEAL_CANDIDATES));
    return out;
}

// Whether two pictures (RGBA over transparent) differ by more than a faint shade.
bool shows(const Image& correct, const Image& mistaken) {
    std::size_t drawn = 0, differing = 0;
    for (std::size_t i = 0; i + 3 < correct.pixels.size(); i += 4) {
        const std::uint8_t* a = &correct.pixels[i];
        const std::uint8_t* b = &mistaken.pixels[i];
        if (a[3] == 0 && b[3] == 0) continue;
        ++drawn;
        differing += checking::channelDifference(a, b) > SHOWN_DIFFERENCE || (a[3] == 0) != (b[3] == 0);
    }
    return drawn > 0 && double(differing) >= SHOWN_SHARE * double(drawn);
}

}  // namespace

Hidden hiddenMistakes(const SceneState& state, const CheckRender& render, const std::vector<Mistake>& identical) {
    Hidden hidden;
    if (identical.empty()) return hidden;
    SceneState small = state;
    small.width = SMALL_WIDTH;
    small.height = std::max(MIN_SIZE, int(std::lround(double(SMALL_WIDTH) * state.height / std::max(1, state.width))));
    small.axes = false;
    small.mistake = Mistake::None;
    // The candidate states in turn: which of the mistakes each shows. A mistake none of the first
    // RELEVANCE_STATES shows is one this stage cannot show (a highlight's where there is none).
    const std::vector<Reveal> states = candidates();
    std::vector<bool> anywhere(identical.size()), dropped(identical.size());
    std::size_t bestCount = 0;
    for (std::size_t c = 0; c < states.size(); ++c) {
        if (c == RELEVANCE_STATES)
            for (std::size_t m = 0; m < identical.size(); ++m) dropped[m] = !anywhere[m];
        SceneState s = small;
        s.rotateX = states[c].rotateX;
        s.rotateY = states[c].rotateY;
        const Image correct = render(s);  // a copy: the next render may replace it
        std::size_t count = 0, wanted = 0;
        for (std::size_t m = 0; m < identical.size(); ++m) {
            if (dropped[m]) continue;
            ++wanted;
            SceneState mistaken = s;
            mistaken.mistake = identical[m];
            const bool seen = shows(correct, render(mistaken));
            anywhere[m] = anywhere[m] || seen;
            count += seen;
        }
        if (count > bestCount) {
            bestCount = count;
            hidden.reveal = states[c];
        }
        if (wanted == 0 || (count == wanted && c + 1 >= RELEVANCE_STATES)) break;
    }
    for (std::size_t m = 0; m < identical.size(); ++m)
        if (anywhere[m] && !dropped[m]) hidden.mistakes.push_back(identical[m]);
    if (hidden.mistakes.empty()) hidden.reveal.reset();
    return hidden;
}

std::string keyPresses(const Reveal& r) {
    const auto presses = [](float degrees, const char* up, const char* down) {
        const int n = int(std::lround(std::abs(degrees) / ROTATION_STEP_DEGREES));
        // The keys' names as the window's key list writes them, in every language.
        return n == 0 ? std::string() : fill(trn("%d press of %s", "%d presses of %s", n), {degrees > 0 ? up : down});
    };
    const std::string x = presses(r.rotateX, "Up", "Down"), y = presses(r.rotateY, "Right", "Left");
    if (x.empty() && y.empty()) return tr("no key presses");
    return x.empty() ? y : y.empty() ? x : fill(tr("%s and %s"), {x, y});
}

}  // namespace lightlab::core
