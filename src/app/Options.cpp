#include "app/Options.h"

#include "app/CommandTable.h"
#include "app/Given.h"
#include "app/Interpret.h"
#include "app/OptionsReference.h"
#include "app/Outputs.h"
#include "core/Parameters.h"
#include "core/Text.h"
#include "core/Translate.h"
#include "core/ValueCheck.h"
#include "io/MeshFormat.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string_view>
#include <vector>

namespace lightlab::app {
namespace {

// The options of one command (the window's on the top level too), as text.
class RawOptions {
public:
    RawOptions(CLI::App& app, unsigned command) {
        for (const OptionSpec& spec : options()) {
            if (!(spec.commands & command)) continue;
            if (spec.value.empty()) {  // a flag among the commands' options
                mCommandFlags[spec.name] = app.add_flag(spec.name)->description(helpText(spec));
                continue;
            }
            if (spec.name == "--light") {  // the one option given more than once on purpose
                mLightOption = app.add_option(spec.name, mLights, helpText(spec))
                                   ->type_name(spec.value)
                                   ->allow_extra_args(false)
                                   ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
                continue;
            }
            // Given twice, the last one counts (a script may append an override).
            mOptions[spec.name] = app.add_option(spec.name, mValues[spec.name], helpText(spec))
                                      ->type_name(spec.value)
                                      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
        }
        // A flag takes --two-sided, --two-sided=true or --two-sided=false (and refuses other values).
        for (const core::Parameter& p : core::parameters())
            if (p.type == core::ParameterType::Flag)
                mFlags[optionName(p)] = app.add_flag(optionName(p), mFlagValues[optionName(p)], std::string(core::tr(p.help)));
    }
    // What was given, once CLI11 has parsed.
    GivenOptions read() const {
        GivenOptions out;
        for (const auto& [name, option] : mOptions)
            if (option->count() > 0) out.values[name] = {mValues.at(name), option->count()};
        for (const auto& [name, option] : mFlags)
            if (option->count() > 0) out.flags[name] = {mFlagValues.at(name), option->count()};
        for (const auto& [name, option] : mCommandFlags)
            if (option->count() > 0) {
                const std::string last = option->results().empty() ? "" : option->results().back();
                out.commandFlags[name] = last != "false" && last != "-1";  // --json=false (CLI11 writes false as -1)
            }
        out.lights = mLights;
        return out;
    }

private:
    std::map<std::string, std::string> mValues;
    std::map<std::string, bool> mFlagValues;
    std::map<std::string, CLI::Option*> mOptions, mFlags, mCommandFlags;
    std::vector<std::string> mLights;
    CLI::Option* mLightOption = nullptr;
};

// " (did you mean x?)" when one of `known` is close to what was written.
std::string didYouMean(const std::string& written, const std::vector<std::string>& known) {
    if (written.size() <= 3) return "";  // "-w", "--h": too short to guess from
    const std::string best = core::closest(written, std::vector<std::string_view>(known.begin(), known.end()));
    return best.empty() ? "" : core::fill(core::tr(" (did you mean %s?)"), {best});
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
                    throw UsageError(core::fill(core::tr("%s is not an option of the window: it is for %s, written after the "
                                                         "command (lightlab %s %s ...)"),
                                                {name, commandsOf(spec.commands), commandsOf(spec.commands & ~VIEW), name}));
                if (spelling == name)
                    throw UsageError(core::fill(core::tr("%s is not an option of %s: it is for %s (see %s)"),
                                                {name, where, commandsOf(spec.commands), help}));
                if (spec.commands & (1u << int(command))) here.push_back(spelling);
            }
        for (const std::string& flag : flagNames()) here.push_back(flag);
        here.emplace_back("--help");
        throw UsageError(core::fill(core::tr("unknown option %s%s; see %s"), {core::quoted(name), didYouMean(name, here), help}));
    }
    if (!commandGiven) {
        const std::vector<std::string> commands{"view", "render", "export", "probe", "check", "eggs", "help"};
        throw UsageError(core::fill(core::tr("unknown command %s%s; the commands are view, render, export, probe, check, eggs and help"),
                                    {core::quoted(arg), didYouMean(arg, commands)}));
    }
    // A file where none is taken: a second scene file, or an output without its -o.
    const bool output = command == Command::Export ? io::meshFormatFromPath(arg).has_value()
                        : command == Command::Render ? core::endsWithIgnoringCase(arg, ".png") ||
                                                           core::endsWithIgnoringCase(arg, ".gif") ||
                                                           core::endsWithIgnoringCase(arg, ".webp")
                                                     : false;
    const std::string hint = core::endsWithIgnoringCase(arg, ".toml")
                                 ? std::string(core::tr(" (a command reads one scene file, --scene FILE.toml; options after it override it)"))
                             : output ? core::fill(core::tr(" (to name the file, write -o %s)"), {core::quoted(arg)})
                                      : "";
    throw UsageError(core::fill(core::tr("unexpected argument %s after %s%s; see %s"), {core::quoted(arg), where, hint, help}));
}

}  // namespace

