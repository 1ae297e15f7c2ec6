#pragma once
// The types of the parameter table's values, shared by the parameters (core/Parameters.h) and a
// light's fields (core/LightSpec.h): what shape a value has, the value itself, and the error of
// a wrong one.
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

// The type's name in lower case ("number", "triple"): the web page's panel picks its widget by it.
std::string_view typeName(ParameterType type);

// A parameter's value: a flag, a number, a text (Choice, Path) or several numbers or names.
using ParameterValue = std::variant<bool, double, std::string, std::vector<double>, std::vector<std::string>>;

// A wrong value: `what` is the part after the parameter's name ("must be a number in [0, 1]");
// `hint`, where there is one, is said after the value written (" (did you mean 'pisanka'?)").
struct ParameterError : std::runtime_error {
    explicit ParameterError(const std::string& what, std::string hint = {})
        : std::runtime_error(what), hint(std::move(hint)) {}
    std::string hint;
};

}  // namespace lightlab::core
