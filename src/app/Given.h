#pragma once
// What the command line gave, as text, once CLI11 has split it: one level's options (the
// command's, or the window's given before the command), and the two levels read as one, the
// command's first. interpret() and the rules read the options through it, never CLI11.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lightlab::app {

struct GivenOptions {
    struct Value {
        std::string last;  // given twice, the last one counts (a script may append an override)
        std::size_t count = 0;
    };
    struct Flag {
        bool last = false;
        std::size_t count = 0;
    };
    std::map<std::string, Value> values;       // options with a value, by their table name ("-o,--output")
    std::map<std::string, Flag> flags;         // the scene's flags ("--two-sided")
    std::map<std::string, bool> commandFlags;  // a command's flags given ("--json"): false where the last was =false
    std::vector<std::string> lights;           // every --light, in order
    // Every option given, by its table name.
    std::vector<std::string> names() const;
};

// The command's options, then those given on the top level before the command.
class Given {
public:
    Given(const GivenOptions& command, const GivenOptions* top) : mCommand(command), mTop(top) {}
    std::optional<std::string> operator[](const std::string& name) const;
    // A flag's value where it was given.
    std::optional<bool> flag(const std::string& name) const;
    // The --light options: the command's, or those given before it.
    const std::vector<std::string>& lights() const;
    // A command's flag (--real-size, --gizmos): whether it was given (and not =false).
    bool commandFlag(const std::string& name) const;
    // How many times an option with a value was given.
    std::size_t count(const std::string& name) const;
    // A note for each option given more than once that keeps one value (the last).
    std::vector<std::string> repeated() const;
    // Whether an option was given: a flag, set; an option with a value, any value.
    bool has(const std::string& name) const;

private:
    const GivenOptions& mCommand;
    const GivenOptions* mTop;
};

}  // namespace lightlab::app
