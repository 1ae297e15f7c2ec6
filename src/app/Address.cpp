#include "app/Address.h"

#include "app/Options.h"
#include "core/Parameters.h"
#include "io/PatternFile.h"

#include <cctype>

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
// one-line UsageError.
core::SceneState parsed(const std::vector<QueryItem>& items) {
    std::vector<std::string> args{"lightlab", "render"};
    for (const QueryItem& item : items)
        for (std::string& a : queryArguments(item)) args.push_back(std::move(a));
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    const auto line = parseCommandLine(int(argv.size()), argv.data());
    if (!line) throw UsageError("--help and --version are the command line's, not the address's");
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

LoadedQuery loadQuery(std::string_view query) {
    LoadedQuery out;
    std::vector<QueryItem> refused;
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
    for (const QueryItem& item : parseQuery(query)) {
        std::string message = tryItem(item);
        if (!message.empty()) refused.push_back(item), messages.push_back(std::move(message));
    }
    for (std::size_t i = 0; i < refused.size(); ++i) {  // one that needed a later one (a position)
        std::string message = tryItem(refused[i]);
        if (!message.empty()) out.errors.emplace_back(refused[i].name, std::move(messages[i]));
    }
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
