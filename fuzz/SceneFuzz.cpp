// libFuzzer target: the scene-file reader. The input is the text of a scene file.
//   - a SceneError or ParameterError is the expected end of bad input: its message must be one
//     printable line of at most 1000 bytes (FuzzCheck.h);
//   - an accepted scene must be drawable: 1 to 8 valid lights, every number finite and in the
//     parameter table's range, and it must write out and read back as the same state;
//   - any other exception escapes and is a crash.
// Patterns are presets only here (a file named in the input is refused, not read).
// Built by LIGHTLAB_FUZZ=ON (cmake --preset fuzz); run by scripts/fuzz.sh.
#include "FuzzCheck.h"
#include "io/PatternFile.h"
#include "io/SceneFile.h"
#include "core/SceneBuild.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace {

using namespace lightlab;

core::PatternChoice presetsOnly(const std::string& text, const std::string&) {
    if (text.ends_with(".toml") || text.ends_with(".TOML")) throw core::ParameterError("no files while fuzzing");
    try {
        io::Pattern p = io::loadPattern(text);
        return {p.ornament, p.name, ""};
    } catch (const io::PatternError& e) {
        fuzz::checkMessage("PatternError", e.what());
        throw core::ParameterError(e.what());
    }
}


// Each value within its row's range (from the tables), and what only the whole state can say.
void checkState(const core::SceneState& s) {
    if (auto problem = core::validateLights(s.lights)) fuzz::fail("an accepted scene with bad lights", *problem);
    fuzz::checkRows(s);
    for (const core::LightSource& l : s.lights)
        if (!fuzz::finite(l.position) || !fuzz::finite(l.direction) || !fuzz::finite(l.attenuation))
            fuzz::fail("an accepted light with a number that is not finite", "");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    core::SceneState state;
    try {
        state = core::buildScene(io::parseScene(text, "fuzz.toml", "."), presetsOnly);
    } catch (const io::SceneError& e) {
        fuzz::checkMessage("SceneError", e.what());
        return 0;
    } catch (const core::ParameterError& e) {
        fuzz::checkMessage("ParameterError", e.what());
        return 0;
    }
    checkState(state);
    const std::string written = io::writeScene(state, ".");
    core::SceneState back;
    try {
        back = core::buildScene(io::parseScene(written, "written.toml", "."), presetsOnly);
    } catch (const std::exception& e) {
        fuzz::fail("an accepted scene that does not read back", e.what());
    }
    if (!(back == state)) fuzz::fail("an accepted scene that reads back as another state", written);
    return 0;
}
