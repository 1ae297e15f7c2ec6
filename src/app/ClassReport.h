#pragma once
// A class's screenshots checked at once, for the teacher: one HTML page a browser opens with no
// other file (the pictures inside it as data: addresses), a summary (how many right, with each
// mistake, unexplained, not of the scene, unreadable, as bars) and a row for each screenshot,
// sortable by student or verdict; and the same rows as CSV for a spreadsheet or an LMS.
#include "app/Submissions.h"
#include "core/Check.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace lightlab::app {

struct ClassRow {
    Submission submission;
    std::optional<core::CheckResult> result;  // without its differences' picture; none: unreadable
    std::string error;                        // why it could not be read (or its scene file could not)
    std::vector<std::uint8_t> thumbnail;      // PNG: the screenshot, small
    std::vector<std::uint8_t> differences;    // PNG: the differences' picture, small (none: not of the scene)
};

// The thumbnail's width in pixels at most, and the differences picture's.
constexpr int THUMBNAIL_WIDTH = 200, DIFFERENCES_WIDTH = 480;

// The picture made at most `width` pixels wide (a box filter), as a PNG.
std::vector<std::uint8_t> smallPng(const core::Image& picture, int width);

// The rows' verdict as the report and the CSV name it: "correct", "mistake", "unexplained",
// "not-the-scene", "error".
std::string verdictName(const ClassRow& row);

// Atomic writes (io/AtomicFile.h); throw std::runtime_error naming the file.
void writeClassReport(const std::string& path, const std::vector<ClassRow>& rows);
// The columns student, file, verdict, correct, mistake, also_fits, hidden, within, mean_error,
// message (RFC 4180: every field quoted where it holds a comma, a quote or a line break; lists
// joined by spaces).
void writeClassCsv(const std::string& path, const std::vector<ClassRow>& rows);

}  // namespace lightlab::app
