#pragma once
// The scene's parameters in one table: each one's name (the long option without its dashes and
// the scene file's key), type, range, default, help text and where it lives in SceneState. The
// command line (src/app/Options.cpp), the scene files' reader and writer (src/io/SceneFile.cpp),
// the window's title and every range error are derived from it: a new parameter is one row.
//
// The lights of a scene file ([[light]] tables) have a table of their own, LIGHT_FIELDS.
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

enum class ParameterType {
    Number,     // a decimal number in [lo, hi] (hi excluded where `upperOpen`)
    Integer,    // a whole number in [lo, hi]
    Flag,       // on or off
    Choice,     // one of `choices`
    Triple,     // three numbers, each in [lo, hi]; `nonZero`: not all 0
    Pair,       // two numbers, each in [lo, hi] (hi excluded where `upperOpen`); `ordered`: first <= second
    List,       // a comma-separated subset of `choices` (at least one)
    Path,       // a preset name of `choices` or a file (resolved by the caller: the pattern)
    Name,       // a name its setter looks up (a species of the table), any non-empty text here
};

// A parameter's value: a flag, a number, a text (Choice, Path) or several numbers or names.
using ParameterValue = std::variant<bool, double, std::string, std::vector<double>, std::vector<std::string>>;

// A wrong value: `what` is the part after the parameter's name ("must be a number in [0, 1]");
// `hint`, where there is one, is said after the value written (" (did you mean 'pisanka'?)").
struct ParameterError : std::runtime_error {
    explicit ParameterError(const std::string& what, std::string hint = {})
        : std::runtime_error(what), hint(std::move(hint)) {}
    std::string hint;
};

struct Parameter {
    std::string_view name;       // "ambient": --ambient on the command line, `ambient = 0.5` in a scene file
    ParameterType type;
    std::string_view valueName = {};  // for --help: "A", "R,G,B"
    double lo = 0.0, hi = 0.0;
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
    // Written into a mesh file by `export` (the object's shape and colours); every other
    // parameter belongs to the picture alone, and export notes that it changes nothing.
    bool mesh = false;
};

// Every parameter, in the order they are applied (the stage first: it brings its defaults; the
// egg's length before its preset, which is scaled to it; light 0's position before its spot axis).
std::span<const Parameter> parameters();
const Parameter* findParameter(std::string_view name);

// What a parameter allows, after "--name " or "key ": "must be a number in [0, 1]".
std::string allowedText(const Parameter& p);

// What to say after a wrong value, where it is plainly near a right one: " (did you mean
// 'pisanka'?)" for a misspelt choice, " (a colour's parts are fractions of 1: ...)" for a colour in
// 0-255; else empty. ParameterError's hint from parseParameter and checkParameter.
std::string valueHint(const Parameter& p, const ParameterValue& value);
// The same for the numbers of a colour (R,G,B in [0, 1]) written in 0-255.
std::string colourHint(const std::vector<double>& parts);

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

// Plain decimal numbers: digits, an optional sign, point and exponent; not "0x10", "inf", " 1".
std::optional<double> decimalNumber(std::string_view text);
// The shortest text that reads back as the same float (the same double for `isDouble`).
std::string shortestNumber(double value, bool isDouble = false);

// The fields of a [[light]] table in a scene file.
struct LightField {
    std::string_view name;        // "position"
    ParameterType type;           // Choice (type), Number, Triple or Pair
    double lo = 0.0, hi = 0.0;
    std::span<const std::string_view> choices = {};
    std::string_view help = {};
    bool nonZero = false, ordered = false, upperOpen = false;
    unsigned kinds = 7;           // the kinds that use it: bit 0 directional, 1 point, 2 spot
    void (*set)(LightSource&, const ParameterValue&) = nullptr;
    ParameterValue (*get)(const LightSource&) = nullptr;
};
std::span<const LightField> lightFields();
const LightField* findLightField(std::string_view name);
// The same checks as for a parameter, for a light's field.
void checkLightField(const LightField& f, ParameterValue& value);
std::string allowedText(const LightField& f);
std::string_view lightKindName(LightKind kind);
// A light written as KEY:VALUE pairs joined by ';', with the keys of the [[light]] tables
// ("type:spot;position:0,4,0;direction:0,-1,0;angles:15,25"): --light and the web page's
// address. The same defaults and checks as a scene file's table (light `index`'s ambient is 0.5
// for light 0, else 0); throws ParameterError.
LightSource parseLightSpec(const std::string& spec, int index);
// Every key the light's kind uses, as parseLightSpec reads it back to the same light.
std::string formatLightSpec(const LightSource& light);
std::optional<LightKind> parseLightKind(std::string_view name);

// One value of a parameter and where it came from, for messages: "--stacks" or
// "scene.toml:3:9: stacks".
struct Setting {
    const Parameter* parameter = nullptr;
    ParameterValue value;
    std::string origin;   // "--stacks", "scene.toml:3:9: stacks"
    std::string written;  // the value as written, quoted for messages ("'2'"); may be empty
};

// What the caller resolves that core cannot read: a pattern's preset or file.
struct PatternChoice {
    Ornament ornament;
    std::string name;  // for the title
    std::string file;  // the file it came from, empty for a preset
};
using PatternLoader = std::function<PatternChoice(const std::string& text, const std::string& origin)>;

// Everything a scene is made of: settings from a scene file and the command line (a later one of
// the same parameter replaces an earlier one), and the lights of a scene file.
struct SceneInput {
    std::vector<Setting> settings;
    std::optional<std::vector<LightSource>> lights;  // replaces the stage's lights
    std::string lightsOrigin;                        // "scene.toml" for messages
    // A scene file's `compare = "NAME=A,B"` (--compare's value, parsed by the caller), and where.
    std::optional<std::string> compare;
    std::string compareOrigin;
    void add(Setting setting);                       // replaces a setting of the same parameter
    const Setting* find(std::string_view name) const;
};

// Applies the input to a default state: the stage (and its lights), the scene file's lights,
// then every setting in the table's order; then checks what only the whole state can say (the
// egg, the lights). Throws ParameterError with the origin in front of each message.
SceneState buildScene(const SceneInput& input, const PatternLoader& loadPattern);

// What only the whole state can say is wrong with it, after every value passed its own check:
// no valid egg (`parameter` the egg size at fault, "egg-shift"; the message "no valid egg: ..."),
// or lights the model cannot use (`parameter` empty). buildScene, the panel and --compare ask it.
struct SceneProblem {
    std::string parameter;
    std::string message;
};
std::optional<SceneProblem> sceneProblem(const SceneState& state);

}  // namespace lightlab::core
