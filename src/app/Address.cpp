#include "app/Address.h"

#include "core/Texture.h"

#include "app/CommandTable.h"
#include "app/Interpret.h"
#include "app/Options.h"
#include "core/LightModel.h"
#include "core/Parameters.h"
#include "io/PatternFile.h"
#include "core/LightSpec.h"
#include "core/Translate.h"

#include <algorithm>
#include <cctype>
#include <map>

namespace lightlab::app {
namespace {

int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::string percentDecoded(std::string_view text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '+') {
            out += ' ';
        } else if (text[i] == '%' && i + 2 < text.size() + 0 && hexDigit(text[i + 1]) >= 0 && hexDigit(text[i + 2]) >= 0) {
            out += char(hexDigit(text[i + 1]) * 16 + hexDigit(text[i + 2]));
            i += 2;
        } else {
            out += text[i];
        }
    }
    return out;
}

// The command line of these items, parsed as `lightlab render` parses it: the state, or the
// one-line UsageError, in the language of the messages now, which it leaves as it was (an item
// lang=... would change it).
core::SceneState parsed(const std::vector<QueryItem>& items) {
    const std::string language = core::language();
    const struct Restore {
        const std::string& language;
        ~Restore() { core::setLanguage(language); }
    } restore{language};
    std::vector<std::string> args{"lightlab", "render"};
    for (const QueryItem& item : items)
        for (std::string& a : queryArguments(item)) args.push_back(std::move(a));
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    const auto line = parseCommandLine(int(argv.size()), argv.data());
    if (!line) throw UsageError(core::tr("--help and --version are the command line's, not the address's"));
    return line->state;
}

}  // namespace

std::vector<QueryItem> parseQuery(std::string_view query) {
    if (!query.empty() && query.front() == '?') query.remove_prefix(1);
    std::vector<QueryItem> items;
    while (!query.empty()) {
        const std::size_t amp = query.find('&');
        const std::string_view part = query.substr(0, amp);
        query = amp == std::string_view::npos ? std::string_view() : query.substr(amp + 1);
        if (part.empty()) continue;
        const std::size_t eq = part.find('=');
        items.push_back({percentDecoded(part.substr(0, eq)),
                         eq == std::string_view::npos ? std::string() : percentDecoded(part.substr(eq + 1))});
    }
    return items;
}

std::vector<std::string> queryArguments(const QueryItem& item) {
    const core::Parameter* p = core::findParameter(item.name);
    if (p && p->type == core::ParameterType::Flag) {
        // NAME=1 and NAME=0 as the address writes them; true and false as the command line does.
        const std::string value = item.value == "1" ? "true" : item.value == "0" ? "false" : item.value;
        return {"--" + item.name + "=" + value};
    }
    return {"--" + item.name, item.value};
}

namespace {

// Why an item that is no parameter of a picture is refused, or nothing for a parameter. The
// command line's own message for an unknown name (its "did you mean"), from a parse of that item
// alone: at most a few such parses, so that an address of a million unknown items stays quick.
std::string notAParameter(const QueryItem& item, std::size_t& unknownParsed) {
    if (item.name == "light" || core::findParameter(item.name)) return "";
    if (isCommandOption(item.name))
        return core::fill(core::tr("%s is an option of the command line, not a parameter of the picture: an address holds the "
                                   "scene's parameters (stage, rotate-x, light, ...)"),
                          {core::quoted(item.name)});
    if (unknownParsed++ < 8) {
        try {
            parsed({item});
        } catch (const UsageError& e) {
            return e.what();
        }
    }
    return core::fill(core::tr("unknown parameter %s: an address holds the scene's parameters (lightlab render --help)"),
                      {core::quoted(item.name)});
}

}  // namespace

