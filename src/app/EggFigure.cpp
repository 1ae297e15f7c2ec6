#include "app/EggFigure.h"

#include "core/Translate.h"
#include "core/EggPresets.h"
#include "core/Species.h"
#include "ui/Label.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lightlab::app {
namespace {

struct Rgb {
    std::uint8_t r, g, b;
};

void blend(core::Image& image, int x, int y, Rgb c, float alpha) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    std::uint8_t* p = &image.pixels[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 4];
    p[0] = std::uint8_t(std::lround(p[0] + (c.r - p[0]) * alpha));
    p[1] = std::uint8_t(std::lround(p[1] + (c.g - p[1]) * alpha));
    p[2] = std::uint8_t(std::lround(p[2] + (c.b - p[2]) * alpha));
    p[3] = 255;
}

void fill(core::Image& image, int x0, int y0, int x1, int y1, Rgb c) {
    for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) blend(image, x, y, c, 1.0f);
}

// A dot of radius r, its edge blended by coverage.
void dot(core::Image& image, double cx, double cy, double r, Rgb c, float alpha) {
    for (int y = int(cy - r - 1); y <= int(cy + r + 1); ++y)
        for (int x = int(cx - r - 1); x <= int(cx + r + 1); ++x) {
            const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
            const double cover = std::clamp(r + 0.5 - d, 0.0, 1.0);
            if (cover > 0) blend(image, x, y, c, alpha * float(cover));
        }
}

void text(core::Image& image, int x, int y, const std::string& words, int scale) { ui::drawLabel(image, x, y, words, scale); }

std::string decimal(double v) {
    char t[16];
    std::snprintf(t, sizeof t, "%.1f", v);
    return t;
}

}  // namespace

core::Image eggMorphospace(const EggPicture& picture) {
    constexpr int W = 1600, H = 1060, LEFT = 120, RIGHT = W - 50, TOP = 140, BOTTOM = H - 100;
    constexpr double A_LO = 0.0, A_HI = 0.5, E_LO = 0.05, E_HI = 0.75;
    core::Image image(W, H);
    fill(image, 0, 0, W, H, {22, 22, 26});
    const auto px = [&](double a) { return LEFT + (a - A_LO) / (A_HI - A_LO) * (RIGHT - LEFT); };
    const auto py = [&](double e) { return BOTTOM - (e - E_LO) / (E_HI - E_LO) * (BOTTOM - TOP); };
    // The grid, the axes and their numbers.
    for (int i = 0; i <= 5; ++i) {
        const double a = A_LO + 0.1 * i;
        fill(image, int(px(a)), TOP, int(px(a)) + 1, BOTTOM, {48, 48, 56});
        const std::string label = decimal(a);
        text(image, int(px(a)) - ui::labelWidth(label, 2) / 2, BOTTOM + 10, label, 2);
    }
    for (int i = 1; i <= 7; ++i) {
        const double e = 0.1 * i;
        fill(image, LEFT, int(py(e)), RIGHT, int(py(e)) + 1, {48, 48, 56});
        const std::string label = decimal(e);
        text(image, LEFT - 12 - ui::labelWidth(label, 2), int(py(e)) - ui::labelHeight(2) / 2, label, 2);
    }
    fill(image, LEFT, BOTTOM, RIGHT, BOTTOM + 2, {200, 200, 200});
    fill(image, LEFT - 2, TOP, LEFT, BOTTOM + 2, {200, 200, 200});
    const std::string xTitle = core::tr("asymmetry (pointed towards the right)");
    text(image, (LEFT + RIGHT) / 2 - ui::labelWidth(xTitle, 2) / 2, BOTTOM + 50, xTitle, 2);
    text(image, LEFT - 100, TOP - 36, core::tr("ellipticity (elongated towards the top)"), 2);
    text(image, LEFT - 100, 20, core::tr("The average eggs of 1,400 bird species (Stoddard et al. 2017)"), 3);
    text(image, LEFT - 100, 66, core::tr("drawn by lightlab with Baker's profile: lightlab eggs --plot FILE.png; one egg: --egg-species NAME"), 2);
    // Every species, a dot.
    for (const core::Species& s : core::speciesTable()) dot(image, px(s.asymmetry), py(s.ellipticity), 2.6, {110, 165, 235}, 0.55f);
    // Some eggs at their points: the measured presets, and the extremes of the table.
    const auto table = core::speciesTable();
    const auto most = [&](auto better) {
        const core::Species* best = &table.front();
        for (const core::Species& s : table)
            if (better(s, *best)) best = &s;
        return best;
    };
    std::vector<const core::Species*> shown = {
        most([](const core::Species& a, const core::Species& b) { return a.asymmetry > b.asymmetry; }),
        most([](const core::Species& a, const core::Species& b) { return a.ellipticity < b.ellipticity; }),
        most([](const core::Species& a, const core::Species& b) { return a.ellipticity > b.ellipticity; }),
        most([](const core::Species& a, const core::Species& b) { return a.asymmetry < b.asymmetry; }),
    };
    for (const char* name : {"Gallus gallus", "Uria aalge", "Aptenodytes patagonicus", "Passer domesticus", "Gavia immer",
                             "Strix aluco", "Alca torda", "Apus apus"})
        if (const core::Species* s = core::findSpecies(name)) shown.push_back(s);
    for (const core::Species* s : shown) {
        core::SceneState state;
        state.object = core::ObjectKind::UniversalEgg;
        state.egg = core::speciesEgg(*s, state.egg.length);
        state.axes = false;
        state.width = 150;
        state.height = 110;
        state.zoom = 2.3f;
        state.rotateX = 10.0f;
        state.rotateY = 25.0f;
        state.lights[0].direction = glm::normalize(glm::vec3(-0.3f, -1.0f, -0.5f));
        state.lights[0].ambient = 0.35f;
        state.objectColor = glm::vec3(0.96f, 0.90f, 0.74f);
        const core::Image egg = picture(state);
        const int x0 = int(px(s->asymmetry)) - egg.width / 2, y0 = int(py(s->ellipticity)) - egg.height / 2;
        for (int y = 0; y < egg.height; ++y)
            for (int x = 0; x < egg.width; ++x) {
                const auto c = egg.at(x, y);
                if (c[0] || c[1] || c[2]) blend(image, x0 + x, y0 + y, {c[0], c[1], c[2]}, 1.0f);  // black: the background
            }
        dot(image, px(s->asymmetry), py(s->ellipticity), 4.0, {255, 120, 60}, 1.0f);
        text(image, x0 + egg.width / 2 - ui::labelWidth(s->key, 1) / 2, y0 + egg.height - 8, s->key, 1);
    }
    return image;
}

}  // namespace lightlab::app
