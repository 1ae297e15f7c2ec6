#pragma once
// The pictures a check compares, as masks: a screenshot's drawable area and its background, the
// area aligned (turned over, moved), what is drawn against the background, a mask grown or
// shrunk by a pixel, and how well two outlines agree. core/Check.cpp decides with them.
#include "core/Image.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

namespace lightlab::core::checking {

inline constexpr int BACKGROUND_TOLERANCE = 8;       // a pixel of the background: each channel within this of its colour
inline constexpr int DRAWN_TOLERANCE = 10;           // drawn: a channel farther than this from the background
// A lossy screenshot (JPEG): its compression rings about every edge for a few pixels and blurs
// flat colours by a few levels; what is drawn, and the fit, are judged with these instead.
inline constexpr int LOSSY_DRAWN_TOLERANCE = 32;
inline constexpr int LOSSY_TOLERANCE = 12;   // the fit's tolerance at least this (JPEG quality 75: 99% of pixels)
inline constexpr int LOSSY_EDGE_BAND = 4;    // pixels this near a change of colour left out of the fit
inline constexpr double BACKGROUND_ROW_SHARE = 0.3;  // rows and columns of the drawable area: this much background
inline constexpr int MAX_BORDER_TRIM = 4;            // a window manager's border: at most this many lines trimmed a side
inline constexpr double BORDER_SHARE = 0.5;          // the area's border: this much one colour, or there is no background

using Rgb = std::array<std::uint8_t, 3>;
using Mask = std::vector<std::uint8_t>;

// The largest of the three channels' differences.
inline int channelDifference(const std::uint8_t* a, const std::uint8_t* b) {
    return std::max({std::abs(int(a[0]) - int(b[0])), std::abs(int(a[1]) - int(b[1])), std::abs(int(a[2]) - int(b[2]))});
}
inline int channelDifference(const std::uint8_t* a, const Rgb& b) { return channelDifference(a, b.data()); }

// A drawable area of a screenshot: its place and its background colour.
struct Area {
    int x = 0, y = 0, width = 0, height = 0;
    Rgb background{};
};

// The drawable area: the rows and columns with at least BACKGROUND_ROW_SHARE of a common colour
// (a window's title bar and frame have little of it), from the first to the last; its background
// the mean of its border pixels of that colour. The colour is the `rank`-th most common (0: the
// commonest; the next ones for a screenshot whose desktop or frame covers more than the window).
// Nothing, with `why`, where there is none.
std::optional<Area> findArea(const Image& p, std::string& why, int rank);
// The area of the picture, rows turned over where `flip`, moved by (dx, dy): pixel (x, y) is the
// picture's (x + dx, y + dy), the background outside it. RGB, 3 bytes a pixel.
std::vector<std::uint8_t> aligned(const Image& p, const Area& a, bool flip, int dx, int dy);
// What is drawn (not the background) in an RGB picture.
Mask drawnMask(const std::vector<std::uint8_t>& rgb, const Rgb& background, int tolerance = DRAWN_TOLERANCE);
// What a reference (RGBA over a transparent background) draws that shows against the background.
Mask drawnMask(const Image& reference, const Rgb& background, int tolerance = DRAWN_TOLERANCE);
// The pixels of a picture (RGBA) next to a change of colour: a channel or alpha differs by more
// than DRAWN_TOLERANCE from the pixel to its right or below (both of the pair marked).
Mask edgeMask(const Image& picture);
// Pixels all of whose 8 neighbours (and itself) are in the mask; or any of them (grow). Outside
// the picture counts as not in it. Separable: along the rows, then along the columns.
Mask morph(const Mask& m, int width, int height, bool grow);
// Intersection over union of the student's drawing, moved by (dx, dy), and the reference's; with
// `band`, leaving out a band of a pixel either side of the reference's outline (where edge pixels
// may go either way: whether it is a picture of the scene at all). Without it every pixel counts
// (the field of view and the shift, to the pixel).
double outlineAgreement(const Mask& student, const Mask& reference, int width, int height, bool band, int dx = 0,
                        int dy = 0);

}  // namespace lightlab::core::checking