// --lang LANG, anywhere on the line, taken out before the options are read: the language of every
// message from here on ("auto": the environment's, as gettext reads it).
static std::vector<const char*> takeLanguage(int argc, const char* const* argv) {
    std::vector<const char*> rest;
    std::optional<std::string> chosen;
    for (int i = 0; i < argc; ++i) {
        const std::string_view arg(argv[i]);
        if (i == 0 || (arg != "--lang" && !arg.starts_with("--lang="))) {
            rest.push_back(argv[i]);
            continue;
        }
        if (arg == "--lang" && i + 1 == argc) chosen = "";
        else chosen = arg == "--lang" ? std::string(argv[++i]) : std::string(arg.substr(7));
    }
    if (!chosen) return rest;  // the language as it is (main sets the environment's)
    std::vector<std::string_view> codes(core::languages().begin(), core::languages().end());
    if (*chosen != "auto" && (chosen->find_first_of("_.@-") != std::string::npos || !core::setLanguage(*chosen))) {
        throw UsageError(core::fill(core::tr("--lang must be one of %s or auto%s"), {core::values::list(codes), got(*chosen)}));
    }
    if (*chosen == "auto") core::setLanguage(core::languageFromEnvironment());
    return rest;
}

std::optional<CommandLine> parseCommandLine(int argcGiven, const char* const* argvGiven) {
    const std::vector<const char*> args = takeLanguage(argcGiven, argvGiven);
    const int argc = int(args.size());
    const char* const* argv = args.data();
    CLI::App app{core::tr("lightlab: the lighting model of real-time graphics, after the lab sheet "
                 "\"Basics of the OpenGL lighting model\" (docs/lab.md).\n"
                 "With no command it opens the window; render draws headless into a PNG; export writes the "
                 "object as OBJ, PLY, STL or glTF binary; probe explains one pixel; check compares a screenshot of your own "
                 "program with the equations and names the mistake it shows; eggs lists the 1,400 measured "
                 "species' eggs.\n"
                 "--lang LANG, before or after the command: the language of the messages, en or pl (else the "
                 "environment's: LANGUAGE, LC_ALL, LC_MESSAGES, LANG)."),
                 "lightlab"};
    // CLI11's own words in --help (one formatter for every command).
    const auto formatter = app.get_formatter();
    formatter->label("Usage", core::trc("help", "Usage"));
    formatter->label("OPTIONS", core::trc("help", "OPTIONS"));
    formatter->label("SUBCOMMAND", core::trc("help", "SUBCOMMAND"));
    formatter->label("Positionals", core::trc("help", "Positionals"));
    formatter->label("REQUIRED", core::trc("help", "REQUIRED"));
    app.option_defaults()->group(core::trc("help", "Options"));  // the groups' headings, which the commands inherit
    app.group(core::trc("help", "Subcommands"));
    app.set_help_flag("-h,--help", core::tr("Print this help message and exit"));
    app.set_version_flag("--version", "lightlab 0.1.0", core::tr("Display program version information and exit"));
    app.allow_extras();
    RawOptions top(app, VIEW);
    CLI::App* subcommands[COMMANDS] = {
        app.add_subcommand("view", core::tr("open the window (the default)")),
        app.add_subcommand("render", core::tr("draw the scene headless (EGL) into a PNG (-o)")),
        app.add_subcommand("export", core::tr("write the object to a mesh file (-o): .obj, .ply, .stl or .glb, by extension")),
        app.add_subcommand("probe", core::tr("explain one pixel (--at X,Y): the surface point, its normal and every term of the "
                                    "equations, beside the pixel lightlab renders")),
        app.add_subcommand("check", core::tr("compare screenshots of your own program (PNG files) with lightlab's picture of the same "
                                    "scene: right or not, and the mistake that explains it")),
    };
    std::vector<std::unique_ptr<RawOptions>> raw;
    for (unsigned i = 0; i < COMMANDS; ++i) {
        subcommands[i]->allow_extras();
        subcommands[i]->get_help_ptr()->group(core::trc("help", "Options"));  // made before the defaults were copied
        raw.push_back(std::make_unique<RawOptions>(*subcommands[i], 1u << i));
    }
    // The species' table: no scene, options of its own.
    CLI::App* eggs = app.add_subcommand("eggs", core::tr("list the measured eggs of 1,400 bird species (Stoddard et al. 2017) that "
                                                "--egg-species makes"));
    eggs->allow_extras();
    eggs->get_help_ptr()->group(core::trc("help", "Options"));
    std::string eggsValues[4];  // --search, --sort, --format, --plot, in the table's order
    std::string &eggsSearch = eggsValues[0], &eggsSort = eggsValues[1], &eggsFormat = eggsValues[2], &eggsPlot = eggsValues[3];
    std::vector<CLI::Option*> eggsOptions;
    for (const OptionSpec& spec : app::eggsOptions())
        eggsOptions.push_back(eggs->add_option(spec.name, eggsValues[eggsOptions.size()], helpText(spec))
                                  ->type_name(spec.value)
                                  ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast));  // the last counts
    eggs->footer(core::tr("Example:\n  lightlab eggs --search uria\n  lightlab eggs --sort asymmetry --format csv > eggs.csv"));
    CLI::App* help = app.add_subcommand("help", core::tr("show the help of lightlab or of one command (lightlab help render)"));
    std::string topic;
    help->add_option("command", topic, core::tr("view, render, export, probe, check or eggs"))->type_name("COMMAND");
    subcommands[1]->footer(core::tr("Example:\n  lightlab render --stage pisanka --pattern hutsul --zoom 2.4 -o hutsul.png"));
    subcommands[2]->footer(core::tr("Example:\n  lightlab export --object pisanka --egg-preset hen --scale 20 -o hen.stl"));
    subcommands[3]->footer(core::tr("Example:\n  lightlab probe --stage diffuse --rotate-y 30 --at 400,250"));
    subcommands[4]->footer(core::tr("The screenshots are named after the command: lightlab check SCREENSHOT.png... [scene options, "
                           "--scene FILE.toml] [--json] [-o DIFF.png]\nExamples:\n  lightlab check mine.png --stage diffuse --rotate-x 20 --rotate-y 30 -o mine-check.png\n"
                           "  lightlab check --json submissions/*.png --scene lab.toml > grades.jsonl\n"
                           "Exit status: 0 every screenshot right, 1 one is not (its diagnosis printed), 2 a usage error "
                           "(an option, or a file that is not a PNG)."));
    app.footer(
        "Examples:\n"
        "  lightlab                                        the window (keys: arrows, F1/F2, 1-9, 0, N, O, E, P, M, V, G, F3-F6, F12, Esc)\n"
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
        if (p.type != core::ParameterType::Flag) takes[optionName(p)] = core::values::afterMustBe(core::allowedText(p));
    for (const OptionSpec& spec : commandOptions())
        if (!spec.value.empty())
            for (const std::string& spelling : spellings(spec.name)) takes[spelling] = spec.value;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg(argv[i]);
        if (arg == "--")
            throw UsageError(std::string(core::tr("'--' means nothing to lightlab: every argument is an option with its value, or a command")));
        if (const auto what = takes.find(arg); what != takes.end() && (i + 1 == argc || std::string_view(argv[i + 1]).starts_with("--")))
            throw UsageError(core::fill(core::tr("%s needs a value: %s"), {arg, what->second}));
        // A flag's value is true or false, exactly (CLI11 would also take yes, on, 2 and -1).
        const std::size_t eq = arg.find('=');
        if (eq == std::string_view::npos || !arg.starts_with("--")) continue;
        const std::string name(arg.substr(0, eq));
        const std::string_view value = arg.substr(eq + 1);
        if (std::find(flags.begin(), flags.end(), name) != flags.end() && value != "true" && value != "false")
            throw UsageError(core::fill(core::tr("%s takes true or false (%s alone is %s=true)%s"), {name, name, name, got(std::string(value))}));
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
        throw UsageError(core::fill(core::tr("%s (see %s)"), {e.what(), help}));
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
        throw UsageError(core::fill(core::tr("help: unknown command %s%s; the commands are view, render, export, probe, check and "
                                             "eggs (help options: every option)"),
                                    {core::quoted(topic), didYouMean(topic, {"view", "render", "export", "probe", "check", "eggs", "options"})}));
    }
    if (eggs->parsed()) {
        if (!eggs->remaining().empty()) {
            const std::string arg = eggs->remaining().front();  // remaining() returns a copy
            throw UsageError(core::fill(core::tr("eggs takes --search, --sort, --format and --plot, not %s%s (lightlab eggs --help)"),
                                        {core::quoted(arg), didYouMean(arg.substr(0, arg.find('=')), {"--search", "--sort", "--format", "--plot"})}));
        }
        for (const CLI::Option* option : eggsOptions)
            if (option->count() > 0 && option->as<std::string>().empty())
                throw UsageError(core::fill(core::tr("%s needs a value: %s"), {option->get_name(), option->get_type_name() + got("")}));
        CommandLine c = interpretEggs(eggsSearch, eggsSort, eggsFormat, eggsPlot);
        for (const CLI::Option* option : eggsOptions)  // the last counts, and a note says so
            if (option->count() > 1)
                c.notes.push_back(core::fill(core::tr("%s is given %s times: the last, %s, counts"),
                                             {option->get_name(), std::to_string(option->count()), core::quoted(option->as<std::string>())}));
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
        for (const std::string& name : top.read().names())
            for (const OptionSpec& spec : options())
                if (spec.name == name && !(spec.commands & (1u << index)))
                    throw UsageError(core::fill(core::tr("%s is not an option of %s: it is for %s"),
                                                {spellings(spec.name).back(), COMMAND_NAMES[index], commandsOf(spec.commands)}));
    const GivenOptions topGiven = top.read(), commandGiven_ = raw[std::size_t(index)]->read();
    CommandLine c =
        commandGiven ? interpret(command, Given(commandGiven_, &topGiven)) : interpret(command, Given(topGiven, nullptr));
    if (command == Command::Check) {
        checkFiles(c, files);
        // A student's folder with a scene file of its own: the command's options over that file
        // (a file that cannot be read: that student's screenshots say why, the others are checked).
        for (const Submission& s : c.checkSubmissions)
            if (!s.sceneFile.empty() && !c.studentScenes.count(s.sceneFile) && !c.studentSceneErrors.count(s.sceneFile)) {
                GivenOptions withScene = commandGiven ? commandGiven_ : topGiven;
                withScene.values["--scene"] = {s.sceneFile, 1};
                try {
                    const CommandLine student = commandGiven ? interpret(command, Given(withScene, &topGiven))
                                                             : interpret(command, Given(withScene, nullptr));
                    c.studentScenes.emplace(s.sceneFile, CommandLine::StudentScene{student.state, student.rotationsGiven});
                } catch (const UsageError& e) {
                    c.studentSceneErrors.emplace(s.sceneFile, e.what());
                }
            }
    }
    refuseOutputsOverInputs(c);
    return c;
}

}  // namespace lightlab::app
