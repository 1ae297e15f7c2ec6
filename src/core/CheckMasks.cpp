#include "core/CheckMasks.h"

#include "core/SceneState.h"
#include "core/Translate.h"

#include <cmath>
#include <iterator>

namespace lightlab::core::checking {

std::optional<Area> findArea(const Image& p, std::string& why, int rank) {
    if (p.width < MIN_SIZE || p.height < MIN_SIZE) {
        why = fill(tr("the picture is %s x %s pixels: a screenshot of at least %s x %s is checked"),
                   {std::to_string(p.width), std::to_string(p.height), std::to_string(MIN_SIZE), std::to_string(MIN_SIZE)});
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
            why = tr("no plain background shows around a drawing: give a screenshot of your program's window (or of its "
                     "drawing, read with glReadPixels)");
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
    // The rows that hold enough of the colour, in runs; the longest run is the area's, joined
    // across a gap where the gap's rows are of that colour at both of the area's side columns (the
    // object crossing the rows of a close-up), not where they are not (a window's title bar
    // between the area and a frame's border line of the same colour).
    const auto runs = [](const std::vector<bool>& q) {
        std::vector<std::pair<int, int>> out;
        for (int i = 0; i < int(q.size()); ++i)
            if (q[std::size_t(i)]) {
                if (out.empty() || out.back().second != i - 1) out.push_back({i, i});
                else out.back().second = i;
            }
        return out;
    };
    const auto longest = [](const std::vector<std::pair<int, int>>& r) {
        return std::max_element(r.begin(), r.end(), [](auto a, auto b) { return a.second - a.first < b.second - b.first; });
    };
    std::vector<bool> rowQualifies(std::size_t(p.height));
    for (int y = 0; y < p.height; ++y) {
        int n = 0;
        for (int x = 0; x < p.width; ++x) n += isBackground(x, y);
        rowQualifies[std::size_t(y)] = n >= BACKGROUND_ROW_SHARE * p.width;
    }
    const std::vector<std::pair<int, int>> rowRuns = runs(rowQualifies);
    int top = -1, bottom = -1, left = -1, right = -1;
    if (!rowRuns.empty()) {
        const auto main = longest(rowRuns);
        top = main->first;
        bottom = main->second;
        std::vector<bool> columnQualifies(std::size_t(p.width));
        for (int x = 0; x < p.width; ++x) {
            int n = 0;
            for (int y = top; y <= bottom; ++y) n += isBackground(x, y);
            columnQualifies[std::size_t(x)] = n >= BACKGROUND_ROW_SHARE * (bottom - top + 1);
        }
        const std::vector<std::pair<int, int>> columnRuns = runs(columnQualifies);
        const auto columns = longest(columnRuns);
        left = columns->first;
        right = columns->second;
        // Columns joined the same way, across a gap whose columns are of the colour at the top
        // and bottom rows.
        const auto sidesOfColour = [&](int from, int to, bool rows) {
            int n = 0;
            for (int i = from; i <= to; ++i)
                n += rows ? isBackground(left, i) && isBackground(right, i) : isBackground(i, top) && isBackground(i, bottom);
            return n >= 0.9 * (to - from + 1);
        };
        // A run beyond a gap joins where it is long itself (a close-up's background on both sides
        // of the object) or the gap is of the colour at the area's sides; a line or two beyond a
        // title bar (a frame's border) does not.
        const auto joins = [&](std::pair<int, int> run, int from, int to, bool rows) {
            return run.second - run.first + 1 >= MIN_SIZE || sidesOfColour(from, to, rows);
        };
        for (auto c = columns; c != columnRuns.begin() && joins(*std::prev(c), std::prev(c)->second + 1, left - 1, false);)
            left = (--c)->first;
        for (auto c = columns; std::next(c) != columnRuns.end() && joins(*std::next(c), right + 1, std::next(c)->first - 1, false);)
            right = (++c)->second;
        for (auto r = main; r != rowRuns.begin() && joins(*std::prev(r), std::prev(r)->second + 1, top - 1, true);)
            top = (--r)->first;
        for (auto r = main; std::next(r) != rowRuns.end() && joins(*std::next(r), bottom + 1, std::next(r)->first - 1, true);)
            bottom = (++r)->second;
    }
    // A window manager's border drawn in a pattern (twm's: black and white by turns) holds the
    // colour in half its pixels, as many as a row of the area does: the area's edge lines are
    // trimmed where one holds far less of it than a line just inside (a line of the area's own, a
    // close-up's object included, changes little from the next).
    if (top >= 0 && left >= 0) {
        const auto lineShare = [&](bool row, int at, int from, int to) {
            int n = 0;
            for (int i = from; i <= to; ++i) n += row ? isBackground(i, at) : isBackground(at, i);
            return double(n) / double(std::max(1, to - from + 1));
        };
        const auto trimmed = [&](int& edge, int inward, bool row, int from, int to, int other) {
            for (int k = 0; k < MAX_BORDER_TRIM && (edge - other) * -inward > MIN_SIZE; ++k) {
                const double here = lineShare(row, edge, from, to);
                double inside = 0.0;
                for (int d = 1; d <= MAX_BORDER_TRIM; ++d) inside = std::max(inside, lineShare(row, edge + d * inward, from, to));
                if (here >= 0.9 || inside < here + 0.3) break;
                edge += inward;
            }
        };
        trimmed(top, +1, true, left, right, bottom);
        trimmed(bottom, -1, true, left, right, top);
        trimmed(left, +1, false, top, bottom, right);
        trimmed(right, -1, false, top, bottom, left);
    }
    const auto share = [](double part) { return std::to_string(int(std::lround(part * 100))) + "%"; };
    if (top < 0 || left < 0 || bottom - top + 1 < MIN_SIZE || right - left + 1 < MIN_SIZE ||
        double(bottom - top + 1) * double(right - left + 1) < 0.2 * double(count)) {
        why = fill(tr("no plain background shows around a drawing (no one colour fills a window's worth of rows and columns; "
                      "the commonest covers %s of the picture): give a screenshot of your program's window (or of its "
                      "drawing, read with glReadPixels)"),
                   {share(double(histogram[mode]) / double(count))});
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
        why = fill(tr("no plain background shows at the drawing's edge (the commonest colour covers %s of it): give a "
                      "screenshot in which some background shows all round the object"),
                   {share(double(matching) / double(border))});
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

Mask drawnMask(const std::vector<std::uint8_t>& rgb, const Rgb& background, int tolerance) {
    Mask m(rgb.size() / 3);
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = channelDifference(&rgb[i * 3], background) > tolerance;
    return m;
}

Mask drawnMask(const Image& reference, const Rgb& background, int tolerance) {
    Mask m(std::size_t(reference.width) * std::size_t(reference.height));
    for (std::size_t i = 0; i < m.size(); ++i)
        m[i] = reference.pixels[i * 4 + 3] > 0 && channelDifference(&reference.pixels[i * 4], background) > tolerance;
    return m;
}

Mask edgeMask(const Image& picture) {
    const int w = picture.width, h = picture.height;
    Mask m(std::size_t(w) * std::size_t(h));
    const auto differs = [&](std::size_t a, std::size_t b) {
        const std::uint8_t* p = &picture.pixels[a * 4];
        const std::uint8_t* q = &picture.pixels[b * 4];
        return channelDifference(p, q) > DRAWN_TOLERANCE || std::abs(int(p[3]) - int(q[3])) > DRAWN_TOLERANCE;
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
            if (x + 1 < w && differs(i, i + 1)) m[i] = m[i + 1] = 1;
            if (y + 1 < h && differs(i, i + std::size_t(w))) m[i] = m[i + std::size_t(w)] = 1;
        }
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
