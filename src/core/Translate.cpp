#include "core/Translate.h"

#include "core/EmbeddedCatalogues.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <stdexcept>

namespace lightlab::core {
namespace {

// One catalogue: msgctxt "\x04" msgid (msgid alone without a context) to its forms.
using Catalogue = std::map<std::string, std::vector<std::string>, std::less<>>;

std::string key(std::string_view context, std::string_view message) {
    std::string k(context);
    if (!context.empty()) k.push_back('\x04');
    return k.append(message);
}

// A .po file's quoted string, its C escapes undone.
std::string unquote(std::string_view line) {
    const std::size_t open = line.find('"'), close = line.rfind('"');
    if (open == std::string_view::npos || close <= open) throw std::logic_error("a catalogue's line without its quotes");
    std::string out;
    for (std::size_t i = open + 1; i < close; ++i) {
        if (line[i] != '\\' || i + 1 >= close) {
            out.push_back(line[i]);
            continue;
        }
        switch (const char c = line[++i]) {
            case 'n': out.push_back('\n'); break;
            case 't': out.push_back('\t'); break;
            case 'r': out.push_back('\r'); break;
            default: out.push_back(c);  // \" and \\ (and what else a translator escapes)
        }
    }
    return out;
}

// The translated messages of a .po file, as msgfmt compiles them: neither fuzzy, obsolete or
// untranslated ones nor the header.
Catalogue parsePo(std::string_view po) {
    Catalogue out;
    std::string context, id, *field = nullptr;
    std::vector<std::string> forms;
    bool fuzzy = false, hasContext = false;
    const auto finish = [&] {
        const bool translated = !forms.empty() && std::all_of(forms.begin(), forms.end(), [](const std::string& f) { return !f.empty(); });
        if (translated && !fuzzy && !id.empty()) out[key(hasContext ? context : "", id)] = forms;
        context.clear(), id.clear(), forms.clear(), field = nullptr, fuzzy = hasContext = false;
    };
    std::size_t start = 0;
    while (start <= po.size()) {
        std::size_t end = po.find('\n', start);
        if (end == std::string_view::npos) end = po.size();
        std::string_view line = po.substr(start, end - start);
        start = end + 1;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line.empty()) {
            finish();
        } else if (line.starts_with("#,")) {
            fuzzy = fuzzy || line.find("fuzzy") != std::string_view::npos;
        } else if (line.starts_with("#")) {
            if (line.starts_with("#~")) fuzzy = true;  // obsolete
        } else if (line.starts_with("msgctxt")) {
            if (!id.empty() || !forms.empty()) finish();
            context = unquote(line), field = &context, hasContext = true;
        } else if (line.starts_with("msgid_plural")) {
            field = nullptr;  // the English plural is the source's own
        } else if (line.starts_with("msgid")) {
            if (!forms.empty()) finish();
            id = unquote(line), field = &id;
        } else if (line.starts_with("msgstr")) {
            forms.push_back(unquote(line.substr(line.find(' '))));
            field = &forms.back();
        } else if (line.starts_with("\"")) {
            if (field) field->append(unquote(line));
        }
    }
    finish();
    return out;
}

struct Languages {
    std::vector<std::string> codes{"en"};
    std::map<std::string, Catalogue, std::less<>> catalogues;
    Languages() {
        for (std::string_view name : embeddedCatalogueNames()) {
            std::string code(name.substr(0, name.find('.')));
            catalogues.emplace(code, parsePo(embeddedCatalogue(name)));
            codes.push_back(std::move(code));
        }
        std::sort(codes.begin() + 1, codes.end());
    }
};
const Languages& all() {
    static const Languages l;
    return l;
}

std::string current = "en";
const Catalogue* currentCatalogue = nullptr;

// "pl" of "pl_PL.UTF-8", "pl@euro", "pl-PL" (a browser's) or "PL".
std::string languageOf(std::string_view locale) {
    std::string code(locale.substr(0, locale.find_first_of("_.@-")));
    for (char& c : code)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return code;
}

bool speaks(std::string_view code) {
    const auto& codes = all().codes;
    return std::find(codes.begin(), codes.end(), code) != codes.end();
}

}  // namespace

const std::vector<std::string>& languages() { return all().codes; }

bool setLanguage(std::string_view code) {
    const std::string language = languageOf(code);
    if (!speaks(language)) return false;
    current = language;
    const auto found = all().catalogues.find(language);
    currentCatalogue = found == all().catalogues.end() ? nullptr : &found->second;
    return true;
}

const std::string& language() { return current; }

std::string languageFromEnvironment(const std::function<const char*(const char*)>& variable) {
    const auto get = [&](const char* name) -> std::string_view {
        const char* value = variable ? variable(name) : std::getenv(name);
        return value ? value : "";
    };
    std::string_view locale = get("LC_ALL");
    if (locale.empty()) locale = get("LC_MESSAGES");
    if (locale.empty()) locale = get("LANG");
    if (locale.empty() || locale == "C" || locale == "POSIX" || locale.starts_with("C.")) return "en";
    std::string_view list = get("LANGUAGE");
    while (!list.empty()) {
        const std::size_t colon = list.find(':');
        const std::string code = languageOf(list.substr(0, colon));
        if (speaks(code)) return code;
        list = colon == std::string_view::npos ? std::string_view() : list.substr(colon + 1);
    }
    const std::string code = languageOf(locale);
    return speaks(code) ? code : "en";
}

std::string trc(std::string_view context, std::string_view message) {
    if (!currentCatalogue) return std::string(message);
    const auto found = currentCatalogue->find(key(context, message));
    return found == currentCatalogue->end() ? std::string(message) : found->second.front();
}

std::string tr(std::string_view message) { return trc("", message); }

int pluralForm(std::string_view language, long long n) {
    if (n < 0) n = -n;
    if (language == "pl") return n == 1 ? 0 : n % 10 >= 2 && n % 10 <= 4 && (n % 100 < 10 || n % 100 >= 20) ? 1 : 2;
    return n == 1 ? 0 : 1;
}

std::string trn(std::string_view singular, std::string_view plural, long long n) {
    std::string_view form = n == 1 ? singular : plural;
    if (currentCatalogue) {
        const auto found = currentCatalogue->find(key("", singular));
        const std::size_t index = std::size_t(pluralForm(current, n));
        if (found != currentCatalogue->end() && index < found->second.size()) form = found->second[index];
    }
    std::string out;
    for (std::size_t i = 0; i < form.size(); ++i) {
        if (form.compare(i, 2, "%d") == 0) {
            out.append(std::to_string(n));
            ++i;
        } else {
            out.push_back(form[i]);
        }
    }
    return out;
}

std::string fill(std::string_view format, std::initializer_list<std::string_view> args) {
    std::string out;
    std::size_t next = 0;
    for (std::size_t i = 0; i < format.size(); ++i) {
        if (format[i] != '%' || i + 1 >= format.size()) {
            out.push_back(format[i]);
            continue;
        }
        if (format[i + 1] == '%') {
            out.push_back('%');
            ++i;
            continue;
        }
        std::size_t index = next, j = i + 1, number = 0, k = j;
        while (k < format.size() && format[k] >= '0' && format[k] <= '9') number = number * 10 + std::size_t(format[k++] - '0');
        if (k > j && k < format.size() && format[k] == '$' && number > 0) index = number - 1, j = k + 1;
        if (j < format.size() && format[j] == 's' && index < args.size()) {
            out.append(args.begin()[index]);
            next = index + 1;
            i = j;
        } else {
            out.push_back('%');
        }
    }
    return out;
}

}  // namespace lightlab::core
