#pragma once
// JPEG pictures read (a student's screenshot saved as .jpg): stb_image's decoder, baseline and
// progressive, grey or colour, as 8-bit RGBA (alpha 255). The size in the header is checked
// before anything is decoded.
#include "core/Image.h"

#include <filesystem>

namespace lightlab::io {

// Throws std::runtime_error naming the file and what is wrong (not a JPEG, truncated, larger than
// core::MAX_SIZE a side).
core::Image readJpeg(const std::filesystem::path& path);

// A picture a user gives (a screenshot): PNG or JPEG, told by its first bytes, not its name;
// `lossy` (if given) says whether it was a JPEG.
core::Image readPicture(const std::filesystem::path& path, bool* lossy = nullptr);

}  // namespace lightlab::io
