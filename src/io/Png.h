#pragma once
// PNG through libpng: 8-bit RGB, or RGBA where the picture has a transparent background; no gamma
// chunk (the values are written as computed); a resolution (pHYs, in dots a metre) where asked.
#include "core/Image.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace lightlab::io {

// The PNG file's bytes. Throws std::runtime_error when libpng fails.
// `dpi` > 0: the resolution written, for print (dots an inch, stored as whole dots a metre).
std::vector<std::uint8_t> encodePng(const core::Image& image, bool alpha = false, double dpi = 0.0);

// Atomic (io/AtomicFile.h); throws std::runtime_error naming the file on failure.
void writePng(const std::filesystem::path& path, const core::Image& image, bool alpha = false, double dpi = 0.0);

// Reads a PNG of any kind (grey, palette, 16 bits, with or without alpha) as 8-bit RGBA, composited
// over nothing (alpha kept), at most core::MAX_SIZE pixels a side (the largest picture lightlab
// draws; a larger one is refused before decoding). Throws std::runtime_error naming the file and
// what is wrong.
core::Image readPng(const std::filesystem::path& path);

}  // namespace lightlab::io
