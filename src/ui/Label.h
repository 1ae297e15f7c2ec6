#pragma once
// Text drawn into a picture on the CPU, in Dear ImGui's embedded font (ProggyClean, 13 pixels),
// each font pixel `scale` x `scale` picture pixels: the labels of a side-by-side comparison,
// the same bytes in the window as in `lightlab render`.
#include "core/Image.h"

#include <array>
#include <cstdint>
#include <string_view>

namespace lightlab::ui {

// The height in pixels of one line of text at this scale.
int labelHeight(int scale);
// The width in pixels of `text` at this scale.
int labelWidth(std::string_view text, int scale);
// Draws `text` (ASCII; anything else as '?') in `color` (white unless given) with its top-left
// corner at (x, y) of the image, blending by the font's coverage (alpha too: over a transparent
// background the text is opaque); what falls outside the image, or outside the columns
// [clipLeft, clipRight), is left out.
void drawLabel(core::Image& image, int x, int y, std::string_view text, int scale, int clipLeft = 0,
               int clipRight = 1 << 30, std::array<std::uint8_t, 3> color = {255, 255, 255});

}  // namespace lightlab::ui
