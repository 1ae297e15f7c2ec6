#include "core/CheckMasks.h"

#include "core/SceneState.h"

#include <cmath>

namespace lightlab::core::checking {

std::optional<Area> findArea(const Image& p, std::string& why, int rank) {
    if (p.width < MIN_SIZE || p.height < MIN_SIZE) {
        why = "the picture is " + std::to_string(p.width) + " x " + std::to_string(p.height) + " pixels: a screenshot of at least " +
              std::to_string(MIN_SIZE) + " x " + std::to_string(MIN_SIZE) + " is checked";
        return std::nullopt;
    }
    std::vector<std::uint32_t> histogram(1u << 15);
    const std::size_t count = std::size_t(p.width) * std::size_t(p.height);
    const auto bin = [&](std::size_t i) {
        const std::uint8_t* c = &p.pixels[i * 4];
        return (unsigned(c[0]) >> 3) << 10 | (unsigned(c[1]) >> 3) << 5 | (unsigned(c[2]) >> 3);
    };
    for (std::size_t i = 0; i < count; ++i) ++histogram[bin(i)];
    // The commonest bin, then the commonest of those not near it (noise spreads one colour over
    // neighbouring bins), and so on.
    std::vector<std::uint32_t> unpicked = histogram;
    unsigned mode = 0;
    for (int r = 0; r <= rank; ++r) {
        mode = unsigned(std::max_element(unpicked.begin(), unpicked.end()) - unpicked.begin());
        if (unpicked[mode] == 0) {
            why = "no background: no colour fills the rows and columns around a drawing";
            return std::nullopt;
        }
        const int mr = int(mode >> 10), mg = int(mode >> 5 & 31), mb = int(mode & 31);
        for (int dr = -2; dr <= 2; ++dr)
            for (int dg = -2; dg <= 2; ++dg)
                for (int db = -2; db <= 2; ++db) {
                    const int r2 = mr + dr, g2 = mg + dg, b2 = mb + db;
                    if (r2 >= 0 && g2 >= 0 && b2 >= 0 && r2 < 32 && g2 < 32 && b2 < 32)
                        unpicked[std::size_t(r2 << 10 | g2 << 5 | b2)] = 0;
                }
    }
    std::array<double, 3> sum{};
    for (std::size_t i = 0; i < count; ++i)
        if (bin(i) == mode)
            for (int c = 0; c < 3; ++c) sum[std::size_t(c)] += p.pixels[i * 4 + std::size_t(c)];
    Rgb seed{};
    for (int c = 0; c < 3; ++c) seed[std::size_t(c)] = std::uint8_t(std::lround(sum[std::size_t(c)] / histogram[mode]));
    const auto isBackground = [&](int x, int y) {
        return channelDifference(&p.pixels[(std::size_t(y) * std::size_t(p.width) + std::size_t(x)) * 4], seed) <=
               BACKGROUND_TOLERANCE;
    };
    int top = -1, bottom = -1;
    for (int y = 0; y < p.height; ++y) {
        int n = 0;
        for (int x = 0; x < p.width; ++x) n += isBackground(x, y);
        if (n >= BACKGROUND_ROW_SHARE * p.width) {
            if (top < 0) top = y;
            bottom = y;
        }
    }
    int left = -1, right = -1;
    for (int x = 0; top >= 0 && x < p.width; ++x) {
        int n = 0;
        for (int y = top; y <= bottom; ++y) n += isBackground(x, y);
        if (n >= BACKGROUND_ROW_SHARE * (bottom - top + 1)) {
            if (left < 0) left = x;
            right = x;
        }
    }
    const auto share = [](double part) { return std::to_string(int(std::lround(part * 100))) + "%"; };
    if (top < 0 || left < 0 || bottom - top + 1 < MIN_SIZE || right - left + 1 < MIN_SIZE ||
        double(bottom - top + 1) * double(right - left + 1) < 0.2 * double(count)) {
        why = "no background: no colour fills the rows and columns around a drawing (the commonest covers " +
              share(double(histogram[mode]) / double(count)) + " of the picture)";
        return std::nullopt;
    }
    Area a{left, top, right - left + 1, bottom - top + 1, seed};
    std::size_t border = 0, matching = 0;
    std::array<double, 3> mean{};
    const auto visit = [&](int x, int y) {
        ++border;
        if (!isBackground(x, y)) return;
        ++matching;
        for (int c = 0; c < 3; ++c) mean[std::size_t(c)] += p.pixels[(std::size_t(y) * std::size_t(p.width) + std::size_t(x)) * 4 + std::size_t(c)];
    };
    for (int x = left; x <= right; ++x) visit(x, top), visit(x, bottom);
    for (int y = top + 1; y < bottom; ++y) visit(left, y), visit(right, y);
    if (double(matching) < BORDER_SHARE * double(border)) {
        why = "no background: the border of the picture has no one colour (the commonest covers " +
              share(double(matching) / double(border)) + " of it)";
        return std::nullopt;
    }
    for (int c = 0; c < 3; ++c) a.background[std::size_t(c)] = std::uint8_t(std::lround(mean[std::size_t(c)] / double(matching)));
    return a;
}

std::vector<std::uint8_t> aligned(const Image& p, const Area& a, bool flip, int dx, int dy) {
    std::vector<std::uint8_t> out(std::size_t(a.width) * std::size_t(a.height) * 3);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const int sx = x + dx, sy0 = y + dy;
            const std::size_t o = (std::size_t(y) * std::size_t(a.width) + std::size_t(x)) * 3;
            if (sx < 0 || sx >= a.width || sy0 < 0 || sy0 >= a.height) {
                std::copy(a.background.begin(), a.background.end(), out.begin() + std::ptrdiff_t(o));
                continue;
            }
            const int sy = flip ? a.height - 1 - sy0 : sy0;
            const std::uint8_t* c = &p.pixels[(std::size_t(a.y + sy) * std::size_t(p.width) + std::size_t(a.x + sx)) * 4];
            std::copy(c, c + 3, out.begin() + std::ptrdiff_t(o));
        }
    return out;
}

