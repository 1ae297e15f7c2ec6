#include "core/Quantise.h"

#include <cmath>
#include <limits>

namespace lightlab::core {
namespace {

using Colour = std::array<float, 3>;

float squared(float x) { return x * x; }

// The nearest of a palette's colours (squared RGB distance). The palette is searched in the order
// of green outward from the colour's own green, and the search stops in a direction once green
// alone is farther than the best found: some tens of colours looked at instead of 256.
class NearestColour {
public:
    explicit NearestColour(const std::vector<Colour>& palette) : mIndex(palette.size()) {
        for (std::size_t i = 0; i < palette.size(); ++i) mIndex[i] = i;
        std::sort(mIndex.begin(), mIndex.end(),
                  [&](std::size_t a, std::size_t b) { return palette[a][1] < palette[b][1]; });
        for (std::size_t i : mIndex) mSorted.push_back(palette[i]);
    }

    std::size_t operator()(const Colour& c) const {
        const std::size_t n = mSorted.size();
        std::size_t up = std::size_t(
            std::lower_bound(mSorted.begin(), mSorted.end(), c[1], [](const Colour& p, float g) { return p[1] < g; }) -
            mSorted.begin());
        std::ptrdiff_t down = std::ptrdiff_t(up) - 1;
        float best = std::numeric_limits<float>::infinity();
        std::size_t bestAt = 0;
        auto consider = [&](std::size_t i) {
            const float d =
                squared(mSorted[i][0] - c[0]) + squared(mSorted[i][1] - c[1]) + squared(mSorted[i][2] - c[2]);
            if (d < best) {
                best = d;
                bestAt = i;
            }
        };
        bool goUp = true, goDown = true;
        while (goUp || goDown) {
            if (goUp) {
                if (up < n && squared(mSorted[up][1] - c[1]) < best)
                    consider(up++);
                else
                    goUp = false;
            }
            if (goDown) {
                if (down >= 0 && squared(mSorted[std::size_t(down)][1] - c[1]) < best)
                    consider(std::size_t(down--));
                else
                    goDown = false;
            }
        }
        return mIndex[bestAt];
    }

private:
    std::vector<std::size_t> mIndex;  // the palette's index of each sorted colour
    std::vector<Colour> mSorted;
};

// A cell for the quantiser: its mean colour, weighted by its pixels.
struct Point {
    Colour c;
    double w;
};

// A range of points with their sums, for the squared error about their mean.
struct Box {
    std::size_t begin = 0, end = 0;
    double w = 0;
    std::array<double, 3> s{}, q{};  // sums of w c and w c^2 per channel

