#include "io/Toml.h"

#include "core/NumberText.h"
#include "core/Text.h"
#include "core/Translate.h"

#include <charconv>
#include <cstdio>
#include <cstring>

namespace lightlab::io {
namespace {

// Where a character of TOML text stands, as far as strings and comments go.
enum class Context { Code, BasicString, LiteralString, Comment };

struct TomlChar {
    std::string_view bytes;  // one character (a whole string delimiter, such as """, is one)
    std::size_t line, column;  // from 1; columns count characters, as toml++ does
    Context context;           // string delimiters count as code
    bool escaped;              // in a basic string, right after a backslash
    bool utf8;                 // false for a byte that is not valid UTF-8
    char32_t code;             // its code point
};

// Calls visit(TomlChar) for each character of TOML text, in order, until visit returns false.
template <class Visit>
void scanToml(std::string_view text, Visit visit) {
    std::size_t line = 1, column = 0;
    std::string_view quote;  // the open string's delimiter: ", ', """ or '\'''
    bool comment = false, escape = false;
    for (std::size_t i = 0; i < text.size();) {
        char32_t code = 0;
        const std::size_t n = core::utf8Character(text, i, code);
        const char ch = text[i];
        TomlChar c{text.substr(i, n ? n : 1), line, ++column,
                   comment ? Context::Comment : quote.empty() ? Context::Code
                                              : quote[0] == '"' ? Context::BasicString : Context::LiteralString,
                   escape, n != 0, code};
        if (ch == '\n') {
            comment = escape = false;
            if (quote.size() == 1) quote = {};  // a one-line string ends with its line
        } else if (c.context == Context::BasicString || c.context == Context::LiteralString) {
            if (escape) escape = false;
            else if (ch == '\\' && c.context == Context::BasicString) escape = true;
            else if (text.substr(i, quote.size()) == quote) c.bytes = quote, c.context = Context::Code, quote = {};
        } else if (c.context == Context::Code) {
            if (ch == '#') c.context = Context::Comment, comment = true;
            else if (ch == '"' || ch == '\'')
                quote = c.bytes = text.substr(i, 3) == std::string(3, ch) ? text.substr(i, 3) : text.substr(i, 1);
        }
        if (!visit(c)) return;
        i += c.bytes.size();
        if (c.bytes.size() > 1 && static_cast<unsigned char>(ch) < 0x80) column += c.bytes.size() - 1;  // """ or '\'''
        if (ch == '\n') ++line, column = 0;
    }
}

// How deep the text nests: tables in table headers and dotted keys (a.b.c = 1 is three levels),
// arrays and inline tables. toml++ recurses once a level and would run out of stack on a deep
// enough file (35,000 levels in 70 kB; 3,000 under a 256 kB stack), so the depth is measured on
// the text before toml++ reads it.
class Nesting {
public:
    // The depth after this character of code.
    std::size_t step(char ch) {
        switch (ch) {
        case '\n':
            if (mOpen.empty()) mKey = true, mDots = 0;  // a new line at the top starts a key or a header
            break;
        case '.':
            if (mKey) ++mDots;  // a dotted key (in a value, a number's point)
            break;
        case '=':
            mKey = false;  // the value of the key so far
            break;
        case '[':
        case '{':
            mOpen.push_back({ch, mDots});  // a header's bracket, an array or an inline table
            if (ch == '{') mKey = true;
            break;
        case ',':
            if (!mOpen.empty() && mOpen.back().bracket == '{') mKey = true, mDots = mOpen.back().dots;  // the next key
            break;
        case ']':
        case '}':
            if (!mOpen.empty()) mDots = mOpen.back().dots, mOpen.pop_back();
            if (ch == '}') mKey = false;
            break;
        default:
            break;
        }
        return mOpen.size() + mDots;
    }

private:
    struct Open {
        char bracket;
        std::size_t dots;  // the dotted key's levels where it opened
    };
    std::vector<Open> mOpen;
    bool mKey = true;  // reading a key (or a table header), not a value
    std::size_t mDots = 0;
};

}  // namespace

AsciiToml::AsciiToml(std::string_view text) {
    // A byte-order mark (Windows editors write one) is no character of the TOML text.
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
    mText.reserve(text.size());
    Nesting nesting;
    scanToml(text, [&](const TomlChar& c) {
        if (!c.utf8) return problem(c.line, c.column, core::tr("a byte that is not UTF-8: the file must be UTF-8 text"));
        const bool code = c.context == Context::Code || (c.context == Context::Comment && c.bytes == "\n");  // a comment's end
        if (code && c.bytes.size() == 1 && nesting.step(c.bytes[0]) > MAX_TOML_NESTING)
            return problem(c.line, c.column,
                           core::fill(core::tr("nested more than %s levels deep (tables, dotted keys, arrays and inline "
                                               "tables inside each other): lightlab's files need a few"),
                                      {std::to_string(MAX_TOML_NESTING)}));
        if (static_cast<unsigned char>(c.bytes[0]) < 0x80) {
            mText.append(c.bytes);
            return true;
        }
        if (c.context == Context::Comment) {
            mText += '?';
            return true;
        }
        if (c.context != Context::BasicString || c.escaped)
            return problem(c.line, c.column, c.context == Context::LiteralString
                                  ? core::tr("a character beyond ASCII in a 'literal' string: write it in a \"basic\" string")
                                  : core::tr("a character beyond ASCII outside a string or comment: TOML allows them only "
                                             "inside quotes"));
        char escape[16];
        std::snprintf(escape, sizeof escape, c.code > 0xFFFF ? "\\U%08X" : "\\u%04X", unsigned(c.code));
        mText += escape;
        mShifts.push_back({c.line, c.column, std::strlen(escape) - 1});
        return true;
    });
}

// A value as the message echoes it: a number as written back, anything else by its type.
std::string describe(const toml::node& node) {
    if (const auto v = node.value<double>(); v && node.is_number()) {
        return core::shortestNumber(*v, true);  // reads back as the same double: 1.0000000001 stays so
    }
    if (const auto* text = node.as_string()) return core::fill(core::tr("the string %s"), {core::quoted(text->get())});
    if (node.is_boolean()) return node.value_or(false) ? "true" : "false";
    if (const auto* array = node.as_array()) {
        // A short array of numbers as written ("[30, 20]"), any other by its size.
        bool numbers = array->size() <= 8;
        for (const toml::node& item : *array) numbers = numbers && item.is_number();
        if (!numbers || array->empty()) return core::fill(core::tr("an array of %s values"), {std::to_string(array->size())});
        std::string out = "[";
        for (const toml::node& item : *array) out.append(out.size() > 1 ? ", " : "").append(describe(item));
        return out + "]";
    }
    if (node.is_table()) return core::tr("a table");
    return core::tr("a date or time");
}

// ", did you mean 'x'?" when a known word is close to what was written.
std::string suggestion(std::string_view written, const std::vector<std::string_view>& known) {
    const std::string best = core::closest(written, known);
    return best.empty() ? "" : core::fill(core::tr(" (did you mean %s?)"), {std::string("'").append(best).append("'")});
}


// toml++ reports an array left open by the next table header it cannot read as a value; say
// which '[' is not closed instead.
std::string unclosedBracketHint(const AsciiToml& ascii, const toml::source_region& where) {
    std::vector<toml::source_position> open;  // each '[' not closed yet
    scanToml(ascii.text(), [&](const TomlChar& c) {
        if (c.line > where.begin.line || (c.line == where.begin.line && c.column >= where.begin.column)) return false;
        if (c.context == Context::Code && c.bytes == "[") open.push_back({toml::source_index(c.line), toml::source_index(c.column)});
        else if (c.context == Context::Code && c.bytes == "]" && !open.empty()) open.pop_back();
        return true;
    });
    if (open.empty() || open.back().line >= where.begin.line) return "";
    const toml::source_position at = ascii.original(open.back());
    return core::fill(core::tr(" (the '[' at line %s, column %s is not closed: a ']' is missing)"),
                      {std::to_string(at.line), std::to_string(at.column)});
}


std::string tomlPlace(const std::string& source, toml::source_position at) {
    return core::escaped(source, 200) + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
}

}  // namespace lightlab::io
