#pragma once
// Pisanka patterns as TOML (toml++): layers of motifs in wax-resist order, lightest first, each
// layer one colour. The format, with every motif's keys, is in docs/patterns.md; the presets are
// patterns/*.toml, embedded in the binary.
//
//   name = "hutsul"
//   background = "#1a1a1a"            # the last dye: shows where no layer covers the shell
//   [[layer]]
//   color = "#f4efe2"                 # or [r, g, b], each 0..1
//   motifs = [ { kind = "band", s = 0.5, width = 0.02 } ]
#include "core/Ornament.h"
#include "core/SceneState.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::io {

// An error in a pattern: "SOURCE:LINE:COLUMN: what was expected".
// The message is made one printable line (core::oneLine) whatever the file held.
struct PatternError : std::runtime_error {
    explicit PatternError(const std::string& message);
};

// The largest pattern file read; anything larger is refused before it is read.
constexpr std::size_t MAX_PATTERN_BYTES = 1 << 20;

struct Pattern {
    std::string name;
    std::string description;
    core::Ornament ornament;
    // Remarks that are no error: a layer lighter than the one before it (in wax resist each
    // dye is darker than the last, so such a colour could not come out as drawn).
    std::vector<std::string> notes;
};

// Parses TOML text; `source` names it in errors. Throws PatternError.
Pattern parsePattern(std::string_view text, const std::string& source);

// A motif kind's name as pattern files write it ("dots", "wolf-teeth", ...).
std::string_view motifKindName(core::MotifKind kind);

// The preset names ("classic", then patterns/*.toml without the extension).
std::vector<std::string> patternPresetNames();

// A preset by name, or a .toml (or .TOML) file by path; throws PatternError (an unknown name, a
// path that is not a regular file of at most MAX_PATTERN_BYTES, an unreadable file, or an error in
// it). A FIFO or a device is refused without being opened for reading.
Pattern loadPattern(const std::string& presetOrFile);

// The key P: the preset after the state's pattern (the first after the last, or after a file),
// shown on the pisanka (the object becomes one where it has no ornament), in its own dyes.
void nextPatternPreset(core::SceneState& state);

}  // namespace lightlab::io