LoadedQuery loadQuery(std::string_view query) {
    LoadedQuery out;
    // The items to try: a parameter once, its last item (the last of a repeated one counts, as on
    // the command line), the lights each in turn. So each parse below reads a bounded number of
    // items, and the whole address is read in time linear in its length.
    std::vector<QueryItem> items;
    std::vector<std::size_t> places;        // each item's place in the address, for the errors' order
    std::map<std::string, std::size_t> at;  // a parameter's place in items
    std::vector<std::pair<std::size_t, std::pair<std::string, std::string>>> errors;
    std::size_t unknownParsed = 0, lights = 0, place = 0;
    for (QueryItem& item : parseQuery(query)) {
        ++place;
        std::string why = notAParameter(item, unknownParsed);
        const core::Parameter* p = core::findParameter(item.name);
        if (why.empty() && p && p->type == core::ParameterType::Flag && item.value != "1" && item.value != "0")
            why = core::fill(core::tr("%s takes 1 or 0 in an address (%s=1)%s"), {item.name, item.name, got(item.value)});
        if (why.empty() && item.name == "light" && ++lights > std::size_t(core::MAX_LIGHTS))
            why = core::fill(core::tr("--light is given %s times: a scene has at most %s lights"),
                             {std::to_string(lights), std::to_string(core::MAX_LIGHTS)});
        if (!why.empty()) {
            errors.push_back({place, {item.name, std::move(why)}});
        } else if (item.name == "light" || !at.count(item.name)) {
            at[item.name] = items.size();
            items.push_back(std::move(item));
            places.push_back(place);
        } else {
            items[at[item.name]].value = std::move(item.value);
            places[at[item.name]] = place;
        }
    }
    std::vector<std::size_t> refused;  // in items
    std::vector<std::string> messages;
    auto tryItem = [&](const QueryItem& item) {
        std::vector<QueryItem> with = out.accepted;
        with.push_back(item);
        try {
            out.state = parsed(with);
            out.accepted = std::move(with);
            return std::string();
        } catch (const UsageError& e) {
            return std::string(e.what());
        }
    };
    out.state = parsed({});
    for (std::size_t i = 0; i < items.size(); ++i) {
        std::string message = tryItem(items[i]);
        if (!message.empty()) refused.push_back(i), messages.push_back(std::move(message));
    }
    for (std::size_t i = 0; i < refused.size(); ++i) {  // one that needed a later one (a position)
        const QueryItem& item = items[refused[i]];
        if (!tryItem(item).empty()) errors.push_back({places[refused[i]], {item.name, std::move(messages[i])}});
    }
    std::stable_sort(errors.begin(), errors.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& [where, error] : errors) out.errors.push_back(std::move(error));
    return out;
}

std::string percentEncoded(std::string_view text) {
    static constexpr char HEX[] = "0123456789ABCDEF";
    std::string out;
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (std::isalnum(u) || std::string_view("-_.,:;~/").find(c) != std::string_view::npos) {
            out += c;
        } else {
            out += '%';
            out += HEX[u >> 4];
            out += HEX[u & 15];
        }
    }
    return out;
}

std::string writeQuery(const core::SceneState& s) {
    // The stage's own state: what the address need not say.
    const core::SceneState stage = parsed({{"stage", std::string(core::stageName(s.stage))}});
    std::string out = "stage=" + std::string(core::stageName(s.stage));
    const auto add = [&](std::string_view name, const std::string& value) {
        out.append("&").append(name).append("=").append(percentEncoded(value));
    };
    for (const auto& [parameter, value] : core::writtenParameters(s)) {
        const core::Parameter& p = *parameter;
        if (p.name == "stage" || p.name == "width" || p.name == "height") continue;  // first and last
        if (p.type == core::ParameterType::Path && !s.patternFile.empty()) {
            add(p.name, s.patternFile);
            continue;
        }
        // An image of one's own (a file, not a built-in one) stays in the page: a link cannot carry it.
        if (const auto* file = std::get_if<std::string>(&value); p.file && file && core::isTextureFile(*file)) continue;
        const std::string text = core::formatParameter(p, value);
        const auto own = p.get(stage);
        if (own && core::formatParameter(p, *own) == text) continue;
        if (p.type == core::ParameterType::Flag) add(p.name, std::get<bool>(value) ? "1" : "0");
        else add(p.name, text);
    }
    if (s.lights != stage.lights) {
        // Light 0's own parameters (ambient=0.8, light-pos=...) where they make the lights;
        // otherwise every light, as light=SPEC.
        std::vector<QueryItem> own{{"stage", std::string(core::stageName(s.stage))}};
        for (const core::Parameter& p : core::parameters()) {
            if (!p.lightZero) continue;
            const auto value = p.get(s), was = p.get(stage);
            if (value && (!was || core::formatParameter(p, *was) != core::formatParameter(p, *value)))
                own.push_back({std::string(p.name), core::formatParameter(p, *value)});
        }
        bool same = false;
        try {
            same = parsed(own).lights == s.lights;
        } catch (const UsageError&) {
        }
        if (same) {
            for (std::size_t i = 1; i < own.size(); ++i) add(own[i].name, own[i].value);
        } else {
            for (const core::LightSource& light : s.lights) add("light", core::formatLightSpec(light));
        }
    }
    add("width", std::to_string(s.width));
    add("height", std::to_string(s.height));
    return out;
}

}  // namespace lightlab::app
