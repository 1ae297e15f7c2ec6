#include "core/Text.h"

#include "core/Translate.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <vector>

namespace lightlab::core {

std::size_t utf8Character(std::string_view text, std::size_t i, char32_t& code) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char b = byte(i);
    if (b < 0x80) {
        code = b;
        return 1;
    }
    std::size_t n = 0;
    char32_t min = 0;
    if ((b & 0xE0) == 0xC0) n = 2, code = b & 0x1F, min = 0x80;
    else if ((b & 0xF0) == 0xE0) n = 3, code = b & 0x0F, min = 0x800;
    else if ((b & 0xF8) == 0xF0) n = 4, code = b & 0x07, min = 0x10000;
    else return 0;
    if (i + n > text.size()) return 0;
    for (std::size_t k = 1; k < n; ++k) {
        if ((byte(i + k) & 0xC0) != 0x80) return 0;
        code = (code << 6) | (byte(i + k) & 0x3F);
    }
    if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
    return n;
}

namespace {

std::string escape(std::string_view text, std::size_t limit, bool backslash) {
    std::string out;
    std::size_t shown = 0, i = 0;
    for (; i < text.size() && shown < limit; ++shown) {
        char32_t code = 0;
        const std::size_t n = utf8Character(text, i, code);
        char buffer[16];
        if (n == 0) {
            std::snprintf(buffer, sizeof buffer, "\\x%02x", static_cast<unsigned char>(text[i]));
            out += buffer;
            i += 1;
            continue;
        }
        if (code == '\n') out += "\\n";
        else if (code == '\t') out += "\\t";
        else if (code == '\r') out += "\\r";
        else if (code == '\\' && backslash) out += "\\\\";
        else if (code < 0x20 || code == 0x7F) {
            std::snprintf(buffer, sizeof buffer, "\\x%02x", unsigned(code));
            out += buffer;
        } else if ((code >= 0x80 && code <= 0x9F) || code == 0x2028 || code == 0x2029 || (code >= 0x202A && code <= 0x202E) ||
                   (code >= 0x2066 && code <= 0x2069)) {
            // C1 controls (0x9b is a terminal's CSI), line separators and bidirectional overrides.
            std::snprintf(buffer, sizeof buffer, "\\u%04x", unsigned(code));
            out += buffer;
        } else {
            out.append(text.substr(i, n));
        }
        i += n;
    }
    if (i < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
    return out;
}

}  // namespace

std::string escaped(std::string_view text, std::size_t limit) { return escape(text, limit, true); }

std::string quoted(std::string_view text) {
    std::string out(1, '\'');
    out += escaped(text);
    out += '\'';
    return out;
}

std::string oneLine(std::string_view message, std::size_t limit) {
    // Backslashes stay as they are: the values in the message were escaped already.
    std::string line = escape(message, limit, false);
    if (line.size() > limit) {  // escapes make it longer than the characters it shows
        std::size_t cut = limit - 4;
        while (cut > 0 && (static_cast<unsigned char>(line[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
        line = line.substr(0, cut) + " ...";
    }
    return line;
}

std::string jsonString(std::string_view text, bool name) {
    const std::string safe = escape(text, std::string_view::npos, name);
    std::string out = "\"";
    for (const char c : safe) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;  // escape() left no control character
    }
    return out + "\"";
}

bool endsWithIgnoringCase(std::string_view text, std::string_view suffix) {
    if (text.size() < suffix.size()) return false;
    return std::equal(suffix.begin(), suffix.end(), text.end() - std::ptrdiff_t(suffix.size()), [](char a, char b) {
        return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
    });
}

std::string lowerExtension(std::string_view fileName) {
    const std::size_t dot = fileName.rfind('.');
    if (dot == std::string_view::npos) return {};
    std::string extension(fileName.substr(dot));
    for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
    return extension;
}

std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string closest(std::string_view written, const std::vector<std::string_view>& known) {
    // Without case ("STAGE": 'stage'); a text far longer than every name is like none of them, and
    // a name whose length differs by the distance to beat is skipped unmeasured: so the cost is
    // bounded whatever was written.
    std::size_t longest = 0;
    for (std::string_view k : known) longest = std::max(longest, k.size());
    if (written.size() > 2 * longest + 8) return "";
    const auto lower = [](std::string_view t) {
        std::string out(t);
        for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
        return out;
    };
    const std::string wanted = lower(written);
    std::string_view best;
    std::size_t bestDistance = std::max<std::size_t>(2, written.size() / 3) + 1;
    for (std::string_view k : known) {
        const std::size_t gap = k.size() > wanted.size() ? k.size() - wanted.size() : wanted.size() - k.size();
        if (gap >= bestDistance) continue;
        if (const std::size_t d = editDistance(wanted, lower(k)); d < bestDistance) best = k, bestDistance = d;
    }
    return std::string(best);
}

std::string didYouMean(std::string_view written, const std::vector<std::string_view>& known) {
    std::vector<std::string_view> names;
    if (const std::string best = closest(written, known); !best.empty())
        names.push_back(*std::find(known.begin(), known.end(), best));
    else if (written.size() >= 3)
        for (std::string_view k : known)
            if (k.size() > written.size() && k.find(written) != std::string_view::npos) names.push_back(k);
    if (names.empty() || names.size() > 3) return "";
    std::string these;  // 'a', 'b' or 'c'
    for (std::size_t i = 0; i < names.size(); ++i)
        these = i == 0 ? quoted(names[i]) : i + 1 == names.size() ? fill(tr("%s or %s"), {these, quoted(names[i])}) : these + ", " + quoted(names[i]);
    return fill(tr(" (did you mean %s?)"), {these});
}

std::string closest(std::string_view written, std::initializer_list<std::string_view> known) {
    return closest(written, std::vector<std::string_view>(known));
}

namespace {
// One line of wrapText, greedy. A break's level: 0 after a comma outside brackets (between
// terms), 1 at another space outside them, 2 inside them; the last break that fits is taken,
// unless one of a lower level fills at least a third as much of the line.
void wrapLine(std::string_view line, float width, const std::function<float(std::string_view)>& measure,
              std::size_t more, std::vector<std::string>& out) {
    const std::size_t indent = std::min(line.find_first_not_of(' '), line.size());
    const std::string lead(indent + more, ' ');
    struct Break {
        std::size_t at, next;  // the piece before ends at `at`, the next starts at `next`
        int level;
    };
    std::vector<Break> breaks;
    int depth = 0;
    for (std::size_t i = indent; i < line.size(); ++i) {
        const char c = line[i];
        if (c == '(' || c == '[' || c == '{') {
            ++depth;
        } else if ((c == ')' || c == ']' || c == '}') && depth > 0) {
            --depth;
        } else if (c == ' ') {
            std::size_t j = i;
            while (j < line.size() && line[j] == ' ') ++j;
            if (j < line.size()) breaks.push_back({i, j, depth > 0 ? 2 : i > 0 && line[i - 1] == ',' ? 0 : 1});
            i = j - 1;
        }
    }
    std::size_t start = 0;
    bool first = true;
    while (true) {
        const std::string prefix = first ? std::string() : lead;
        const auto fits = [&](std::size_t end) {
            return measure(prefix + std::string(line.substr(start, end - start))) <= width;
        };
        if (fits(line.size())) break;
        const Break* last[3] = {nullptr, nullptr, nullptr};  // the last that fits, of each level
        for (const Break& b : breaks) {
            if (b.at <= start) continue;
            if (!fits(b.at)) break;  // nor does any after it
            last[b.level] = &b;
        }
        const Break* chosen = nullptr;
        for (const Break* b : last)
            if (b && (!chosen || b->at > chosen->at)) chosen = b;
        for (int level = 1; level >= 0; --level)
            if (last[level] && chosen && 3 * (last[level]->at - start) >= chosen->at - start) chosen = last[level];
        if (!chosen)  // nothing fits: the first piece whole
            for (const Break& b : breaks)
                if (b.at > start) {
                    chosen = &b;
                    break;
                }
        if (!chosen) break;
        out.push_back(prefix + std::string(line.substr(start, chosen->at - start)));
        start = chosen->next;
        first = false;
    }
    out.push_back((first ? std::string() : lead) + std::string(line.substr(start)));
}
}  // namespace

std::vector<std::string> wrapText(std::string_view text, float width,
                                  const std::function<float(std::string_view)>& measure, std::size_t more) {
    std::vector<std::string> lines;
    if (text.empty()) return lines;
    std::size_t from = 0;
    while (from <= text.size()) {
        std::size_t end = text.find('\n', from);
        if (end == std::string_view::npos) end = text.size();
        wrapLine(text.substr(from, end - from), width, measure, more, lines);
        from = end + 1;
    }
    if (!text.empty() && text.back() == '\n') lines.pop_back();
    return lines;
}

}  // namespace lightlab::core
