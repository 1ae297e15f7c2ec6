#include "app/Options.h"

#include "core/EggPresets.h"
#include "core/Text.h"
#include "core/Shapes.h"
#include "io/AtomicFile.h"
#include "io/MeshFile.h"
#include "io/PatternFile.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <cstdlib>
#include <glm/geometric.hpp>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <vector>

namespace lightlab::app {
namespace {

std::string got(const std::string& text) { return ", got " + core::quoted(text); }

// A plain decimal number: digits with an optional sign, point and exponent. Hexadecimal
// ("0x10", "0x1p3"), "inf", "nan" and spaces are not numbers a user means here.
bool isDecimal(const std::string& t) {
    std::size_t i = 0, digits = 0;
    const auto digit = [&](std::size_t k) { return k < t.size() && std::isdigit(static_cast<unsigned char>(t[k])); };
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    while (digit(i)) ++i, ++digits;
    if (i < t.size() && t[i] == '.') {
        ++i;
        while (digit(i)) ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
        if (!digit(i)) return false;
        while (digit(i)) ++i;
    }
    return i == t.size();
}

// Reads a whole string as one finite decimal number.
std::optional<double> toNumber(const std::string& text) {
    if (!isDecimal(text)) return std::nullopt;
    const double v = std::strtod(text.c_str(), nullptr);
    if (!std::isfinite(v)) return std::nullopt;
    return v;
}

std::string number(double v) {
    std::ostringstream text;
    text << v;
    return text.str();
}

// A number in [lo, hi], as written (in double: the egg's profile is evaluated in double; a float
// field takes it rounded). Sizes have a lo > 0 that a float holds, so that no mesh collapses.
double numberIn(const std::string& option, const std::string& text, double lo, double hi) {
    const auto v = toNumber(text);
    if (!v || *v < lo || *v > hi)
        throw UsageError(option + " must be a number in [" + number(lo) + ", " + number(hi) + "]" + got(text));
    return *v;
}

int integerIn(const std::string& option, const std::string& text, int lo, int hi) {
    const auto v = toNumber(text);
    if (!v || *v != std::floor(*v) || *v < lo || *v > hi || text.find_first_of(".eE") != std::string::npos)
        throw UsageError(option + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" +
                         got(text));
    return int(*v);
}

std::optional<glm::dvec3> toTriple(const std::string& text) {
    std::vector<double> values;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = text.find(',', start);
        const auto v = toNumber(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (!v) return std::nullopt;
        values.push_back(*v);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (values.size() != 3) return std::nullopt;
    return glm::dvec3(values[0], values[1], values[2]);
}

std::optional<std::pair<int, int>> toPair(const std::string& text) {
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos) return std::nullopt;
    const std::string xs = text.substr(0, comma), ys = text.substr(comma + 1);
    const auto x = toNumber(xs), y = toNumber(ys);
    if (!x || !y || (xs + ys).find_first_of(".eE") != std::string::npos || std::abs(*x) > 1e6 || std::abs(*y) > 1e6)
        return std::nullopt;
    return std::pair<int, int>(int(*x), int(*y));
}

glm::vec3 colorTriple(const std::string& option, const std::string& text) {
    const auto v = toTriple(text);
    if (!v || glm::any(glm::lessThan(*v, glm::dvec3(0.0))) || glm::any(glm::greaterThan(*v, glm::dvec3(1.0))))
        throw UsageError(option + " must be R,G,B with each a number in [0, 1]" + got(text));
    return glm::vec3(*v);
}

glm::vec3 direction(const std::string& option, const std::string& text) {
    const auto v = toTriple(text);
    // Normalised in double: a tiny but non-zero vector would underflow when squared in float.
    const glm::dvec3 d = v ? *v / std::max({std::abs(v->x), std::abs(v->y), std::abs(v->z), 1e-300}) : glm::dvec3(0.0);
    const double length = glm::length(d);
    if (!v || !(length > 0.0) || !std::isfinite(length))
        throw UsageError(option + " must be X,Y,Z, three numbers not all zero" + got(text));
    return glm::vec3(d / length);
}

template <class Enum>
Enum named(const std::string& option, const std::string& text, std::optional<Enum> (*parse)(std::string_view),
           const char* allowed) {
    if (auto v = parse(text)) return *v;
    throw UsageError(option + " must be one of " + allowed + got(text));
}

// The commands an option belongs to; given to another, CLI11 leaves it over and the message says
// where it belongs.
enum : unsigned { VIEW = 1, RENDER = 2, EXPORT = 4, PROBE = 8, ALL = 15 };
constexpr const char* COMMAND_NAMES[] = {"view", "render", "export", "probe"};

// Every option is read as text and checked after CLI11 has split the command line, so that each
// error names its option and the range it allows in one line.
struct OptionSpec {
    const char* name;
    const char* value;  // how --help shows its value
    const char* help;
    unsigned commands = ALL;
};
const OptionSpec OPTIONS[] = {
    {"--stage", "S", "ambient | diffuse | ellipsoid | pisanka (default diffuse)"},
    {"--object", "O", "cube | ellipsoid | hugelschaffer | universal-egg | pisanka: overrides the stage's object"},
    {"--ambient", "A", "A_l, the ambient light, 0..1 (default 0.5)"},
    {"--light-color", "R,G,B", "C_l, each 0..1 (default 1,1,1)"},
    {"--light-dir", "X,Y,Z", "L, the direction the light travels, not all zero; normalised (default 0,-1,0)"},
    {"--object-color", "R,G,B", "C_m, each 0..1 (default: the stage's)"},
    {"--rotate-x", "DEG", "rot_x in degrees, -36000..36000 (default 0)"},
    {"--rotate-y", "DEG", "rot_y in degrees, -36000..36000 (default 0)"},
    {"--egg-a", "A", "the ellipsoid's a, half its length along X, 0.001..100 (default 1.3)"},
    {"--egg-b", "B", "the ellipsoid's b, its largest radius, 0.001..100 (default 0.7)"},
    {"--egg-preset", "NAME", "an egg shape: hen | guillemot | ostrich | ural-owl | pear (docs/eggs.md)"},
    {"--egg-length", "L", "the egg's length along X, 0.001..1000 (default 2.6)"},
    {"--egg-breadth", "B", "its largest diameter, 0.001..1000 (default 1.9)"},
    {"--egg-shift", "W", "how far the widest point lies towards the blunt end, in [0, L/2) (default 0.15)"},
    {"--egg-d4", "D", "the diameter at L/4 from the pointed end (universal egg and pisanka; default: Hugelschaffer's)"},
    {"--pattern", "P", "the pisanka's ornament: a preset (classic, hutsul, bukovina, lemko, opole, podlasie, sorbian) "
                       "or a .toml file (docs/patterns.md)"},
    {"--stacks", "N", "segments along X, 3..4096 (default 50; eggs 96)"},
    {"--slices", "N", "segments around X, 3..4096 (default 10; eggs 96)"},
    {"--normals", "M", "flat (per quad, eq. 7-12) | smooth (analytic) (default flat; eggs smooth)"},
    {"--width", "W", "picture or window width in pixels, 16..8192 (default 800)"},
    {"--height", "H", "picture or window height in pixels, 16..8192 (default 600)"},
    {"--zoom", "Z", "narrows the field of view for close-ups, 1..10 (default 1: 45 degrees)"},
    {"--scale", "S", "positions times S, 0.000001..1000000 (default 1; 10 makes a 2.6-unit egg 26 mm long in STL)",
     EXPORT},
    {"-o,--output", "FILE", "render: the PNG (default lightlab.png); export: .obj, .ply, .stl or .glb (default "
                            "lightlab.obj); window: F12's first screenshot (the next ones are numbered after it)",
     VIEW | RENDER | EXPORT},
    {"--at", "X,Y", "the pixel to explain, from the top-left corner (default: the centre)", PROBE},
    {"--screenshot-dir", "DIR", "the folder F12 saves numbered screenshots into (default: the current folder)", VIEW},
};
struct FlagSpec {
    const char* name;
    const char* help;
};
const FlagSpec FLAGS[] = {
    {"--two-sided", "use |A_d| as eq. 3 writes it, instead of max(0, A_d)"},
    {"--no-axes", "do not draw the axes"},
};

// The option names as typed ("-o,--output" is typed "--output" or "-o").
std::vector<std::string> spellings(const char* name) {
    std::vector<std::string> out;
    std::string all = name;
    for (std::size_t start = 0; start <= all.size();) {
        const std::size_t comma = std::min(all.find(',', start), all.size());
        out.push_back(all.substr(start, comma - start));
        start = comma + 1;
    }
    return out;
}

// "export", "view and render", "view, render and export".
std::string commandsOf(unsigned mask) {
    std::vector<std::string> names;
    for (unsigned i = 0; i < 4; ++i)
        if (mask & (1u << i)) names.emplace_back(COMMAND_NAMES[i]);
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i)
        list += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
    return list;
}

// The options of one command (the window's on the top level too), as text.
class RawOptions {
public:
    RawOptions(CLI::App& app, unsigned command) {
        for (const OptionSpec& spec : OPTIONS) {
            if (!(spec.commands & command)) continue;
            // Given twice, the last one counts (a script may append an override).
            mOptions[spec.name] = app.add_option(spec.name, mValues[spec.name], spec.help)
                                      ->type_name(spec.value)
                                      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
        }
        // A flag takes --two-sided, --two-sided=true or --two-sided=false (and refuses other values).
        for (const FlagSpec& spec : FLAGS) mFlags[spec.name] = app.add_flag(spec.name, mFlagValues[spec.name], spec.help);
    }
    std::optional<std::string> value(const std::string& name) const {
        const auto at = mOptions.find(name);
        if (at == mOptions.end() || at->second->count() == 0) return std::nullopt;
        return mValues.at(name);
    }
    // A flag's value when it was given, else nothing.
    std::optional<bool> flag(const std::string& name) const {
        if (mFlags.at(name)->count() == 0) return std::nullopt;
        return mFlagValues.at(name);
    }
    // The options given here, by their table name.
    std::vector<std::string> given() const {
        std::vector<std::string> names;
        for (const auto& [name, option] : mOptions)
            if (option->count() > 0) names.push_back(name);
        for (const auto& [name, option] : mFlags)
            if (option->count() > 0) names.push_back(name);
        return names;
    }

private:
    std::map<std::string, std::string> mValues;
    std::map<std::string, bool> mFlagValues;
    std::map<std::string, CLI::Option*> mOptions, mFlags;
};

// The command's options, then those given on the top level before the command.
class Given {
public:
    Given(const RawOptions& command, const RawOptions* top) : mCommand(command), mTop(top) {}
    std::optional<std::string> operator[](const std::string& name) const {
        if (auto v = mCommand.value(name)) return v;
        return mTop ? mTop->value(name) : std::nullopt;
    }
    bool flag(const std::string& name) const {
        if (auto v = mCommand.flag(name)) return *v;
        return mTop && mTop->flag(name).value_or(false);
    }
    bool has(const std::string& name) const {
        const bool isFlag = std::any_of(std::begin(FLAGS), std::end(FLAGS), [&](const FlagSpec& f) { return name == f.name; });
        return isFlag ? flag(name) : bool((*this)[name]);
    }

private:
    const RawOptions& mCommand;
    const RawOptions* mTop;
};

// The egg: a preset's proportions at --egg-length, then each parameter given overrides; the
// result must be a valid egg (core::eggProblem), whichever object is drawn.
void interpretEgg(const Given& o, core::SceneState& s) {
    const auto length = o["--egg-length"];
    if (length) s.egg.length = numberIn("--egg-length", *length, 0.001, 1000.0);
    if (auto v = o["--egg-preset"]) {
        const core::EggPreset* preset = core::findEggPreset(*v);
        if (!preset) {
            std::string names;
            for (const core::EggPreset& p : core::eggPresets()) names += (names.empty() ? "" : ", ") + std::string(p.name);
            throw UsageError("--egg-preset must be one of " + names + got(*v));
        }
        s.egg = core::scaledEgg(*preset, s.egg.length);
        s.eggPreset = preset->name;
    }
    if (auto v = o["--egg-breadth"]) s.egg.breadth = numberIn("--egg-breadth", *v, 0.001, 1000.0);
    if (auto v = o["--egg-shift"]) {
        const auto w = toNumber(*v);
        if (!w || *w < 0 || *w >= s.egg.length / 2)
            throw UsageError("--egg-shift must be a number in [0, L/2) = [0, " + number(s.egg.length / 2) + ")" + got(*v));
        s.egg.shift = *w;
    }
    if (auto v = o["--egg-d4"]) s.egg.d4 = numberIn("--egg-d4", *v, 0.001, 1000.0);
    if (auto problem = core::eggProblem(s.egg.length, s.egg.breadth, s.egg.shift, s.egg.d4)) {
        const std::string option = problem->parameter == "length"    ? "--egg-length"
                                   : problem->parameter == "breadth" ? "--egg-breadth"
                                   : problem->parameter == "shift"   ? "--egg-shift"
                                                                     : "--egg-d4";
        throw UsageError(option + ": no valid egg: " + problem->message);
    }
}

// Notes for options that change nothing in what this command makes (the window is left out: its
// keys can switch to a stage or object where they act).
std::vector<std::string> unusedOptions(Command command, const Given& o, const core::SceneState& s) {
    using core::ObjectKind;
    std::vector<std::string> notes;
    if (command == Command::View) return notes;
    const ObjectKind object = s.effectiveObject();
    const std::string the = "the " + std::string(core::objectName(object));
    auto unused = [&](std::initializer_list<const char*> names, const std::string& why) {
        std::string list;
        for (const char* n : names)
            if (o.has(n)) list += (list.empty() ? "" : ", ") + std::string(n);
        if (!list.empty()) notes.push_back(list + " changes nothing here: " + why);
    };
    if (object != ObjectKind::Pisanka) unused({"--pattern"}, the + " has no ornament (it decorates the pisanka)");
    if (object != ObjectKind::Ellipsoid) unused({"--egg-a", "--egg-b"}, "they shape the ellipsoid, not " + the);
    if (!s.isEgg())
        unused({"--egg-preset", "--egg-length", "--egg-breadth", "--egg-shift", "--egg-d4"},
               "they shape the eggs (hugelschaffer, universal-egg, pisanka), not " + the);
    else if (object == ObjectKind::Hugelschaffer)
        unused({"--egg-d4"}, "Hugelschaffer's egg has no D (the universal egg and the pisanka do)");
    if (object == ObjectKind::Cube)
        unused({"--stacks", "--slices", "--normals"}, "the cube has six flat faces, whatever they say");
    if (command == Command::Export && o.has("--object"))
        unused({"--stage"}, "--object chooses the object, and export writes no lighting");
    if (command == Command::Export) {
        unused({"--ambient", "--light-color", "--light-dir", "--rotate-x", "--rotate-y", "--width", "--height", "--zoom",
                "--two-sided", "--no-axes"},
               "export writes the object's shape and colours, not a picture");
    } else if (s.lightingModel() == core::LightingModel::Ambient) {
        unused({"--light-dir", "--two-sided", "--normals"}, "the ambient stage's eq. 1 has no light direction");
    }
    return notes;
}

void checkOutput(Command command, const std::string& text) {
    const std::filesystem::path path(text);
    const bool named = !path.filename().empty() && path.stem() != "" && path.stem().string()[0] != '.';
    if (command == Command::Export) {
        if (!named || !io::meshFormatFromPath(path)) throw UsageError("-o must name a .obj, .ply, .stl or .glb file" + got(text));
    } else if (!named || !core::endsWithIgnoringCase(text, ".png")) {
        throw UsageError("-o must name a .png file" + got(text));
    }
    const std::filesystem::path dir = io::folderOf(path);
    std::error_code error;
    if (!std::filesystem::is_directory(dir, error))
        throw UsageError("-o: the folder " + core::quoted(dir.string()) + " does not exist: create it first (mkdir -p " +
                         core::quoted(dir.string()) + ") or name a file in another folder");
    if (std::filesystem::is_directory(path, error)) throw UsageError("-o names a folder, not a file" + got(text));
}

CommandLine interpret(Command command, const Given& o) {
    CommandLine c;
    c.command = command;
    core::SceneState& s = c.state;
    using namespace core;
    if (auto v = o["--stage"])
        applyStage(s, named<Stage>("--stage", *v, parseStage, "ambient, diffuse, ellipsoid, pisanka, specular, point, spot, lights"));
    if (auto v = o["--object"])
        s.object = named<ObjectKind>("--object", *v, parseObject, "cube, ellipsoid, hugelschaffer, universal-egg, pisanka");
    if (auto v = o["--ambient"]) s.lights[0].ambient = numberIn("--ambient", *v, 0.0, 1.0);
    if (auto v = o["--light-color"]) s.lights[0].color = colorTriple("--light-color", *v);
    if (auto v = o["--light-dir"]) s.lights[0].direction = direction("--light-dir", *v);
    if (auto v = o["--object-color"]) s.objectColor = colorTriple("--object-color", *v);
    if (auto v = o["--rotate-x"]) s.rotateX = numberIn("--rotate-x", *v, -36000.0, 36000.0);
    if (auto v = o["--rotate-y"]) s.rotateY = numberIn("--rotate-y", *v, -36000.0, 36000.0);
    if (auto v = o["--egg-a"]) s.eggA = numberIn("--egg-a", *v, 0.001, 100.0);
    if (auto v = o["--egg-b"]) s.eggB = numberIn("--egg-b", *v, 0.001, 100.0);
    interpretEgg(o, s);
    if (auto v = o["--pattern"]) {
        try {
            io::Pattern pattern = io::loadPattern(*v);
            for (const std::string& note : pattern.notes) c.notes.push_back("--pattern " + core::quoted(*v) + ": " + note);
            s.pattern = std::move(pattern.ornament);
            s.patternName = pattern.name;
        } catch (const io::PatternError& e) {
            throw UsageError("--pattern " + std::string(e.what()));
        }
    }
    if (auto v = o["--scale"]) c.scale = numberIn("--scale", *v, 1e-6, 1e6);
    if (auto v = o["--stacks"]) s.stacks = integerIn("--stacks", *v, MIN_SEGMENTS, MAX_SEGMENTS);
    if (auto v = o["--slices"]) s.slices = integerIn("--slices", *v, MIN_SEGMENTS, MAX_SEGMENTS);
    if (auto v = o["--normals"]) s.normals = named<NormalMode>("--normals", *v, parseNormals, "flat, smooth");
    if (auto v = o["--width"]) s.width = integerIn("--width", *v, MIN_SIZE, MAX_SIZE);
    if (auto v = o["--height"]) s.height = integerIn("--height", *v, MIN_SIZE, MAX_SIZE);
    if (auto v = o["--zoom"]) s.zoom = numberIn("--zoom", *v, MIN_ZOOM, MAX_ZOOM);
    s.twoSided = o.flag("--two-sided");
    s.axes = !o.flag("--no-axes");

    if (auto v = o["-o,--output"]) {
        checkOutput(command, *v);
        c.output = *v;
    } else if (command != Command::View) {
        c.output = command == Command::Export ? "lightlab.obj" : "lightlab.png";
    }
    c.probeX = s.width / 2;
    c.probeY = s.height / 2;
    if (auto v = o["--at"]) {
        const auto xy = toPair(*v);
        if (!xy || xy->first < 0 || xy->first >= s.width || xy->second < 0 || xy->second >= s.height)
            throw UsageError("--at must be X,Y, whole numbers inside the " + std::to_string(s.width) + " x " +
                             std::to_string(s.height) + " picture" + got(*v));
        c.probeX = xy->first;
        c.probeY = xy->second;
    }
    c.screenshotDir = o["--screenshot-dir"].value_or(".");
    std::error_code error;
    if (c.screenshotDir.empty() || !std::filesystem::is_directory(c.screenshotDir, error))
        throw UsageError("--screenshot-dir must name an existing folder" + got(c.screenshotDir));
    for (std::string& note : unusedOptions(command, o, s)) c.notes.push_back(std::move(note));
    return c;
}

// " (did you mean x?)" when one of `known` is close to what was written.
std::string didYouMean(const std::string& written, const std::vector<std::string>& known) {
    if (written.size() <= 3) return "";  // "-w", "--h": too short to guess from
    const std::string best = core::closest(written, std::vector<std::string_view>(known.begin(), known.end()));
    return best.empty() ? "" : " (did you mean " + best + "?)";
}

// What CLI11 left over (allow_extras): an unknown option, one of another command, a misspelt
// command or a stray argument, said with what was probably meant.
[[noreturn]] void leftOver(const std::string& arg, Command command, bool commandGiven) {
    const std::string where = commandGiven ? std::string(COMMAND_NAMES[int(command)]) : "lightlab";
    const std::string help = commandGiven ? "lightlab " + where + " --help" : "lightlab --help";
    if (arg.size() > 1 && arg[0] == '-') {
        const std::string name = arg.substr(0, arg.find('='));
        std::vector<std::string> here;
        for (const OptionSpec& spec : OPTIONS)
            for (const std::string& spelling : spellings(spec.name)) {
                if (spelling == name && !commandGiven)
                    throw UsageError(name + " is not an option of the window: it is for " + commandsOf(spec.commands) +
                                     ", written after the command (lightlab " + commandsOf(spec.commands & ~VIEW) + " " +
                                     name + " ...)");
                if (spelling == name)
                    throw UsageError(name + " is not an option of " + where + ": it is for " + commandsOf(spec.commands) +
                                     " (see " + help + ")");
                if (spec.commands & (1u << int(command))) here.push_back(spelling);
            }
        for (const FlagSpec& spec : FLAGS) here.emplace_back(spec.name);
        here.emplace_back("--help");
        throw UsageError("unknown option " + core::quoted(name) + didYouMean(name, here) + "; see " + help);
    }
    if (!commandGiven) {
        const std::vector<std::string> commands{"view", "render", "export", "probe", "help"};
        throw UsageError("unknown command " + core::quoted(arg) + didYouMean(arg, commands) +
                         "; the commands are view, render, export, probe and help");
    }
    const std::string hint = std::filesystem::path(arg).has_extension() ? " (to name the file, write -o " + core::quoted(arg) + ")" : "";
    throw UsageError("unexpected argument " + core::quoted(arg) + " after " + where + hint + "; see " + help);
}

}  // namespace

