#pragma once
// What the TOML readers (pattern and scene files) share: the text as toml++ may get it (ASCII
// only, nested at most MAX_TOML_NESTING levels), and the words of their messages.
#include "core/Text.h"
#include "io/InputFile.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <toml++/toml.h>
#include <utility>
#include <vector>

namespace lightlab::io {

// How deep a TOML file may nest: tables in headers and dotted keys, arrays and inline tables,
// one level each. Deeper text is refused before toml++ (which recurses once a level) reads it.
constexpr std::size_t MAX_TOML_NESTING = 32;

// The text as toml++ gets it: ASCII only. toml++ 3.3 reaches undefined behaviour when it tests
// some characters beyond ASCII for whitespace (its is_non_ascii_horizontal_whitespace), so none
// may reach it: in a basic string each becomes its \uXXXX escape (the same string once parsed),
// in a comment a '?', and anywhere else (a literal string, a key, a value) is an error. Columns
// of the escaped text map back to the file's.
class AsciiToml {
public:
    explicit AsciiToml(std::string_view text);
    const std::string& text() const { return mText; }
    // The first character no file may hold, with its place, if there was one.
    const std::optional<std::pair<toml::source_position, std::string>>& problem() const { return mProblem; }
    // A place in text() as a place in the file.
    toml::source_position original(toml::source_position at) const {
        std::size_t shift = 0;  // how much longer the escapes before it on its line made the line
        for (const Shift& s : mShifts) {
            if (s.line != at.line) continue;
            const std::size_t start = s.column + shift;  // the escape's first column in text()
            if (at.column <= start) break;
            if (at.column <= start + s.extra) return {at.line, toml::source_index(s.column)};  // inside it
            shift += s.extra;
        }
        return {at.line, toml::source_index(at.column - shift)};
    }

private:
    struct Shift {
        std::size_t line, column, extra;  // an escape at this file column, `extra` characters longer
    };
    bool problem(std::size_t line, std::size_t column, const std::string& what) {
        mProblem = {{toml::source_index(line), toml::source_index(column)}, what};
        return false;
    }
    std::string mText;
    std::vector<Shift> mShifts;
    std::optional<std::pair<toml::source_position, std::string>> mProblem;
};


// A value as a message echoes it: a number as written back, anything else by its type.
std::string describe(const toml::node& node);

// " (did you mean 'x'?)" when a known word is close to what was written.
std::string suggestion(std::string_view written, const std::vector<std::string_view>& known);

// toml++ reports an array left open by the next table header it cannot read as a value; this
// says which '[' is not closed instead (or nothing).
std::string unclosedBracketHint(const AsciiToml& ascii, const toml::source_region& where);

// "SOURCE:LINE:COLUMN", the source's name escaped.
std::string tomlPlace(const std::string& source, toml::source_position at);

// What the pattern and scene readers share: the text parsed as toml++ may get it, and every error
// thrown as Error("SOURCE:LINE:COLUMN: what"), at the place in the file (not in the escaped text).
template <class Error>
class TomlReader {
protected:
    explicit TomlReader(std::string source) : mSource(std::move(source)) {}

    toml::table parse(std::string_view text) {
        mAscii.emplace(text);
        if (const auto& problem = mAscii->problem()) failAt(problem->first, problem->second);
        try {
            return toml::parse(mAscii->text(), mSource);
        } catch (const toml::parse_error& e) {
            // toml++'s own words may echo a long key or value: cut them like every echo.
            fail(e.source(), core::oneLine(e.description(), 120) + unclosedBracketHint(*mAscii, e.source()));
        }
    }
    [[noreturn]] void fail(const toml::source_region& where, const std::string& what) const {
        failAt(original(where.begin), what);
    }
    [[noreturn]] void failAt(toml::source_position at, const std::string& what) const {
        throw Error(tomlPlace(mSource, at) + ": " + what);
    }
    std::string place(const toml::source_region& where) const { return tomlPlace(mSource, original(where.begin)); }
    const std::string& source() const { return mSource; }

private:
    toml::source_position original(toml::source_position at) const { return mAscii ? mAscii->original(at) : at; }
    std::string mSource;
    std::optional<AsciiToml> mAscii;  // the text toml++ parsed
};

}  // namespace lightlab::io
