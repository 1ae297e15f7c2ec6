#pragma once
// What `lightlab check` says of one screenshot: a few lines for a student, or one JSON object for
// a teacher's grading script (--json).
#include "core/Check.h"

#include <string>

namespace lightlab::app {

// The lines for a student; `diffPath` the differences' picture written, or empty (`wantedDiff`:
// one was asked for, -o).
std::string checkReport(const std::string& file, const core::CheckResult& r, const std::string& diffPath,
                        bool wantedDiff = false);
// What was found beside lightlab's conventions (the drawing's area, the background, the field
// of view, the object's size and colour), in one line.
std::string foundText(const core::CheckResult& r);
// What the lines say, in one sentence for every verdict: the JSON's `message` and the class
// report's.
std::string checkMessage(const core::CheckResult& r);
// One line of JSON: file, correct, verdict, mistake, variant, also_fits, within, mean_error,
// mistake_within, mistake_mean_error, pixels, background, fovy, flipped, size, area, shift,
// outline, candidates (each mistake that draws the picture: what, where, change, look), hidden,
// reveal (rotations and key presses that show the hidden ones), found (rotate_x, rotate_y,
// object_color, scale, egg_a, egg_b, fovy: each its value and whether it was given), scene, message, diff.
std::string checkJson(const std::string& file, const core::CheckResult& r, const std::string& diffPath);
// The same keys for a screenshot that could not be read (verdict "error", the reason in message).
std::string checkErrorJson(const std::string& file, const std::string& error);

}  // namespace lightlab::app