std::optional<CommandLine> parseCommandLine(int argc, const char* const* argv) {
    CLI::App app{"lightlab: the lighting model of real-time graphics, after the lab sheet "
                 "\"Basics of the OpenGL lighting model\" (docs/lab.md).\n"
                 "With no command it opens the window; render draws headless into a PNG; export writes the "
                 "object as OBJ, PLY, STL or glTF binary; probe explains one pixel.",
                 "lightlab"};
    app.set_version_flag("--version", "lightlab 0.1.0");
    app.allow_extras();
    RawOptions top(app, VIEW);
    CLI::App* subcommands[4] = {
        app.add_subcommand("view", "open the window (the default)"),
        app.add_subcommand("render", "draw the scene headless (EGL) into a PNG (-o)"),
        app.add_subcommand("export", "write the object to a mesh file (-o): .obj, .ply, .stl or .glb, by extension"),
        app.add_subcommand("probe", "explain one pixel (--at X,Y): the surface point, its normal and every term of the "
                                    "equations, beside the pixel lightlab renders"),
    };
    std::vector<std::unique_ptr<RawOptions>> raw;
    for (unsigned i = 0; i < 4; ++i) {
        subcommands[i]->allow_extras();
        raw.push_back(std::make_unique<RawOptions>(*subcommands[i], 1u << i));
    }
    CLI::App* help = app.add_subcommand("help", "show the help of lightlab or of one command (lightlab help render)");
    std::string topic;
    help->add_option("command", topic, "view, render, export or probe")->type_name("COMMAND");
    subcommands[1]->footer("Example:\n  lightlab render --stage pisanka --pattern hutsul --zoom 2.4 -o hutsul.png");
    subcommands[2]->footer("Example:\n  lightlab export --object pisanka --egg-preset hen --scale 20 -o hen.stl");
    subcommands[3]->footer("Example:\n  lightlab probe --stage diffuse --rotate-y 30 --at 400,250");
    app.footer(
        "Examples:\n"
        "  lightlab                                        the window (keys: arrows, F1/F2, 1-4, N, O, E, P, F12, Esc)\n"
        "  lightlab render --stage ambient --ambient 0.8 -o ambient.png\n"
        "  lightlab render --stage pisanka --pattern hutsul --zoom 2.4 -o hutsul.png\n"
        "  lightlab export --object pisanka --egg-preset hen --scale 20 -o hen.stl\n"
        "  lightlab probe --stage diffuse --rotate-y 30 --at 400,250\n"
        "  lightlab help render                            the options of one command\n"
        "Exit status: 0 success, 2 a usage error (one line naming the option), 1 a runtime failure.");
    app.require_subcommand(0, 1);
    for (int i = 1; i < argc; ++i)
        if (std::string_view(argv[i]) == "--")
            throw UsageError("'--' means nothing to lightlab: every argument is an option with its value, or a command");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) {  // --help, --version
            app.exit(e, std::cout, std::cerr);
            return std::nullopt;
        }
        std::string help = "lightlab --help";  // or the help of the command named first
        for (int i = 1; i < argc && help == "lightlab --help"; ++i)
            for (const char* name : COMMAND_NAMES)
                if (std::string_view(argv[i]) == name) help = "lightlab " + std::string(name) + " --help";
        throw UsageError(std::string(e.what()) + " (see " + help + ")");
    }
    if (help->parsed()) {
        if (topic.empty()) {
            std::cout << app.get_formatter()->make_help(&app, "lightlab", CLI::AppFormatMode::Normal);
            return std::nullopt;
        }
        for (CLI::App* sub : subcommands)
            if (sub->get_name() == topic) {
                std::cout << sub->help();
                return std::nullopt;
            }
        throw UsageError("help: unknown command " + core::quoted(topic) +
                         didYouMean(topic, {"view", "render", "export", "probe"}) +
                         "; the commands are view, render, export and probe");
    }
    int index = 0;
    for (int i = 0; i < 4; ++i)
        if (subcommands[i]->parsed()) index = i;
    const Command command = Command(index);
    const bool commandGiven = subcommands[index]->parsed();
    if (commandGiven && !subcommands[index]->remaining().empty())
        leftOver(subcommands[index]->remaining().front(), command, true);
    if (!app.remaining().empty()) leftOver(app.remaining().front(), command, false);
    // Options given before the command belong to the window; those the command lacks are refused.
    if (commandGiven)
        for (const std::string& name : top.given())
            for (const OptionSpec& spec : OPTIONS)
                if (spec.name == name && !(spec.commands & (1u << index)))
                    throw UsageError(spellings(spec.name).back() + " is not an option of " + COMMAND_NAMES[index] +
                                     ": it is for " + commandsOf(spec.commands));
    return commandGiven ? interpret(command, Given(*raw[std::size_t(index)], &top)) : interpret(command, Given(top, nullptr));
}

}  // namespace lightlab::app
