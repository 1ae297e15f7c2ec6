#pragma once
// The value types the parameter rows and a light's fields share: a value's parts (a number, a
// text, numbers, a vec3, a unit direction), a value read from command-line text, its check
// against a type and range, and the words of what a type allows. Inside core only
// (core/Parameters.cpp and core/LightSpec.cpp).
#include "core/ParameterTypes.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <glm/vec3.hpp>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::core::values {

using T = ParameterType;
using Value = ParameterValue;
inline constexpr double INF = std::numeric_limits<double>::infinity();  // a range without bounds

double number(const ParameterValue& v);
const std::string& text(const ParameterValue& v);
const std::vector<double>& numbers(const ParameterValue& v);
glm::vec3 vec(const ParameterValue& v);
ParameterValue of(glm::vec3 v);
// A direction normalised in double: a tiny but non-zero vector would underflow when squared in
// float. One that is unit length already, as far as a float can be, is kept as it is, so that a
// direction written out and read back is the same float vector.
glm::vec3 unit(const ParameterValue& v);

template <std::size_t N>
std::size_t indexOf(const std::array<std::string_view, N>& names, const ParameterValue& v) {
    return std::size_t(std::find(names.begin(), names.end(), text(v)) - names.begin());
}

// "a, b, c".
std::string list(std::span<const std::string_view> names);
// "[lo, hi]" or "[lo, hi)".
std::string interval(double lo, double hi, bool upperOpen);
// The words from "must be", from the fields a parameter and a light field share; with `arrays`,
// a scene file's (arrays where the command line writes commas: "must be an array of three numbers").
std::string allowed(ParameterType type, std::string_view valueName, std::string_view rangeText, double lo, double hi,
                    std::span<const std::string_view> choices, bool nonZero, bool ordered, bool upperOpen, bool arrays = false);
// What allowed() says after its "must be" (in the language of the messages): "a number in [0, 1]".
std::string afterMustBe(const std::string& allowed);
// Whether a message starts as allowed()'s do, with what the value must be (in the language of the
// messages): the value written is then added to it with got().
bool saysMustBe(std::string_view message);
// ", got SHOWN" in the language of the messages: what a message adds of the value written, shown
// as the caller shows it (quoted, or described: "a string 'x'").
std::string got(std::string_view shown);
// Checks a value against its type and range (a float field as that float: the value becomes
// it); throws ParameterError(message).
void check(ParameterType type, double lo, double hi, std::span<const std::string_view> choices, bool nonZero,
           bool ordered, bool upperOpen, bool asFloat, ParameterValue& value, const std::string& message);
// "a,b,c" split at its commas (empty parts kept).
std::vector<std::string> split(const std::string& text);
// A command-line value read as a value of this type, unchecked (an empty text where the shape is
// wrong: the check that follows says what is allowed).
ParameterValue parseText(ParameterType type, const std::string& text);
// " (a colour's parts are fractions of 1, not 0-255: write 1,0,0)" for the numbers of a colour
// (R,G,B in [0, 1]) written in 0-255; else empty.
std::string colourHint(const std::vector<double>& parts);

}  // namespace lightlab::core::values
