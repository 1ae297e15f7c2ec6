#include "core/Crop.h"

#include <algorithm>
#include <cstring>

namespace lightlab::core {

std::optional<PixelRect> drawnBounds(const Image& image, std::array<std::uint8_t, 4> background) {
    const bool clear = background[3] == 0;
    const auto drawn = [&](const std::uint8_t* p) {
        return clear ? p[3] != 0 : std::memcmp(p, background.data(), 4) != 0;
    };
    int x0 = image.width, y0 = image.height, x1 = -1, y1 = -1;
    for (int y = 0; y < image.height; ++y) {
        const std::uint8_t* row = image.pixels.data() + std::size_t(y) * std::size_t(image.width) * 4;
        int first = -1, last = -1;
        for (int x = 0; x < image.width; ++x)
            if (drawn(row + std::size_t(x) * 4)) {
                first = x;
                break;
            }
        if (first < 0) continue;
        for (int x = image.width - 1; x >= first; --x)
            if (drawn(row + std::size_t(x) * 4)) {
                last = x;
                break;
            }
        x0 = std::min(x0, first);
        x1 = std::max(x1, last);
        y0 = std::min(y0, y);
        y1 = y;
    }
    if (x1 < 0) return std::nullopt;
    return PixelRect{x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

PixelRect united(const PixelRect& a, const PixelRect& b) {
    const int x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
    return {x0, y0, std::max(a.x + a.width, b.x + b.width) - x0, std::max(a.y + a.height, b.y + b.height) - y0};
}

PixelRect withMargin(const PixelRect& r, int margin) {
    return {r.x - margin, r.y - margin, r.width + 2 * margin, r.height + 2 * margin};
}

Image cropped(const Image& image, const PixelRect& r, std::array<std::uint8_t, 4> background) {
    Image out(r.width, r.height);
    for (std::size_t i = 0; i < out.pixels.size(); i += 4) std::memcpy(&out.pixels[i], background.data(), 4);
    // The part of r inside the image, row by row.
    const int x0 = std::max(0, r.x), x1 = std::min(image.width, r.x + r.width);
    const int y0 = std::max(0, r.y), y1 = std::min(image.height, r.y + r.height);
    for (int y = y0; y < y1 && x0 < x1; ++y)
        std::memcpy(&out.pixels[(std::size_t(y - r.y) * std::size_t(r.width) + std::size_t(x0 - r.x)) * 4],
                    &image.pixels[(std::size_t(y) * std::size_t(image.width) + std::size_t(x0)) * 4], std::size_t(x1 - x0) * 4);
    return out;
}

}  // namespace lightlab::core
