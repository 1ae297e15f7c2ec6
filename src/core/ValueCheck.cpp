#include "core/ValueCheck.h"

#include "core/NumberText.h"
#include "core/Species.h"
#include "core/Translate.h"

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

namespace lightlab::core {

std::string_view typeName(ParameterType type) {
    switch (type) {
        case ParameterType::Number: return "number";
        case ParameterType::Integer: return "integer";
        case ParameterType::Flag: return "flag";
        case ParameterType::Choice: return "choice";
        case ParameterType::Triple: return "triple";
        case ParameterType::Pair: return "pair";
        case ParameterType::List: return "list";
        case ParameterType::Path: return "path";
        case ParameterType::Name: return "name";
    }
    return "";
}

}  // namespace lightlab::core

namespace lightlab::core::values {

double number(const Value& v) { return std::get<double>(v); }
const std::string& text(const Value& v) { return std::get<std::string>(v); }
const std::vector<double>& numbers(const Value& v) { return std::get<std::vector<double>>(v); }
glm::vec3 vec(const Value& v) { return {float(numbers(v)[0]), float(numbers(v)[1]), float(numbers(v)[2])}; }
Value of(glm::vec3 v) { return std::vector<double>{v.x, v.y, v.z}; }

glm::vec3 unit(const Value& v) {
    const glm::dvec3 d(numbers(v)[0], numbers(v)[1], numbers(v)[2]);
    if (std::abs(glm::length(d) - 1.0) < 1e-6) return glm::vec3(d);
    const glm::dvec3 scaled = d / std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    return glm::vec3(scaled / glm::length(scaled));
}

std::string list(std::span<const std::string_view> names) {
    std::string out;
    for (std::string_view n : names) out.append(out.empty() ? "" : ", ").append(n);
    return out;
}

std::string interval(double lo, double hi, bool upperOpen) {
    // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "[" + std::string.
    std::string out("[");
    return out.append(shortestNumber(lo, true)).append(", ").append(shortestNumber(hi, true)).append(upperOpen ? ")" : "]");
}

// The words after "must be", from the fields a parameter and a light field share.
std::string allowedValue(ParameterType type, std::string_view valueName, std::string_view rangeText, double lo, double hi,
                         std::span<const std::string_view> choices, bool nonZero, bool ordered, bool upperOpen, bool arrays) {
    const bool bounded = std::isfinite(lo);
    const std::string range = !rangeText.empty() ? fill(tr(" in %s"), {tr(rangeText)})
                              : bounded          ? fill(tr(" in %s"), {interval(lo, hi, upperOpen)})
                                                 : "";
    // "X,Y,Z, three numbers", "an array of three numbers" or "three numbers", and the same of two.
    const auto some = [&](std::string_view numbers, std::string_view rest) {
        if (arrays) return fill(tr("an array of %s%s%s"), {numbers, range, rest});
        if (valueName.empty()) return fill("%s%s%s", {numbers, range, rest});
        return fill(tr("%s, %s%s%s"), {valueName, numbers, range, rest});
    };
    switch (type) {
        case T::Number: return fill(tr("a number%s"), {range});
        case T::Integer: return fill(tr("an integer%s"), {range});
        case T::Flag: return std::string(tr("true or false"));
        case T::Choice:
        case T::Path: return fill(tr("one of %s"), {list(choices)});
        case T::Name:
            if (!rangeText.empty()) return std::string(tr(rangeText));
            return fill(tr("the name of a species of the table, at most %s characters (lightlab eggs lists them)"),
                        {std::to_string(MAX_SPECIES_NAME)});
        case T::Triple:
            if (valueName == "R,G,B") return fill(arrays ? tr("[r, g, b] with each a number%s") : tr("R,G,B with each a number%s"), {range});
            return some(tr("three numbers"), nonZero ? (bounded ? tr(", not all zero") : tr(" not all zero")) : "");
        case T::Pair: return some(tr("two numbers"), ordered ? tr(", the first <= the second") : "");
        case T::List:
            return fill(arrays ? tr("an array of strings, each one of %s (at least one)") : tr("a comma-separated list of %s (at least one)"),
                        {list(choices)});
    }
    return "";
}

std::string allowed(ParameterType type, std::string_view valueName, std::string_view rangeText, double lo, double hi,
                    std::span<const std::string_view> choices, bool nonZero, bool ordered, bool upperOpen, bool arrays) {
    return fill(tr("must be %s"), {allowedValue(type, valueName, rangeText, lo, hi, choices, nonZero, ordered, upperOpen, arrays)});
}

namespace {
std::string mustBePrefix() { return fill(tr("must be %s"), {""}); }
}  // namespace

std::string afterMustBe(const std::string& allowed) {
    const std::string mustBe = mustBePrefix();
    const std::size_t at = allowed.find(mustBe);
    return at == std::string::npos ? allowed : allowed.substr(at + mustBe.size());
}

bool saysMustBe(std::string_view message) { return message.starts_with(mustBePrefix()); }

std::string got(std::string_view shown) { return fill(tr(", got %s"), {shown}); }

// Checks a number against a range.
bool inRange(double v, double lo, double hi, bool upperOpen) {
    if (!std::isfinite(v)) return false;
    if (!std::isfinite(lo)) return true;  // any finite number (a direction, normalised in double)
    return v >= lo && (upperOpen ? v < hi : v <= hi);
}

// Checks a value against its type and range. A number kept as a float (`asFloat`: all but the
// egg's sizes and the directions, which are used in double) is checked as that float, and the
// value becomes it: 1e-50 is 0 and 89.999999999 is 90 once stored.
void check(ParameterType type, double lo, double hi, std::span<const std::string_view> choices, bool nonZero,
           bool ordered, bool upperOpen, bool asFloat, Value& value, const std::string& message) {
    const auto fail = [&] { throw ParameterError(message); };
    const auto toFloat = [&](double& v) {
        if (!asFloat || !std::isfinite(lo)) return;
        const float f = float(v);
        if (!std::isfinite(f)) fail();
        v = double(f);
    };
    if (auto* d = std::get_if<double>(&value)) toFloat(*d);
    if (auto* v = std::get_if<std::vector<double>>(&value))
        for (double& x : *v) toFloat(x);
    switch (type) {
        case T::Flag:
            if (!std::holds_alternative<bool>(value)) fail();
            return;
        case T::Number:
        case T::Integer: {
            if (!std::holds_alternative<double>(value)) fail();
            const double v = number(value);
            if (!inRange(v, lo, hi, upperOpen) || (type == T::Integer && v != std::floor(v))) fail();
            return;
        }
        case T::Choice:
            if (!std::holds_alternative<std::string>(value) ||
                std::find(choices.begin(), choices.end(), text(value)) == choices.end())
                fail();
            return;
        case T::Path:
        case T::Name:
            if (!std::holds_alternative<std::string>(value) || text(value).empty()) fail();
            // A Name's longest: `hi` where the row gives one (a file's path), else a species name's.
            if (type == T::Name && text(value).size() > (hi > 0 ? std::size_t(hi) : MAX_SPECIES_NAME)) fail();
            return;
        case T::Triple:
        case T::Pair: {
            if (!std::holds_alternative<std::vector<double>>(value)) fail();
            const auto& v = numbers(value);
            if (v.size() != (type == T::Triple ? 3u : 2u)) fail();
            bool allZero = true;
            for (double x : v) {
                if (!inRange(x, lo, hi, upperOpen)) fail();
                allZero = allZero && x == 0.0;
            }
            if (nonZero && allZero) fail();
            if (ordered && v[0] > v[1]) fail();
            return;
        }
        case T::List: {
            if (!std::holds_alternative<std::vector<std::string>>(value)) fail();
            const auto& v = std::get<std::vector<std::string>>(value);
            if (v.empty()) fail();
            for (const std::string& n : v)
                if (std::find(choices.begin(), choices.end(), n) == choices.end()) fail();
            return;
        }
    }
}

std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = text.find(',', start);
        parts.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) return parts;
        start = comma + 1;
    }
}

