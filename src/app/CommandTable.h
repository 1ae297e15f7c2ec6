#pragma once
// The command line's own table: the commands, and the options that are not the scene's
// parameters (those come from core::parameters(), one row each), with the names, values, help
// and commands of each. Options.cpp wires CLI11 from it and reads what was given; the help, the
// options reference (docs/options.md, `lightlab help options`) and the address's refusals of
// command options follow from it.
#include "core/Parameters.h"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::app {

// The commands an option belongs to; given to another, CLI11 leaves it over and the message says
// where it belongs.
enum : unsigned { VIEW = 1, RENDER = 2, EXPORT = 4, PROBE = 8, CHECK = 16, ALL = 31 };
inline constexpr const char* COMMAND_NAMES[] = {"view", "render", "export", "probe", "check"};
inline constexpr unsigned COMMANDS = 5;

// The columns of `lightlab eggs`, as --sort names them.
inline constexpr const char* EGG_COLUMNS = "name, family, length, breadth, asymmetry, ellipticity, eggs, volume";

// Every option is read as text and checked after CLI11 has split the command line, so that each
// error names its option and the range it allows in one line. The scene's parameters come from
// core::parameters() (every command takes them: export notes those that draw no mesh); these
// are the commands' own.
struct OptionSpec {
    std::string name;   // "--scene", "-o,--output"
    std::string value;  // how --help shows its value; empty for a flag of a command (--json)
    std::string help;
    unsigned commands = ALL;
};
std::span<const OptionSpec> commandOptions();
// The options of `lightlab eggs`: --search, --sort, --format, --plot, in this order.
std::span<const OptionSpec> eggsOptions();
// An option's help in the language of the messages.
std::string helpText(const OptionSpec& spec);

// "--ambient" for core's "ambient".
std::string optionName(const core::Parameter& p);
// A parameter's help line: its words, what it allows and its default.
std::string helpOf(const core::Parameter& p);
// Every option with a value: the scene's parameters (not the flags), then the commands' own.
const std::vector<OptionSpec>& options();
// The flags: the scene's parameters of type Flag.
std::vector<std::string> flagNames();
// The option names as typed ("-o,--output" is typed "--output" or "-o").
std::vector<std::string> spellings(const std::string& name);
// "export", "view and render", "view, render and export".
std::string commandsOf(unsigned mask);
// Whether `name` (without its dashes: "output", "o", "json", "help") is an option of the command
// line's own, not a parameter of the scene.
bool isCommandOption(std::string_view name);

}  // namespace lightlab::app
