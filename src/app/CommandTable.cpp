#include "app/CommandTable.h"

#include "core/Translate.h"
#include "core/ValueCheck.h"

#include <algorithm>
#include <iterator>

namespace lightlab::app {
namespace {

using core::N_;

const OptionSpec COMMAND_OPTIONS[] = {
    {"--scene", "FILE.toml", N_("a scene file: everything that decides a picture (options given here override it)")},
    {"--light", "SPEC", N_("a light as the keys of a scene file's [[light]] table, KEY:VALUE joined by ';' "
                        "(type:point;position:0,3,2;color:1,0.8,0.6); repeated for up to 8 lights, which replace "
                        "the stage's and the scene file's")},
    {"--scale", "S", N_("positions times S, 0.000001..1000000 (default 1; 10 makes a 2.6-unit egg 26 mm long in STL)"),
     EXPORT},
    {"--real-size", "", N_("a measured egg (--egg-species, or a measured --egg-preset) at its species' average length, "
                        "in millimetres (for printing)"), EXPORT},
    {"-o,--output", "FILE", N_("render: the PNG (default lightlab.png); export: .obj, .ply, .stl or .glb (default "
                            "lightlab.obj); window: F12's first screenshot (the next ones are numbered after it); "
                            "check: the differences' PNG (several screenshots: a folder, NAME-check.png in it)"),
     VIEW | RENDER | EXPORT | CHECK},
    {"--json", "", N_("prints one JSON object a screenshot (file, correct, mistake, within, background, fovy, flipped, "
                   "...) instead of the words"), CHECK},
    {"--tolerance", "N", N_("how far a pixel may be from lightlab's, per channel out of 255: a whole number 0..64 "
                         "(default 3)"), CHECK},
    {"--fovy", "DEG", N_("the screenshot's vertical field of view in degrees, 10..120, instead of searching 30..90 "
                      "for it"), CHECK},
    {"--report", "FILE.html", N_("a class's report: one page a browser opens (the pictures inside it), a summary and a "
                              "row for each screenshot, sortable by student or verdict"), CHECK},
    {"--csv", "FILE.csv", N_("a class's table: a row for each screenshot (student, file, verdict, correct, mistake, "
                          "also_fits, hidden, within, mean_error, message) for a spreadsheet"), CHECK},
    {"--save-scene", "FILE.toml", N_("also writes the scene as a scene file that draws this picture again"), RENDER},
    {"--show-vectors", "X,Y", N_("draws n, l, v and r (or h) at the surface point under pixel X,Y, labelled, and prints "
                              "the probe's terms there: a figure of the equations"), RENDER},
    {"--gizmos", "", N_("draws the lights: an arrow along a directional light, a wire ball at a point light, a spot "
                     "light's cones"), RENDER},
    {"--turntable", "N", N_("an animation of N frames, 2..720, rot_y turning 360/N degrees a frame, into -o's .gif or "
                         ".webp (lossless)"), RENDER},
    {"--fps", "F", N_("the turntable's frames a second, 1..100 (default 24; a GIF counts in hundredths of a second: 24 alternates 40 and 50 ms, at most 50)"),
     RENDER},
    {"--dpi", "N", N_("the PNG's resolution for print, 10..10000 dots an inch, written into the file (pHYs); "
                   "the pixels stay as --width and --height say (default: none written; 300 with --print-size)"), RENDER},
    {"--print-size", "WxH", N_("the printed size, in mm, cm or in (160x120mm, 6x4.5in): the pixels it takes at --dpi "
                            "(default 300) instead of --width and --height"), RENDER},
    {"--crop", "PX", N_("cuts the picture (every turntable frame alike) down to what is drawn, the object with its "
                     "lines and labels, with PX pixels of the background around it, 0..1000"), RENDER},
    {"--at", "X,Y", N_("the pixel to explain, from the top-left corner (default: the centre)"), PROBE},
    {"--screenshot-dir", "DIR", N_("the folder F12 saves numbered screenshots into (default: the current folder)"), VIEW},
    {"--compare", "NAME=A,B", N_("the picture split in two halves, the left with parameter NAME at A, the right at B, "
                              "each labelled (shading=vertex,fragment; NAME=A|B where the values have commas)"),
     VIEW | RENDER},
    {"--panel", "show|hide", N_("the parameter panel at the start (default hide; Tab shows and hides it)"), VIEW},
    {"--ui-scale", "S", N_("the panel's size, 0.5..4 (default: the monitor's content scale; 2 for a projector)"), VIEW},
    {"--present", "", N_("starts in presentation mode (F9): the panel's text 1/40 of the window's height, thick lines, "
                      "labelled vectors, for a lecture hall"), VIEW},
    {"--scene-out", "FILE.toml", N_("Ctrl+S's first scene file (the next ones are numbered after it; default: "
                                 "lightlab-scene-NNN.toml beside the screenshots)"), VIEW},
};

const OptionSpec EGGS_OPTIONS[] = {
    {"--search", "TEXT", N_("the species whose name, museum name, family or order contains TEXT (any case)"), 0},
    {"--sort", "COLUMN", N_("by a column, one of %s (default name)"), 0},
    {"--format", "FORMAT", N_("table (aligned, the default) or csv (for a spreadsheet)"), 0},
    {"--plot", "FILE.png", N_("instead of the list, the figure: every species in the plane of asymmetry and ellipticity, "
                           "some drawn as their eggs, into a PNG"), 0},
};

}  // namespace

std::span<const OptionSpec> commandOptions() { return COMMAND_OPTIONS; }
std::span<const OptionSpec> eggsOptions() { return EGGS_OPTIONS; }

std::string helpText(const OptionSpec& spec) { return core::fill(core::tr(spec.help), {EGG_COLUMNS}); }

std::string optionName(const core::Parameter& p) { return "--" + std::string(p.name); }

std::string helpOf(const core::Parameter& p) {
    std::string allowed = core::allowedText(p);
    allowed = core::values::afterMustBe(allowed);
    std::string help(core::tr(p.help));
    if (p.type != core::ParameterType::Flag && p.type != core::ParameterType::Path) help.append(": ").append(allowed);
    if (!p.defaultText.empty()) help.append(core::fill(core::tr(" (default %s)"), {core::tr(p.defaultText)}));
    return help;
}

const std::vector<OptionSpec>& options() {
    static const std::vector<OptionSpec> all = [] {
        std::vector<OptionSpec> out;
        for (const core::Parameter& p : core::parameters())
            if (p.type != core::ParameterType::Flag) out.push_back({optionName(p), std::string(p.valueName), helpOf(p)});
        out.insert(out.end(), commandOptions().begin(), commandOptions().end());
        return out;
    }();
    return all;
}

std::vector<std::string> flagNames() {
    std::vector<std::string> out;
    for (const core::Parameter& p : core::parameters())
        if (p.type == core::ParameterType::Flag) out.push_back(optionName(p));
    return out;
}

std::vector<std::string> spellings(const std::string& name) {
    std::vector<std::string> out;
    std::string all = name;
    for (std::size_t start = 0; start <= all.size();) {
        const std::size_t comma = std::min(all.find(',', start), all.size());
        out.push_back(all.substr(start, comma - start));
        start = comma + 1;
    }
    return out;
}

std::string commandsOf(unsigned mask) {
    std::vector<std::string> names;
    for (unsigned i = 0; i < COMMANDS; ++i)
        if (mask & (1u << i)) names.emplace_back(COMMAND_NAMES[i]);
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i)
        list = i == 0 ? names[i] : i + 1 == names.size() ? core::fill(core::tr("%s and %s"), {list, names[i]}) : list + ", " + names[i];
    return list;
}

bool isCommandOption(std::string_view name) {
    if (name == "help" || name == "h" || name == "version") return true;
    for (const OptionSpec& spec : commandOptions())
        for (const std::string& spelling : spellings(spec.name))
            if (std::string_view(spelling).substr(spelling.find_first_not_of('-')) == name && spec.name != "--light") return true;
    return false;
}

}  // namespace lightlab::app