Mask drawnMask(const std::vector<std::uint8_t>& rgb, const Rgb& background) {
    Mask m(rgb.size() / 3);
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = channelDifference(&rgb[i * 3], background) > DRAWN_TOLERANCE;
    return m;
}

Mask drawnMask(const Image& reference, const Rgb& background) {
    Mask m(std::size_t(reference.width) * std::size_t(reference.height));
    for (std::size_t i = 0; i < m.size(); ++i)
        m[i] = reference.pixels[i * 4 + 3] > 0 && channelDifference(&reference.pixels[i * 4], background) > DRAWN_TOLERANCE;
    return m;
}

Mask morph(const Mask& m, int width, int height, bool grow) {
    const auto pass = [&](const Mask& in, int step, int count, int lines, int lineStep) {
        Mask out(in.size());
        for (int line = 0; line < lines; ++line)
            for (int k = 0; k < count; ++k) {
                const std::size_t i = std::size_t(line) * std::size_t(lineStep) + std::size_t(k) * std::size_t(step);
                const bool before = k > 0 && in[i - std::size_t(step)], after = k + 1 < count && in[i + std::size_t(step)];
                out[i] = grow ? (before || in[i] || after) : (before && in[i] && after);
            }
        return out;
    };
    return pass(pass(m, 1, width, height, width), width, height, width, 1);
}

double outlineAgreement(const Mask& student, const Mask& reference, int width, int height, bool band, int dx, int dy) {
    Mask inner, outer;
    if (band) inner = morph(reference, width, height, false), outer = morph(reference, width, height, true);
    std::size_t both = 0, either = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(width) + std::size_t(x);
            if (band && outer[i] && !inner[i]) continue;
            const int sx = x + dx, sy = y + dy;
            const bool s = sx >= 0 && sy >= 0 && sx < width && sy < height &&
                           student[std::size_t(sy) * std::size_t(width) + std::size_t(sx)];
            both += s && reference[i];
            either += s || reference[i];
        }
    return either ? double(both) / double(either) : 0.0;
}

}  // namespace lightlab::core::checking
