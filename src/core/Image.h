#pragma once
// An 8-bit RGBA picture, rows top to bottom (as PNG stores them), 4 bytes a pixel.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace lightlab::core {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  // width * height * 4

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h) * 4) {}

    // (x, y) from the top-left corner.
    std::array<std::uint8_t, 4> at(int x, int y) const {
        const std::size_t i = (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
        return {pixels[i], pixels[i + 1], pixels[i + 2], pixels[i + 3]};
    }
};

// A picture drawn over a transparent clear colour, multisampled, holds each edge pixel's colour
// already multiplied by its coverage (its alpha): divided back, as a PNG's straight alpha wants.
inline void unpremultiply(Image& image) {
    for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4) {
        const unsigned a = image.pixels[i + 3];
        if (a == 255) continue;
        for (std::size_t c = 0; c < 3; ++c)
            image.pixels[i + c] = a == 0 ? 0 : std::uint8_t(std::min(255u, (image.pixels[i + c] * 255u + a / 2) / a));
    }
}

// The picture at width x height by a box filter: each pixel the mean of the source pixels it
// covers (a thumbnail, or the small pictures a search compares).
inline Image shrunk(const Image& image, int width, int height) {
    Image out(width, height);
    const double kx = double(image.width) / width, ky = double(image.height) / height;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int x0 = int(x * kx), x1 = std::min(image.width, std::max(x0 + 1, int((x + 1) * kx)));
            const int y0 = int(y * ky), y1 = std::min(image.height, std::max(y0 + 1, int((y + 1) * ky)));
            unsigned sum[4] = {};
            unsigned n = 0;
            for (int sy = y0; sy < y1; ++sy)
                for (int sx = x0; sx < x1; ++sx, ++n)
                    for (std::size_t c = 0; c < 4; ++c)
                        sum[c] += image.pixels[(std::size_t(sy) * std::size_t(image.width) + std::size_t(sx)) * 4 + c];
            for (std::size_t c = 0; c < 4; ++c)
                out.pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4 + c] = std::uint8_t(sum[c] / std::max(1u, n));
        }
    return out;
}

}  // namespace lightlab::core