// A command-line value read as a value of this type, unchecked (an empty text where the
// shape is wrong: the check that follows says what is allowed).
Value parseText(ParameterType type, const std::string& text) {
    Value value;
    switch (type) {
        case T::Flag:
            if (text == "true") value = true;
            else if (text == "false") value = false;
            break;
        case T::Number:
        case T::Integer:
            if (auto v = decimalNumber(text)) value = *v;
            break;
        case T::Choice:
        case T::Path:
        case T::Name: value = text; break;
        case T::Triple:
        case T::Pair: {
            std::vector<double> v;
            for (const std::string& part : split(text)) {
                const auto x = decimalNumber(part);
                if (!x) {
                    v.clear();
                    break;
                }
                v.push_back(*x);
            }
            value = v;
            break;
        }
        case T::List: {
            std::vector<std::string> names;
            for (const std::string& part : split(text))
                if (std::find(names.begin(), names.end(), part) == names.end()) names.push_back(part);
            value = names;
            break;
        }
    }
    return value;
}

std::string colourHint(const std::vector<double>& parts) {
    bool over = false;
    std::string fractions;
    for (double x : parts) {
        if (!(x >= 0.0 && x <= 255.0)) return "";
        over = over || x > 1.0;
        char part[32];
        std::snprintf(part, sizeof part, "%.3g", x / 255.0);
        fractions.append(fractions.empty() ? "" : ",").append(part);
    }
    if (!over) return "";
    return fill(tr(" (a colour's parts are fractions of 1, not 0-255: write %s)"), {fractions});
}

}  // namespace lightlab::core::values
