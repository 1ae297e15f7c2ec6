#pragma once
// The scene's parameters in one table: each one's name (the long option without its dashes and
// the scene file's key), type, range, default, help text and where it lives in SceneState. The
// command line (src/app/Options.cpp), the scene files' reader and writer (src/io/SceneFile.cpp),
// the window's title and every range error are derived from it: a new parameter is one row.
//
// The lights ([[light]] tables, --light) have a table of their own: core/LightSpec.h. Number
// text is core/NumberText.h, building a scene from settings core/SceneBuild.h.
#include "core/ParameterTypes.h"
#include "core/SceneState.h"

#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace lightlab::core {

struct Parameter {
    std::string_view name;       // "ambient": --ambient on the command line, `ambient = 0.5` in a scene file
    ParameterType type;
    std::string_view valueName = {};  // for --help: "A", "R,G,B"
    double lo = 0.0, hi = 0.0;
    // The panel's and the page's slider, where it is narrower than what is allowed (ambient: [0, 1]
    // of [-10, 10], the values a program without lightlab's clamp reaches); 0, 0: [lo, hi].
    double sliderLo = 0.0, sliderHi = 0.0;
    std::string_view rangeText = {};  // the range in words where it depends on another ("[0, L/2)")
    std::span<const std::string_view> choices = {};
    std::string_view defaultText = {};  // "0.5", "the stage's"; empty: none shown
    std::string_view help = {};
    std::string_view title = {};  // the window title's label, where the title shows it; empty: not shown
    bool nonZero = false, ordered = false, upperOpen = false;
    // A word taken in place of the value ("transparent" for the background), held as a text.
    std::string_view word = {};
    // Stores a checked value; throws ParameterError where it depends on other parameters
    // (--spot-dir without a position).
    void (*set)(SceneState&, const ParameterValue&) = nullptr;
    // The value in the state, or nothing where the state leaves it to the stage (an override
    // not given) or it lives in the lights (written as [[light]] tables).
    std::optional<ParameterValue> (*get)(const SceneState&) = nullptr;
    bool lightZero = false;  // a field of light 0 (written in its [[light]] table, not as a key)
    // For a field of light 0: the [[light]] key it sets, for the kinds of light in `lightKinds`
    // (bit 0 directional, 1 point, 2 spot: light-dir is a directional light's direction, spot-dir
    // a spot's), so that the panel edits light 0's key through its option.
    std::string_view lightField = {};
    unsigned lightKinds = 7;
    // Written into a mesh file by `export` (the object's shape and colours); every other
    // parameter belongs to the picture alone, and export notes that it changes nothing.
    bool mesh = false;
    // A picture file or a built-in image's name (the lighting maps): a scene file's relative path
    // is found beside the scene file, and written relative to the folder it is written to.
    bool file = false;
    // What the state draws where `get` gives nothing (the stage's object, its normals, ...): the
    // panel shows it.
    std::optional<ParameterValue> (*effective)(const SceneState&) = nullptr;
};
// The option of light 0's [[light]] key `field` for a light of this kind ("direction" of a spot:
// "spot-dir"), or null.
const Parameter* lightZeroParameter(std::string_view field, LightKind kind);

// Every parameter, in the order they are applied (the stage first: it brings its defaults; the
// egg's length before its preset, which is scaled to it; light 0's position before its spot axis).
std::span<const Parameter> parameters();
const Parameter* findParameter(std::string_view name);

// What a parameter allows, after "--name " or "key ": "must be a number in [0, 1]".
// With `arrays`, in a scene file's words: "must be an array of three numbers" where the command
// line writes "must be X,Y,Z, three numbers".
std::string allowedText(const Parameter& p, bool arrays = false);

// What to say after a wrong value, where it is plainly near a right one: " (did you mean
// 'pisanka'?)" for a misspelt choice, " (a colour's parts are fractions of 1: ...)" for a colour in
// 0-255; else empty. ParameterError's hint from parseParameter and checkParameter.
std::string valueHint(const Parameter& p, const ParameterValue& value);

// Reads a command-line value (`0.5`, `1,0,0`, `ambient,diffuse`, `true`) as the parameter's
// type, checked against its range; throws ParameterError(allowedText(p)).
ParameterValue parseParameter(const Parameter& p, const std::string& text);
// Checks (and normalises: a direction keeps its length, a list drops nothing) a value of the
// right shape from another source (a scene file); throws ParameterError(allowedText(p)).
void checkParameter(const Parameter& p, ParameterValue& value);
// The terms kept, as --terms writes them: {"ambient", "specular"}.
std::vector<std::string> termNames(const Terms& terms);

// What a state is written as (scene files, the web page's address), in the table's order: every
// parameter whose value the state holds, except light 0's fields (written with the lights) and
// the egg's sizes where a preset at its length or a measured species implies them (so that
// another --egg-length scales the preset).
std::vector<std::pair<const Parameter*, ParameterValue>> writtenParameters(const SceneState& state);

// Whether a parameter is kept in double (the egg's sizes), not float.
bool isDoubleParameter(const Parameter& p);
// The value as the command line writes it ("0.5", "1,0.5,0", "ambient,specular", "true"),
// exactly: read back, each number is the same float.
std::string formatParameter(const Parameter& p, const ParameterValue& value);

}  // namespace lightlab::core
