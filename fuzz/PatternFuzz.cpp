// libFuzzer target: the pattern-file reader. The input is the text of a pattern file.
//   - a PatternError is the expected end of bad input: its message must be one printable line
//     of at most 1000 bytes (FuzzCheck.h);
//   - an accepted pattern must be drawable: finite numbers, colours in [0, 1], notes that are
//     one line each, and its ornament evaluated on the CPU without a sanitizer report;
//   - any other exception escapes and is a crash.
// Built by LIGHTLAB_FUZZ=ON (cmake --preset fuzz); run by scripts/fuzz.sh.
#include "FuzzCheck.h"
#include "io/PatternFile.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    lightlab::io::Pattern pattern;
    try {
        pattern = lightlab::io::parsePattern(text, "fuzz.toml");
    } catch (const lightlab::io::PatternError& e) {
        lightlab::fuzz::checkMessage("PatternError", e.what());
        return 0;
    }
    if (pattern.ornament.layers.empty()) lightlab::fuzz::fail("an accepted pattern without motifs", "");
    for (const std::string& note : pattern.notes) lightlab::fuzz::checkMessage("a note", note);
    lightlab::fuzz::checkOrnament(pattern.ornament, "an accepted pattern");
    return 0;
}