    void add(const Point& p) {
        w += p.w;
        for (int a = 0; a < 3; ++a) {
            s[a] += p.w * p.c[a];
            q[a] += p.w * p.c[a] * p.c[a];
        }
    }
    double spread(int a) const { return q[a] - s[a] * s[a] / w; }
    double error() const { return spread(0) + spread(1) + spread(2); }
    Colour mean() const { return {float(s[0] / w), float(s[1] / w), float(s[2] / w)}; }
};

Box measure(const std::vector<Point>& points, std::size_t begin, std::size_t end) {
    Box box;
    box.begin = begin;
    box.end = end;
    for (std::size_t i = begin; i < end; ++i) box.add(points[i]);
    return box;
}

// Cuts the box across its channel of largest spread where the two halves' summed squared error is
// least (a variance-minimising median cut). False where its points cannot be told apart.
bool split(std::vector<Point>& points, const Box& box, Box& low, Box& high) {
    int axis = 0;
    for (int a = 1; a < 3; ++a)
        if (box.spread(a) > box.spread(axis)) axis = a;
    std::sort(points.begin() + std::ptrdiff_t(box.begin), points.begin() + std::ptrdiff_t(box.end),
              [axis](const Point& a, const Point& b) { return a.c[axis] < b.c[axis]; });
    // The total squared error is fixed, so the best cut has the largest sum of |s|^2 / w over its halves.
    Box below;
    double best = -1;
    std::size_t bestAt = 0;
    for (std::size_t j = box.begin; j + 1 < box.end; ++j) {
        below.add(points[j]);
        if (points[j + 1].c[axis] == points[j].c[axis]) continue;
        double value = 0;
        const double wAbove = box.w - below.w;
        for (int a = 0; a < 3; ++a) {
            const double sAbove = box.s[a] - below.s[a];
            value += below.s[a] * below.s[a] / below.w + sAbove * sAbove / wAbove;
        }
        if (value > best) {
            best = value;
            bestAt = j + 1;
        }
    }
    if (bestAt == 0) return false;
    low = measure(points, box.begin, bestAt);
    high = measure(points, bestAt, box.end);
    return true;
}

// k-means (Lloyd) passes after the median cut: each palette colour moves to the mean of the
// points nearest it. The cut is close to optimal already: two passes lower the benchmark
// turntable's mean error by 1 % (further passes by hardly more), for some 15 ms.
constexpr int KMEANS_PASSES = 2;

void refine(const std::vector<Point>& points, std::vector<Colour>& palette) {
    for (int pass = 0; pass < KMEANS_PASSES; ++pass) {
        const NearestColour nearest(palette);
        std::vector<std::array<double, 4>> sums(palette.size(), {0, 0, 0, 0});
        for (const Point& p : points) {
            std::array<double, 4>& sum = sums[nearest(p.c)];
            for (int a = 0; a < 3; ++a) sum[a] += p.w * p.c[a];
            sum[3] += p.w;
        }
        for (std::size_t k = 0; k < palette.size(); ++k)
            if (sums[k][3] > 0)
                for (int a = 0; a < 3; ++a) palette[k][a] = float(sums[k][a] / sums[k][3]);
    }
}

std::array<std::uint8_t, 3> rounded(const Colour& c) {
    std::array<std::uint8_t, 3> out{};
    for (int a = 0; a < 3; ++a) out[std::size_t(a)] = std::uint8_t(std::lround(std::clamp(c[a], 0.0f, 255.0f)));
    return out;
}


}  // namespace

Quantised quantise(const std::vector<ColourCells::Cell>& cells, std::size_t size) {
    Quantised out;
    if (cells.size() <= size) {
        for (std::size_t i = 0; i < cells.size(); ++i) {
            out.palette.push_back(rounded(cells[i].mean()));
            out.cellIndex.push_back(std::uint8_t(i));
        }
        return out;
    }
    std::vector<Point> points;
    points.reserve(cells.size());
    for (const ColourCells::Cell& cell : cells) points.push_back({cell.mean(), double(cell.count)});
    std::vector<Box> boxes{measure(points, 0, points.size())};
    while (boxes.size() < size) {
        std::size_t worst = boxes.size();
        for (std::size_t i = 0; i < boxes.size(); ++i)
            if (boxes[i].end - boxes[i].begin > 1 && boxes[i].error() > 0 &&
                (worst == boxes.size() || boxes[i].error() > boxes[worst].error()))
                worst = i;
        Box low, high;
        if (worst == boxes.size() || !split(points, boxes[worst], low, high)) break;
        boxes[worst] = low;
        boxes.push_back(high);
    }
    std::vector<Colour> palette;
    for (const Box& box : boxes) palette.push_back(box.mean());
    refine(points, palette);
    std::vector<Colour> exact;  // the palette as written, 8 bits a channel
    for (const Colour& c : palette) {
        out.palette.push_back(rounded(c));
        exact.push_back({float(out.palette.back()[0]), float(out.palette.back()[1]), float(out.palette.back()[2])});
    }
    const NearestColour nearest(exact);
    out.cellIndex.reserve(cells.size());
    for (const ColourCells::Cell& cell : cells) out.cellIndex.push_back(std::uint8_t(nearest(cell.mean())));
    return out;
}

}  // namespace lightlab::core
