#pragma once
// --crop: a picture cut down to what is drawn in it (the object, its lines and labels), with a
// margin of the background around it.
#include "core/Image.h"

#include <array>
#include <cstdint>
#include <optional>

namespace lightlab::core {

struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;  // from the top-left corner
    bool operator==(const PixelRect&) const = default;
};

// The smallest rectangle holding every pixel that differs from `background` (RGBA; with alpha 0,
// a transparent background: every pixel with alpha > 0), or nothing where none does.
std::optional<PixelRect> drawnBounds(const Image& image, std::array<std::uint8_t, 4> background);
// The smallest rectangle holding both.
PixelRect united(const PixelRect& a, const PixelRect& b);
// `r` grown by `margin` on every side: the rectangle cropped() cuts, which may reach past the
// picture's edges (filled with the background there, so that the margin is always whole).
PixelRect withMargin(const PixelRect& r, int margin);
// The pixels of `image` in `r`; where `r` reaches past the image, `background`.
Image cropped(const Image& image, const PixelRect& r, std::array<std::uint8_t, 4> background);

}  // namespace lightlab::core
