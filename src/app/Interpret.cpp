#include "app/Interpret.h"

#include "app/CommandTable.h"
#include "app/OptionRules.h"
#include "core/EggPresets.h"
#include "core/LightSpec.h"
#include "core/NumberText.h"
#include "core/Parameters.h"
#include "core/ValueCheck.h"
#include "core/SceneBuild.h"
#include "core/Shapes.h"
#include "core/Species.h"
#include "core/Text.h"
#include "core/Translate.h"
#include "io/AtomicFile.h"
#include "io/MeshFormat.h"
#include "io/PatternFile.h"
#include "io/SceneFile.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <optional>
#include <span>
#include <sstream>
#include <tuple>

namespace lightlab::app {
namespace {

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
        throw UsageError(core::fill(whole ? core::tr("%s must be a whole number in [%s, %s]%s")
                                          : core::tr("%s must be a number in [%s, %s]%s"),
                                    {option, number(lo), number(hi), got(text)}));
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
    if (!named || !core::endsWithIgnoringCase(value, ".toml"))
        throw UsageError(core::fill(core::tr("%s must name a .toml file%s"), {option, got(value)}));
    std::error_code error;
    if (!std::filesystem::is_directory(io::folderOf(value), error))
        throw UsageError(core::fill(core::tr("%s: the folder %s does not exist"), {option, core::quoted(io::folderOf(value).string())}));
    if (std::filesystem::is_directory(path, error))
        throw UsageError(core::fill(core::tr("%s names a folder, not a file%s"), {option, got(value)}));
    return value;
}

// The file an option writes (-o; eggs --plot): named by its format, in a folder that exists.
void checkOutput(Command command, const std::string& text, const std::string& option = "-o", bool animation = false) {
    const std::filesystem::path path(text);
    const bool named = !path.filename().empty() && path.stem() != "" && path.stem().string()[0] != '.';
    if (command == Command::Export) {
        if (!named || !io::meshFormatFromPath(path))
            throw UsageError(core::fill(core::tr("%s must name a .obj, .ply, .stl or .glb file%s"), {option, got(text)}));
    } else if (animation) {
        if (!named || !(core::endsWithIgnoringCase(text, ".gif") || core::endsWithIgnoringCase(text, ".webp")))
            throw UsageError(core::fill(core::tr("%s must name a .gif or .webp file for --turntable%s"), {option, got(text)}));
    } else if (const std::string extension = option == "--report" ? ".html" : option == "--csv" ? ".csv" : ".png";
               !named || !core::endsWithIgnoringCase(text, extension)) {
        throw UsageError(core::fill(core::tr("%s must name a %s file%s"), {option, extension, got(text)}));
    }
    const std::filesystem::path dir = io::folderOf(path);
    std::error_code error;
    if (!std::filesystem::is_directory(dir, error))
        throw UsageError(core::fill(core::tr("%s: the folder %s does not exist: create it first (mkdir -p %s) or name a file in "
                                             "another folder"),
                                    {option, core::quoted(dir.string()), core::quoted(dir.string())}));
    if (std::filesystem::is_directory(path, error))
        throw UsageError(core::fill(core::tr("%s names a folder, not a file%s"), {option, got(text)}));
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
            throw UsageError(core::fill(core::tr("--light is given %s times: a scene has at most %s lights"),
                                        {std::to_string(o.lights().size()), std::to_string(core::MAX_LIGHTS)}));
        try {
            input.lights = core::parseLightSpecs(o.lights());
        } catch (const core::ParameterError& e) {
            throw UsageError(e.what());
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


// --print-size WxH in mm, cm or in: the pixels it takes at `dpi`, each side within the sizes a
// picture may have.
std::pair<int, int> printSize(const std::string& text, double dpi) {

    double perInch = 0.0;
    std::string numbers;
    for (const auto& [unit, inch] : {std::pair{"mm", 25.4}, std::pair{"cm", 2.54}, std::pair{"in", 1.0}})
        if (text.size() > 2 && text.compare(text.size() - 2, 2, unit) == 0) {
            perInch = inch;
            numbers = text.substr(0, text.size() - 2);
        }
    const std::size_t x = numbers.find('x');
    const auto number = [](const std::string& t) -> std::optional<double> {
        const std::optional<double> v = core::decimalNumber(t);
        if (!v || !(*v > 0.0) || !std::isfinite(*v)) return std::nullopt;
        return v;
    };
    const auto w = x == std::string::npos ? std::nullopt : number(numbers.substr(0, x));
    const auto h = x == std::string::npos ? std::nullopt : number(numbers.substr(x + 1));
    if (!perInch || !w || !h)
        throw UsageError(core::fill(core::tr("--print-size must be WxH and a unit, mm, cm or in (160x120mm, 6x4.5in)%s"), {got(text)}));
    const double pw = std::round(*w / perInch * dpi), ph = std::round(*h / perInch * dpi);
    if (pw < core::MIN_SIZE || ph < core::MIN_SIZE || pw > core::MAX_SIZE || ph > core::MAX_SIZE)
        throw UsageError(core::fill(pw > core::MAX_SIZE || ph > core::MAX_SIZE
                                        ? core::tr("--print-size %s at %s dpi is %s x %s pixels; a picture is %s to %s pixels a side: "
                                                   "a smaller size or a lower --dpi")
                                        : core::tr("--print-size %s at %s dpi is %s x %s pixels; a picture is %s to %s pixels a side: "
                                                   "a larger size or a higher --dpi"),
                                    {core::escaped(text), core::shortestNumber(dpi), core::shortestNumber(pw), core::shortestNumber(ph),
                                     std::to_string(core::MIN_SIZE), std::to_string(core::MAX_SIZE)}));
    return {int(pw), int(ph)};
}

}  // namespace

std::string got(const std::string& text) { return core::values::got(core::quoted(text)); }

CommandLine interpret(Command command, const Given& o) {
    for (const OptionSpec& spec : commandOptions())  // an empty value (--scene '') is none
        if (!spec.value.empty() && o[spec.name] && o[spec.name]->empty())
            throw UsageError(core::fill(core::tr("%s needs a value: %s"), {spellings(spec.name).back(), spec.value + got("")}));
    CommandLine c;
    c.command = command;
    if (const std::size_t scenes = o.count("--scene"); scenes > 1)
        throw UsageError(core::fill(core::tr("--scene is given %s times: a command reads one scene file (options after it override it)"),
                                    {std::to_string(scenes)}));
    c.notes = o.repeated();
    core::SceneInput input;
    c.state = interpretScene(o, c.notes, input);
    c.rotationsGiven = o["--rotate-x"] || o["--rotate-y"] || input.find("rotate-x") || input.find("rotate-y");
    c.sceneFile = o["--scene"].value_or("");
    if (auto v = o["--dpi"]) c.dpi = numberIn("--dpi", *v, 10, 10000);
    if (auto v = o["--print-size"]) {
        if (o.has("--width") || o.has("--height"))
            throw UsageError(core::tr("--print-size and --width or --height both set the picture's size: give one of them"));
        if (c.dpi == 0.0) c.dpi = 300.0;
        std::tie(c.state.width, c.state.height) = printSize(*v, c.dpi);
    }
    const core::SceneState& s = c.state;
    if (auto v = o["--scale"]) c.scale = numberIn("--scale", *v, 1e-6, 1e6);
    if (o.commandFlag("--real-size")) {
        if (o["--scale"]) throw UsageError(core::tr("--real-size and --scale both set the size: give one of them"));
        const core::Species* species = s.isEgg() && !s.egg.species.empty() ? core::findSpecies(s.egg.species) : nullptr;
        if (!species)
            throw UsageError(core::fill(s.isEgg() ? core::tr("--real-size needs a measured egg: --egg-species NAME (lightlab eggs lists "
                                                             "them) or a measured --egg-preset, on an egg (hugelschaffer, "
                                                             "universal-egg, pisanka), not the %s without a species")
                                                  : core::tr("--real-size needs a measured egg: --egg-species NAME (lightlab eggs lists "
                                                             "them) or a measured --egg-preset, on an egg (hugelschaffer, "
                                                             "universal-egg, pisanka), not the %s"),
                                        {core::objectName(s.effectiveObject())}));
        c.scale = species->lengthMm() / s.egg.length;  // the file's units are millimetres
    }
    if (auto v = o["--save-scene"]) c.saveScene = sceneFileToWrite("--save-scene", *v);
    if (auto v = o["--scene-out"]) c.sceneOut = sceneFileToWrite("--scene-out", *v);
    // --compare, or the scene file's `compare` (for the window and render; the others note it).
    const std::optional<std::string> compare = o["--compare"] ? o["--compare"] : input.compare;
    const std::string compareOrigin = o["--compare"] ? "--compare" : input.compareOrigin;
    if (compare && command != Command::View && command != Command::Render) {
        c.notes.push_back(core::fill(core::tr("%s changes nothing here: %s"),
                                     {compareOrigin, core::fill(core::tr("%s makes one scene, the one both halves share"),
                                                                {COMMAND_NAMES[int(command)]})}));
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
            const std::string why = sides[0] == sides[1] ? core::tr("both halves draw the same picture")
                                    : unused.empty()     ? ""
                                                         : unused.front().substr(unused.front().find(": ") + 2);
            if (!why.empty())
                c.notes.push_back(core::fill(core::tr("%s changes nothing here: %s"),
                                             {compareOrigin + " " + std::string(comparison.parameter->name), why}));
            c.compare = std::move(comparison);
        } catch (const core::ParameterError& e) {
            throw UsageError(compareOrigin + " " + std::string(e.what()) + got(*compare));
        }
    }
    if (auto v = o["--panel"]) {
        if (*v != "show" && *v != "hide") throw UsageError(core::fill(core::tr("--panel must be one of show, hide%s"), {got(*v)}));
        c.panel = *v == "show";
    }
    if (auto v = o["--ui-scale"]) c.uiScale = float(numberIn("--ui-scale", *v, 0.5, 4.0));

    if (auto v = o["--turntable"]) c.turntable = int(numberIn("--turntable", *v, 2, 720, true));
    if (auto v = o["--fps"]) {
        c.fps = numberIn("--fps", *v, 1, 100);
        if (!c.turntable) c.notes.push_back(core::tr("--fps changes nothing here: it is the --turntable's frame rate"));
    }
    if (auto v = o["--crop"]) c.crop = int(numberIn("--crop", *v, 0, 1000, true));
    if (c.dpi > 0.0 && c.turntable)
        c.notes.push_back(core::fill(core::tr("%s's resolution is not written: a GIF or WebP keeps none (the pixels are as asked)"),
                                     {o["--dpi"] ? "--dpi" : "--print-size"}));
    if (auto v = o["-o,--output"]) {
        if (command != Command::Check) checkOutput(command, *v, "-o", c.turntable > 0);
        c.output = *v;
    } else if (command != Command::View && command != Command::Check) {
        c.output = command == Command::Export ? "lightlab.obj" : c.turntable ? "lightlab.gif" : "lightlab.png";
    }
    if (command == Command::Export) exportNotes(c, o.commandFlag("--real-size"), [&](const std::string& n) { return o.has(n); });
    c.gizmos = o.commandFlag("--gizmos");
    c.present = o.commandFlag("--present");
    c.json = o.commandFlag("--json");
    if (auto v = o["--tolerance"]) c.tolerance = int(numberIn("--tolerance", *v, 0, 64, true));
    if (auto v = o["--fovy"]) c.fovy = numberIn("--fovy", *v, 10, 120);
    for (auto [option, field] : {std::pair{"--report", &c.report}, std::pair{"--csv", &c.csv}})
        if (auto v = o[option]) {
            checkOutput(command, *v, option);
            *field = *v;
        }
    c.probeX = s.width / 2;
    c.probeY = s.height / 2;
    // A pixel of the picture, X,Y from its top-left corner (--at, --show-vectors).
    const auto pixel = [&](const std::string& option, const std::string& text) {
        const auto xy = toPair(text);
        if (!xy || xy->first < 0 || xy->first >= s.width || xy->second < 0 || xy->second >= s.height)
            throw UsageError(core::fill(core::tr("%s must be X,Y, whole numbers inside the %s x %s picture%s"),
                                        {option, std::to_string(s.width), std::to_string(s.height), got(text)}));
        return *xy;
    };
    if (auto v = o["--at"]) std::tie(c.probeX, c.probeY) = pixel("--at", *v);
    if (auto v = o["--show-vectors"]) {
        const std::pair<int, int> xy = pixel("--show-vectors", *v);
        if (c.turntable)
            throw UsageError(core::tr("--show-vectors and --turntable: the vectors are at one pixel of one picture, give one of them"));
        if (c.compare)
            throw UsageError(core::tr("--show-vectors and --compare: the vectors are at one pixel of one scene, give one of them"));
        c.vectorsAt = xy;
    }
    c.screenshotDir = o["--screenshot-dir"].value_or(".");
    std::error_code error;
    if (c.screenshotDir.empty() || !std::filesystem::is_directory(c.screenshotDir, error))
        throw UsageError(core::fill(core::tr("--screenshot-dir must name an existing folder%s"), {got(c.screenshotDir)}));
    for (std::string& note : unusedOptions(command, [&](const std::string& n) { return o.has(n); }, s))
        c.notes.push_back(std::move(note));
    return c;
}

void checkFiles(CommandLine& c, const std::vector<std::string>& files) {
    if (files.empty())
        throw UsageError(core::tr("check needs a screenshot: lightlab check SCREENSHOT.png [scene options] (see lightlab check --help)"));
    c.checkSubmissions = submissions(files);
    c.checkFiles.clear();
    for (const Submission& s : c.checkSubmissions) c.checkFiles.push_back(s.file);
    if (c.output.empty()) return;
    std::error_code error;
    if (c.checkFiles.size() > 1 || std::filesystem::is_directory(c.output, error)) {
        if (!std::filesystem::is_directory(c.output, error))
            throw UsageError(core::fill(core::tr("-o must name a folder that exists when check has several screenshots (each "
                                                 "NAME-check.png is written in it)%s"),
                                        {got(c.output)}));
        return;
    }
    checkOutput(Command::Render, c.output, "-o");
}

CommandLine interpretEggs(const std::string& search, const std::string& sort, const std::string& format,
                          const std::string& plot) {
    CommandLine c;
    c.command = Command::Eggs;
    c.eggsSearch = search;
    if (!sort.empty()) {
        const std::string_view columns(EGG_COLUMNS);
        bool known = false;
        for (std::size_t at = 0; at < columns.size();) {
            const std::size_t end = std::min(columns.find(',', at), columns.size());
            known = known || columns.substr(at, end - at) == sort;
            at = end + 2;
        }
        if (!known) throw UsageError(core::fill(core::tr("--sort must be one of %s%s"), {EGG_COLUMNS, got(sort)}));
        c.eggsSort = sort;
    }
    if (!plot.empty()) {
        checkOutput(Command::Render, plot, "--plot");
        c.eggsPlot = plot;
    }
    if (!format.empty()) {
        if (format != "table" && format != "csv")
            throw UsageError(core::fill(core::tr("--format must be one of table, csv%s"), {got(format)}));
        c.eggsFormat = format;
    }
    return c;
}

}  // namespace lightlab::app
