#pragma once
// Text that came from a user (an option's value, a file's name, a key in a pattern file), made
// safe to echo in a one-line message: control characters (newlines, terminal escapes, C1 codes)
// and bytes that are not UTF-8 are written as escapes, and a long value is cut.
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::core {

// The most characters of one echoed value that a message shows (then "... (N bytes)").
constexpr std::size_t ECHO_LIMIT = 60;
// The longest message lightlab prints in one line.
constexpr std::size_t MESSAGE_LIMIT = 1000;

// `text` with every control character and invalid byte escaped (\n, \t, \x1b, \u009b, \\), cut
// after `limit` characters with "... (N bytes)".
std::string escaped(std::string_view text, std::size_t limit = ECHO_LIMIT);

// escaped(text) between single quotes: how every message echoes a user's value.
std::string quoted(std::string_view text);

// A whole message made one printable line of at most MESSAGE_LIMIT bytes (control characters
// escaped, backslashes left as they are): the last guard before stderr, for text from libraries
// that may echo input raw.
std::string oneLine(std::string_view message, std::size_t limit = MESSAGE_LIMIT);

// `text` as a JSON string, escaped as the messages escape it (control characters, C1 codes and
// bytes that are not UTF-8 as in escaped(), so the JSON is always valid UTF-8) and then with
// JSON's own escapes. `name`: a file's name, whose backslashes are escaped as quoted() escapes
// them; otherwise a message, whose values were escaped already. Never cut.
std::string jsonString(std::string_view text, bool name);

// The length of the UTF-8 character at text[i] (1 to 4) with its code point, or 0 where the bytes
// there are not valid UTF-8 (overlong forms, surrogates and cut sequences included).
std::size_t utf8Character(std::string_view text, std::size_t i, char32_t& code);

// Whether text ends with suffix, ASCII letters compared without case (".TOML" ends with ".toml").
bool endsWithIgnoringCase(std::string_view text, std::string_view suffix);
// A file name's extension from its last dot on, in lower case (".glb" of "egg.GLB", and of a bare
// ".GLB", which std::filesystem calls a stem); empty without a dot.
std::string lowerExtension(std::string_view fileName);

// The Levenshtein distance between two words.
std::size_t editDistance(std::string_view a, std::string_view b);

// The one of `known` closest to `written` when it is close enough to be a likely typo (at most a
// third of its length, and at least 2, edits away), for "did you mean ...?"; else empty.
std::string closest(std::string_view written, std::initializer_list<std::string_view> known);
std::string closest(std::string_view written, const std::vector<std::string_view>& known);
// " (did you mean 'x'?)" for the closest of `known`, else for those that hold what was written
// ("normals": 'inward-normals'; at most three, " (did you mean 'a' or 'b'?)"); else empty.
std::string didYouMean(std::string_view written, const std::vector<std::string_view>& known);

// The lines of `text` laid out no wider than `width` as `measure` measures a piece: its own line
// breaks kept, a line broken only at a space, first at one outside brackets (between the terms
// of an equation, "A = 0.5, l = (0, 1, 0)"), then at one inside them, never inside a number or a
// word (a piece wider than the line stays whole); a continued line starts with the line's own
// indent and `more` spaces.
std::vector<std::string> wrapText(std::string_view text, float width,
                                  const std::function<float(std::string_view)>& measure, std::size_t more = 2);

}  // namespace lightlab::core
