#include "app/Options.h"

#include "app/CommandTable.h"
#include "app/OptionRules.h"
#include "app/OptionsReference.h"
#include "app/Outputs.h"

#include "core/EggPresets.h"
#include "core/Parameters.h"
#include "core/Text.h"
#include "core/Shapes.h"
#include "core/Species.h"
#include "io/AtomicFile.h"
#include "io/MeshFormat.h"
#include "io/PatternFile.h"
#include "io/SceneFile.h"
#include "core/LightSpec.h"
#include "core/NumberText.h"
#include "core/SceneBuild.h"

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
#include <span>
#include <sstream>
#include <tuple>
#include <vector>

namespace lightlab::app {
namespace {

std::string got(const std::string& text) { return ", got " + core::quoted(text); }

std::optional<double> toNumber(const std::string& text) { return core::decimalNumber(text); }

std::string number(double v) {
    std::ostringstream text;
    text << v;
    return text.str();
}

// A number in [lo, hi], as written (in double: the egg's profile is evaluated in double; a float
// field takes it rounded). Sizes have a lo > 0 that a float holds, so that no mesh collapses.
double numberIn(const std::string& option, const std::string& text, double lo, double hi, bool whole = false) {
    const auto v = toNumber(text);
    if (!v || *v < lo || *v > hi || (whole && (*v != std::floor(*v) || text.find_first_of(".eE") != std::string::npos)))
        throw UsageError(option + " must be " + (whole ? "a whole number" : "a number") + " in [" + number(lo) + ", " +
                         number(hi) + "]" + got(text));
    return *v;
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

// A scene file to write (--save-scene, --scene-out): a .toml file in a folder that exists.
std::string sceneFileToWrite(const std::string& option, const std::string& value) {
    const std::filesystem::path path(value);
    const bool named = !path.filename().empty() && path.stem() != "" && path.stem().string()[0] != '.';
    if (!named || !core::endsWithIgnoringCase(value, ".toml")) throw UsageError(option + " must name a .toml file" + got(value));
    std::error_code error;
    if (!std::filesystem::is_directory(io::folderOf(value), error))
        throw UsageError(option + ": the folder " + core::quoted(io::folderOf(value).string()) + " does not exist");
    if (std::filesystem::is_directory(path, error)) throw UsageError(option + " names a folder, not a file" + got(value));
    return value;
}

// The options of one command (the window's on the top level too), as text.
class RawOptions {
public:
    RawOptions(CLI::App& app, unsigned command) {
        for (const OptionSpec& spec : options()) {
            if (!(spec.commands & command)) continue;
            if (spec.value.empty()) {  // a flag among the commands' options
                mCommandFlags[spec.name] = app.add_flag(spec.name, spec.help);
                continue;
            }
            if (spec.name == "--light") {  // the one option given more than once on purpose
                mLightOption = app.add_option(spec.name, mLights, spec.help)
                                   ->type_name(spec.value)
                                   ->allow_extra_args(false)
                                   ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
                continue;
            }
            // Given twice, the last one counts (a script may append an override).
            mOptions[spec.name] = app.add_option(spec.name, mValues[spec.name], spec.help)
                                      ->type_name(spec.value)
                                      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
        }
        // A flag takes --two-sided, --two-sided=true or --two-sided=false (and refuses other values).
        for (const core::Parameter& p : core::parameters())
            if (p.type == core::ParameterType::Flag)
                mFlags[optionName(p)] = app.add_flag(optionName(p), mFlagValues[optionName(p)], std::string(p.help));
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
    // Every --light given, in order.
    const std::vector<std::string>& lights() const { return mLights; }
    // A command's flag (--real-size, --gizmos): whether it was given.
    bool commandFlag(const std::string& name) const {
        const auto at = mCommandFlags.find(name);
        if (at == mCommandFlags.end() || at->second->count() == 0) return false;
        const std::string last = at->second->results().empty() ? "" : at->second->results().back();
        return last != "false" && last != "-1";  // --json=false (CLI11 writes a false flag as -1)
    }
    // How many times an option with a value was given.
    std::size_t count(const std::string& name) const {
        const auto at = mOptions.find(name);
        return at == mOptions.end() ? 0 : at->second->count();
    }
    // A note for each option given more than once that keeps one value (the last).
    std::vector<std::string> repeated() const {
        std::vector<std::string> notes;
        for (const auto& [name, option] : mOptions)
            if (option->count() > 1)
                notes.push_back(name + " is given " + std::to_string(option->count()) + " times: the last, " +
                                core::quoted(mValues.at(name)) + ", counts");
        for (const auto& [name, option] : mFlags)
            if (option->count() > 1)
                notes.push_back(name + " is given " + std::to_string(option->count()) + " times: the last, " +
                                (mFlagValues.at(name) ? "true" : "false") + ", counts");
        return notes;
    }
    // The options given here, by their table name.
    std::vector<std::string> given() const {
        std::vector<std::string> names;
        if (mLightOption && mLightOption->count() > 0) names.push_back("--light");
        for (const auto& [name, option] : mCommandFlags)
            if (option->count() > 0) names.push_back(name);
        for (const auto& [name, option] : mOptions)
            if (option->count() > 0) names.push_back(name);
        for (const auto& [name, option] : mFlags)
            if (option->count() > 0) names.push_back(name);
        return names;
    }

private:
    std::map<std::string, std::string> mValues;
    std::map<std::string, bool> mFlagValues;
    std::map<std::string, CLI::Option*> mOptions, mFlags, mCommandFlags;
    std::vector<std::string> mLights;
    CLI::Option* mLightOption = nullptr;
};

// The command's options, then those given on the top level before the command.
class Given {
public:
    Given(const RawOptions& command, const RawOptions* top) : mCommand(command), mTop(top) {}
    std::optional<std::string> operator[](const std::string& name) const {
        if (auto v = mCommand.value(name)) return v;
        return mTop ? mTop->value(name) : std::nullopt;
    }
    // A flag's value where it was given.
    std::optional<bool> flag(const std::string& name) const {
        if (auto v = mCommand.flag(name)) return v;
        return mTop ? mTop->flag(name) : std::nullopt;
    }
    // The --light options: the command's, or those given before it.
    const std::vector<std::string>& lights() const {
        return !mCommand.lights().empty() || !mTop ? mCommand.lights() : mTop->lights();
    }
    bool commandFlag(const std::string& name) const {
        return mCommand.commandFlag(name) || (mTop && mTop->commandFlag(name));
    }
    std::size_t count(const std::string& name) const { return mCommand.count(name) + (mTop ? mTop->count(name) : 0); }
    std::vector<std::string> repeated() const {
        std::vector<std::string> notes = mCommand.repeated();
        if (mTop)
            for (std::string& note : mTop->repeated()) notes.push_back(std::move(note));
        return notes;
    }
    bool has(const std::string& name) const {
        if (name == "--light") return !lights().empty();
        // A command's flag (an option of the table without a value: --real-size, --gizmos, --json).
        const bool flagOfACommand = std::any_of(commandOptions().begin(), commandOptions().end(),
                                                [&](const OptionSpec& spec) { return spec.name == name && spec.value.empty(); });
        if (flagOfACommand) return commandFlag(name);
        const core::Parameter* p = name.starts_with("--") ? core::findParameter(name.substr(2)) : nullptr;
        return p && p->type == core::ParameterType::Flag ? flag(name).value_or(false) : bool((*this)[name]);
    }

private:
    const RawOptions& mCommand;
    const RawOptions* mTop;
};

// The file an option writes (-o; eggs --plot): named by its format, in a folder that exists.
void checkOutput(Command command, const std::string& text, const std::string& option = "-o", bool animation = false) {
    const std::filesystem::path path(text);
    const bool named = !path.filename().empty() && path.stem() != "" && path.stem().string()[0] != '.';
    if (command == Command::Export) {
        if (!named || !io::meshFormatFromPath(path)) throw UsageError(option + " must name a .obj, .ply, .stl or .glb file" + got(text));
    } else if (animation) {
        if (!named || !(core::endsWithIgnoringCase(text, ".gif") || core::endsWithIgnoringCase(text, ".webp")))
            throw UsageError(option + " must name a .gif or .webp file for --turntable" + got(text));
    } else if (!named || !core::endsWithIgnoringCase(text, ".png")) {
        throw UsageError(option + " must name a .png file" + got(text));
    }
    const std::filesystem::path dir = io::folderOf(path);
    std::error_code error;
    if (!std::filesystem::is_directory(dir, error))
        throw UsageError(option + ": the folder " + core::quoted(dir.string()) + " does not exist: create it first (mkdir -p " +
                         core::quoted(dir.string()) + ") or name a file in another folder");
    if (std::filesystem::is_directory(path, error)) throw UsageError(option + " names a folder, not a file" + got(text));
}

// The scene: the scene file's settings (--scene), then those given on the command line, applied
// in the parameter table's order.
core::SceneState interpretScene(const Given& o, std::vector<std::string>& notes, core::SceneInput& input) {
    if (auto file = o["--scene"]) {
        try {
            input = io::loadScene(*file);
        } catch (const io::SceneError& e) {
            throw UsageError(e.what());
        }
    }
    // A stage or an egg preset given here brings its own parts, as it does without a file: the
    // file's lights, object, colour, normals, k_s and shininess give way to the stage's, its
    // egg's sizes to the preset's (options given here still override both).
    const auto drop = [&](std::span<const std::string_view> names) {
        std::erase_if(input.settings, [&](const core::Setting& s) {
            return std::find(names.begin(), names.end(), s.parameter->name) != names.end();
        });
    };
    if (o["--stage"]) {
        input.lights.reset();
        drop(core::stageParameters());
    }
    static constexpr std::string_view PRESET_SIZES[] = {"egg-breadth", "egg-shift", "egg-d4"};
    if (o["--egg-preset"]) drop(PRESET_SIZES);
    if (!o.lights().empty()) {
        if (o.lights().size() > std::size_t(core::MAX_LIGHTS))
            throw UsageError("--light is given " + std::to_string(o.lights().size()) + " times: a scene has at most " +
                             std::to_string(core::MAX_LIGHTS) + " lights");
        input.lights.emplace();
        for (const std::string& spec : o.lights()) {
            try {
                input.lights->push_back(core::parseLightSpec(spec, int(input.lights->size())));
            } catch (const core::ParameterError& e) {
                const std::string what = e.what();  // where it names the value, not the whole SPEC again
                throw UsageError("--light " + std::to_string(input.lights->size()) + ": " + what +
                                 (what.find(", got ") == std::string::npos ? got(spec) : ""));
            }
        }
        input.lightsOrigin = "--light";
    }
    for (const core::Parameter& p : core::parameters()) {
        const std::string name = optionName(p);
        if (p.type == core::ParameterType::Flag) {
            if (auto v = o.flag(name)) input.add({&p, *v, name, ""});
            continue;
        }
        const auto text = o[name];
        if (!text) continue;
        try {
            input.add({&p, core::parseParameter(p, *text), name, p.type == core::ParameterType::Path ? "" : core::quoted(*text)});
        } catch (const core::ParameterError& e) {
            throw UsageError(name + " " + e.what() + got(*text) + e.hint);
        }
    }
    const auto loadPattern = [&](const std::string& text, const std::string& origin) {
        try {
            io::Pattern pattern = io::loadPattern(text);
            for (const std::string& note : pattern.notes) notes.push_back(origin + " " + core::quoted(text) + ": " + note);
            const bool file = core::endsWithIgnoringCase(text, ".toml");
            return core::PatternChoice{std::move(pattern.ornament), pattern.name, file ? text : std::string()};
        } catch (const io::PatternError& e) {
            throw core::ParameterError(e.what());
        }
    };
    try {
        return core::buildScene(input, loadPattern);
    } catch (const core::ParameterError& e) {
        throw UsageError(e.what());
    }
}

CommandLine interpret(Command command, const Given& o) {
    for (const OptionSpec& spec : commandOptions())  // an empty value (--scene '') is none
        if (!spec.value.empty() && o[spec.name] && o[spec.name]->empty())
            throw UsageError(spellings(spec.name).back() + " needs a value: " + spec.value + got(""));
    CommandLine c;
    c.command = command;
    if (const std::size_t scenes = o.count("--scene"); scenes > 1)
        throw UsageError("--scene is given " + std::to_string(scenes) +
                         " times: a command reads one scene file (options after it override it)");
    c.notes = o.repeated();
    core::SceneInput input;
    c.state = interpretScene(o, c.notes, input);
    c.sceneFile = o["--scene"].value_or("");
    const core::SceneState& s = c.state;
    if (auto v = o["--scale"]) c.scale = numberIn("--scale", *v, 1e-6, 1e6);
    if (o.commandFlag("--real-size")) {
        if (o["--scale"]) throw UsageError("--real-size and --scale both set the size: give one of them");
        const core::Species* species = s.isEgg() && !s.egg.species.empty() ? core::findSpecies(s.egg.species) : nullptr;
        if (!species)
            throw UsageError("--real-size needs a measured egg: --egg-species NAME (lightlab eggs lists them) or a measured "
                             "--egg-preset, on an egg (hugelschaffer, universal-egg, pisanka), not the " +
                             std::string(core::objectName(s.effectiveObject())) +
                             (s.isEgg() ? std::string(" without a species") : std::string()));
        c.scale = species->lengthMm() / s.egg.length;  // the file's units are millimetres
    }
    if (auto v = o["--save-scene"]) c.saveScene = sceneFileToWrite("--save-scene", *v);
    if (auto v = o["--scene-out"]) c.sceneOut = sceneFileToWrite("--scene-out", *v);
    // --compare, or the scene file's `compare` (for the window and render; the others note it).
    const std::optional<std::string> compare = o["--compare"] ? o["--compare"] : input.compare;
    const std::string compareOrigin = o["--compare"] ? "--compare" : input.compareOrigin;
    if (compare && command != Command::View && command != Command::Render) {
        c.notes.push_back(compareOrigin + " changes nothing here: " + COMMAND_NAMES[int(command)] +
                          " makes one scene, the one both halves share");
    } else if (compare) {
        try {
            core::Comparison comparison = core::parseComparison(*compare);
            core::SceneState sides[2];
            for (bool right : {false, true}) sides[right] = core::comparedSide(c.state, comparison, right);  // both valid
            // Halves that draw one picture: the size is the half's whatever the value, or the
            // parameter changes nothing in this scene (an egg's on the cube).
            const std::string parameter = "--" + std::string(comparison.parameter->name);
            const auto only = [&](const std::string& n) { return n == parameter; };
            for (core::SceneState& side : sides) side.width = s.width, side.height = s.height;
            const std::vector<std::string> unused = unusedOptions(command, only, s);  // "--x changes nothing here: why"
            const std::string why = sides[0] == sides[1] ? "both halves draw the same picture"
                                    : unused.empty()     ? ""
                                                         : unused.front().substr(unused.front().find(": ") + 2);
            if (!why.empty())
                c.notes.push_back(compareOrigin + " " + std::string(comparison.parameter->name) + " changes nothing here: " + why);
            c.compare = std::move(comparison);
        } catch (const core::ParameterError& e) {
            throw UsageError(compareOrigin + " " + std::string(e.what()) + got(*compare));
        }
    }
    if (auto v = o["--panel"]) {
        if (*v != "show" && *v != "hide") throw UsageError("--panel must be one of show, hide" + got(*v));
        c.panel = *v == "show";
    }
    if (auto v = o["--ui-scale"]) c.uiScale = float(numberIn("--ui-scale", *v, 0.5, 4.0));

    if (auto v = o["--turntable"]) c.turntable = int(numberIn("--turntable", *v, 2, 720, true));
    if (auto v = o["--fps"]) {
        c.fps = numberIn("--fps", *v, 1, 100);
        if (!c.turntable) c.notes.push_back("--fps changes nothing here: it is the --turntable's frame rate");
    }
    if (auto v = o["-o,--output"]) {
        if (command != Command::Check) checkOutput(command, *v, "-o", c.turntable > 0);
        c.output = *v;
    } else if (command != Command::View && command != Command::Check) {
        c.output = command == Command::Export ? "lightlab.obj" : c.turntable ? "lightlab.gif" : "lightlab.png";
    }
    if (command == Command::Export) exportNotes(c, o.commandFlag("--real-size"), [&](const std::string& n) { return o.has(n); });
    c.gizmos = o.commandFlag("--gizmos");
    c.json = o.commandFlag("--json");
    if (auto v = o["--tolerance"]) c.tolerance = int(numberIn("--tolerance", *v, 0, 64, true));
    if (auto v = o["--fovy"]) c.fovy = numberIn("--fovy", *v, 10, 120);
    c.probeX = s.width / 2;
    c.probeY = s.height / 2;
    // A pixel of the picture, X,Y from its top-left corner (--at, --show-vectors).
    const auto pixel = [&](const std::string& option, const std::string& text) {
        const auto xy = toPair(text);
        if (!xy || xy->first < 0 || xy->first >= s.width || xy->second < 0 || xy->second >= s.height)
            throw UsageError(option + " must be X,Y, whole numbers inside the " + std::to_string(s.width) + " x " +
                             std::to_string(s.height) + " picture" + got(text));
        return *xy;
    };
    if (auto v = o["--at"]) std::tie(c.probeX, c.probeY) = pixel("--at", *v);
    if (auto v = o["--show-vectors"]) {
        const std::pair<int, int> xy = pixel("--show-vectors", *v);
        if (c.turntable) throw UsageError("--show-vectors and --turntable: the vectors are at one pixel of one picture, give one of them");
        if (c.compare) throw UsageError("--show-vectors and --compare: the vectors are at one pixel of one scene, give one of them");
        c.vectorsAt = xy;
    }
    c.screenshotDir = o["--screenshot-dir"].value_or(".");
    std::error_code error;
    if (c.screenshotDir.empty() || !std::filesystem::is_directory(c.screenshotDir, error))
        throw UsageError("--screenshot-dir must name an existing folder" + got(c.screenshotDir));
    for (std::string& note : unusedOptions(command, [&](const std::string& n) { return o.has(n); }, s))
        c.notes.push_back(std::move(note));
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
        for (const OptionSpec& spec : options())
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
        for (const std::string& flag : flagNames()) here.push_back(flag);
        here.emplace_back("--help");
        throw UsageError("unknown option " + core::quoted(name) + didYouMean(name, here) + "; see " + help);
    }
    if (!commandGiven) {
        const std::vector<std::string> commands{"view", "render", "export", "probe", "check", "eggs", "help"};
        throw UsageError("unknown command " + core::quoted(arg) + didYouMean(arg, commands) +
                         "; the commands are view, render, export, probe, check, eggs and help");
    }
    // A file where none is taken: a second scene file, or an output without its -o.
    const bool output = command == Command::Export ? io::meshFormatFromPath(arg).has_value()
                        : command == Command::Render ? core::endsWithIgnoringCase(arg, ".png") ||
                                                           core::endsWithIgnoringCase(arg, ".gif") ||
                                                           core::endsWithIgnoringCase(arg, ".webp")
                                                     : false;
    const std::string hint = core::endsWithIgnoringCase(arg, ".toml")
                                 ? " (a command reads one scene file, --scene FILE.toml; options after it override it)"
                             : output ? " (to name the file, write -o " + core::quoted(arg) + ")"
                                      : "";
    throw UsageError("unexpected argument " + core::quoted(arg) + " after " + where + hint + "; see " + help);
}

// check's screenshots (at least one; each that is no picture is said when it is read, and the
// others still checked) and its -o: a .png for one screenshot, a folder (that exists) for several.
void checkFiles(CommandLine& c, const std::vector<std::string>& files) {
    if (files.empty())
        throw UsageError("check needs a screenshot: lightlab check SCREENSHOT.png [scene options] (see lightlab check --help)");
    c.checkFiles = files;
    if (c.output.empty()) return;
    std::error_code error;
    if (files.size() > 1 || std::filesystem::is_directory(c.output, error)) {
        if (!std::filesystem::is_directory(c.output, error))
            throw UsageError("-o must name a folder that exists when check has several screenshots (each NAME-check.png "
                             "is written in it)" + got(c.output));
        return;
    }
    checkOutput(Command::Render, c.output, "-o");
}

}  // namespace


std::optional<CommandLine> parseCommandLine(int argc, const char* const* argv) {
    CLI::App app{"lightlab: the lighting model of real-time graphics, after the lab sheet "
                 "\"Basics of the OpenGL lighting model\" (docs/lab.md).\n"
                 "With no command it opens the window; render draws headless into a PNG; export writes the "
                 "object as OBJ, PLY, STL or glTF binary; probe explains one pixel; check compares a screenshot of your own "
                 "program with the equations and names the mistake it shows; eggs lists the 1,400 measured "
                 "species' eggs.",
                 "lightlab"};
    app.set_version_flag("--version", "lightlab 0.1.0");
    app.allow_extras();
    RawOptions top(app, VIEW);
    CLI::App* subcommands[COMMANDS] = {
        app.add_subcommand("view", "open the window (the default)"),
        app.add_subcommand("render", "draw the scene headless (EGL) into a PNG (-o)"),
        app.add_subcommand("export", "write the object to a mesh file (-o): .obj, .ply, .stl or .glb, by extension"),
        app.add_subcommand("probe", "explain one pixel (--at X,Y): the surface point, its normal and every term of the "
                                    "equations, beside the pixel lightlab renders"),
        app.add_subcommand("check", "compare screenshots of your own program (PNG files) with lightlab's picture of the same "
                                    "scene: right or not, and the mistake that explains it"),
    };
    std::vector<std::unique_ptr<RawOptions>> raw;
    for (unsigned i = 0; i < COMMANDS; ++i) {
        subcommands[i]->allow_extras();
        raw.push_back(std::make_unique<RawOptions>(*subcommands[i], 1u << i));
    }
    // The species' table: no scene, options of its own.
    CLI::App* eggs = app.add_subcommand("eggs", "list the measured eggs of 1,400 bird species (Stoddard et al. 2017) that "
                                                "--egg-species makes");
    eggs->allow_extras();
    std::string eggsValues[4];  // --search, --sort, --format, --plot, in the table's order
    std::string &eggsSearch = eggsValues[0], &eggsSort = eggsValues[1], &eggsFormat = eggsValues[2], &eggsPlot = eggsValues[3];
    std::vector<CLI::Option*> eggsOptions;
    for (const OptionSpec& spec : app::eggsOptions())
        eggsOptions.push_back(eggs->add_option(spec.name, eggsValues[eggsOptions.size()], spec.help)
                                  ->type_name(spec.value)
                                  ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast));  // the last counts
    eggs->footer("Example:\n  lightlab eggs --search uria\n  lightlab eggs --sort asymmetry --format csv > eggs.csv");
    CLI::App* help = app.add_subcommand("help", "show the help of lightlab or of one command (lightlab help render)");
    std::string topic;
    help->add_option("command", topic, "view, render, export, probe, check or eggs")->type_name("COMMAND");
    subcommands[1]->footer("Example:\n  lightlab render --stage pisanka --pattern hutsul --zoom 2.4 -o hutsul.png");
    subcommands[2]->footer("Example:\n  lightlab export --object pisanka --egg-preset hen --scale 20 -o hen.stl");
    subcommands[3]->footer("Example:\n  lightlab probe --stage diffuse --rotate-y 30 --at 400,250");
    subcommands[4]->footer("The screenshots are named after the command: lightlab check SCREENSHOT.png... [scene options, "
                           "--scene FILE.toml] [--json] [-o DIFF.png]\nExamples:\n  lightlab check mine.png --stage diffuse --rotate-x 20 --rotate-y 30 -o mine-check.png\n"
                           "  lightlab check --json submissions/*.png --scene lab.toml > grades.jsonl\n"
                           "Exit status: 0 every screenshot right, 1 one is not (its diagnosis printed), 2 a usage error "
                           "(an option, or a file that is not a PNG).");
    app.footer(
        "Examples:\n"
        "  lightlab                                        the window (keys: arrows, F1/F2, 1-8, N, O, E, P, M, V, G, F3-F6, F12, Esc)\n"
        "  lightlab render --stage ambient --ambient 0.8 -o ambient.png\n"
        "  lightlab render --stage pisanka --pattern hutsul --zoom 2.4 -o hutsul.png\n"
        "  lightlab export --object pisanka --egg-preset hen --scale 20 -o hen.stl\n"
        "  lightlab probe --stage diffuse --rotate-y 30 --at 400,250\n"
        "  lightlab check mine.png --rotate-x 20 --rotate-y 30      is your own program's picture right?\n"
        "  lightlab help render                            the options of one command\n"
        "Exit status: 0 success, 2 a usage error (one line naming the option), 1 a runtime failure.");
    app.require_subcommand(0, 1);
    std::vector<std::string> flags = flagNames();  // the scene's and the commands' (--json)
    for (const OptionSpec& spec : commandOptions())
        if (spec.value.empty()) flags.push_back(spec.name);
    // What each option with a value takes, for an option given last or before another option
    // (CLI11 would say "1 required S missing").
    std::map<std::string, std::string, std::less<>> takes;
    if (std::find_if(argv + 1, argv + argc, [](const char* a) { return std::string_view(a) == "eggs"; }) != argv + argc)
        for (const OptionSpec& spec : app::eggsOptions()) takes[spec.name] = spec.value;
    for (const core::Parameter& p : core::parameters())
        if (p.type != core::ParameterType::Flag) takes[optionName(p)] = core::allowedText(p).substr(std::string_view("must be ").size());
    for (const OptionSpec& spec : commandOptions())
        if (!spec.value.empty())
            for (const std::string& spelling : spellings(spec.name)) takes[spelling] = spec.value;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg(argv[i]);
        if (arg == "--")
            throw UsageError("'--' means nothing to lightlab: every argument is an option with its value, or a command");
        if (const auto what = takes.find(arg); what != takes.end() && (i + 1 == argc || std::string_view(argv[i + 1]).starts_with("--")))
            throw UsageError(std::string(arg) + " needs a value: " + what->second);
        // A flag's value is true or false, exactly (CLI11 would also take yes, on, 2 and -1).
        const std::size_t eq = arg.find('=');
        if (eq == std::string_view::npos || !arg.starts_with("--")) continue;
        const std::string name(arg.substr(0, eq));
        const std::string_view value = arg.substr(eq + 1);
        if (std::find(flags.begin(), flags.end(), name) != flags.end() && value != "true" && value != "false")
            throw UsageError(name + " takes true or false (" + name + " alone is " + name + "=true)" + got(std::string(value)));
    }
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
        if (topic == "eggs") {
            std::cout << eggs->help();
            return std::nullopt;
        }
        if (topic == "options") {  // the reference of every option, in Markdown (docs/options.md)
            std::cout << optionsReference();
            return std::nullopt;
        }
        throw UsageError("help: unknown command " + core::quoted(topic) +
                         didYouMean(topic, {"view", "render", "export", "probe", "check", "eggs", "options"}) +
                         "; the commands are view, render, export, probe, check and eggs (help options: every option)");
    }
    if (eggs->parsed()) {
        if (!eggs->remaining().empty()) {
            const std::string arg = eggs->remaining().front();  // remaining() returns a copy
            throw UsageError("eggs takes --search, --sort, --format and --plot, not " + core::quoted(arg) +
                             didYouMean(arg.substr(0, arg.find('=')), {"--search", "--sort", "--format", "--plot"}) +
                             " (lightlab eggs --help)");
        }
        for (const CLI::Option* option : eggsOptions)
            if (option->count() > 0 && option->as<std::string>().empty())
                throw UsageError(option->get_name() + " needs a value: " + option->get_type_name() + got(""));
        CommandLine c;
        c.command = Command::Eggs;
        c.eggsSearch = eggsSearch;
        if (!eggsSort.empty()) {
            const std::string_view columns(EGG_COLUMNS);
            bool known = false;
            for (std::size_t at = 0; at < columns.size();) {
                const std::size_t end = std::min(columns.find(',', at), columns.size());
                known = known || columns.substr(at, end - at) == eggsSort;
                at = end + 2;
            }
            if (!known) throw UsageError("--sort must be one of " + std::string(EGG_COLUMNS) + got(eggsSort));
            c.eggsSort = eggsSort;
        }
        if (!eggsPlot.empty()) {
            checkOutput(Command::Render, eggsPlot, "--plot");
            c.eggsPlot = eggsPlot;
        }
        if (!eggsFormat.empty()) {
            if (eggsFormat != "table" && eggsFormat != "csv") throw UsageError("--format must be one of table, csv" + got(eggsFormat));
            c.eggsFormat = eggsFormat;
        }
        return c;
    }
    int index = 0;
    for (int i = 0; i < int(COMMANDS); ++i)
        if (subcommands[i]->parsed()) index = i;
    const Command command = Command(index);
    const bool commandGiven = subcommands[index]->parsed();
    // check's screenshots: its arguments that are no option.
    std::vector<std::string> files;
    if (commandGiven)
        for (const std::string& arg : subcommands[index]->remaining()) {
            if (command == Command::Check && !arg.empty() && arg[0] != '-') files.push_back(arg);
            else leftOver(arg, command, true);
        }
    if (!app.remaining().empty()) leftOver(app.remaining().front(), command, false);
    // Options given before the command belong to the window; those the command lacks are refused.
    if (commandGiven)
        for (const std::string& name : top.given())
            for (const OptionSpec& spec : options())
                if (spec.name == name && !(spec.commands & (1u << index)))
                    throw UsageError(spellings(spec.name).back() + " is not an option of " + COMMAND_NAMES[index] +
                                     ": it is for " + commandsOf(spec.commands));
    CommandLine c =
        commandGiven ? interpret(command, Given(*raw[std::size_t(index)], &top)) : interpret(command, Given(top, nullptr));
    if (command == Command::Check) checkFiles(c, files);
    refuseOutputsOverInputs(c);
    return c;
}

}  // namespace lightlab::app
