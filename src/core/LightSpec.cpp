#include "core/LightSpec.h"

#include "core/LightModel.h"
#include "core/NumberText.h"
#include "core/Text.h"
#include "core/Translate.h"
#include "core/ValueCheck.h"

#include <algorithm>
#include <array>
#include <limits>
#include <type_traits>
#include <variant>

namespace lightlab::core {
namespace {

using namespace values;
constexpr std::array<std::string_view, 3> LIGHT_KIND_CHOICES = {"directional", "point", "spot"};

const LightField LIGHT_FIELDS[] = {
    {.name = "type", .type = T::Choice, .choices = LIGHT_KIND_CHOICES, .help = N_("directional, point or spot"),
     .set = [](LightSource& l, const Value& v) { l.kind = LightKind(indexOf(LIGHT_KIND_CHOICES, v)); },
     .get = [](const LightSource& l) -> Value { return std::string(lightKindName(l.kind)); }},
    {.name = "color", .type = T::Triple, .lo = 0, .hi = LIGHT_COLOR_REACH, .help = N_("C_i, each 0..1, or above (default 1, 1, 1)"),
     .set = [](LightSource& l, const Value& v) { l.color = vec(v); },
     .get = [](const LightSource& l) { return of(l.color); }},
    {.name = "ambient", .type = T::Number, .lo = -AMBIENT_REACH, .hi = AMBIENT_REACH, .sliderLo = 0, .sliderHi = 1,
     .help = N_("A_i, 0..1, or beyond (default 0.5 for the first light, 0 for the others)"),
     .set = [](LightSource& l, const Value& v) { l.ambient = float(number(v)); },
     .get = [](const LightSource& l) -> Value { return double(l.ambient); }},
    {.name = "position", .type = T::Triple, .lo = -1000, .hi = 1000, .help = N_("P_i (point and spot, required)"),
     .kinds = 6, .set = [](LightSource& l, const Value& v) { l.position = vec(v); },
     .get = [](const LightSource& l) { return of(l.position); }},
    {.name = "direction", .type = T::Triple, .lo = -INF, .hi = INF,
     .help = N_("directional: where the light travels (required); spot: its axis (required)"), .nonZero = true,
     .kinds = 5, .set = [](LightSource& l, const Value& v) { l.direction = unit(v); },
     .get = [](const LightSource& l) { return of(l.direction); }},
    {.name = "attenuation", .type = T::Triple, .lo = 0, .hi = 1000, .help = N_("k_c, k_l, k_q (default 1, 0, 0)"),
     .nonZero = true, .kinds = 6, .set = [](LightSource& l, const Value& v) { l.attenuation = vec(v); },
     .get = [](const LightSource& l) { return of(l.attenuation); }},
    {.name = "angles", .type = T::Pair, .lo = 0, .hi = 90, .help = N_("inner and outer half-angles in degrees (default 20, 30)"),
     .ordered = true, .upperOpen = true, .kinds = 4,
     .set =
         [](LightSource& l, const Value& v) {
             l.innerDegrees = float(numbers(v)[0]);
             l.outerDegrees = float(numbers(v)[1]);
         },
     .get = [](const LightSource& l) -> Value { return std::vector<double>{l.innerDegrees, l.outerDegrees}; }},
};

}  // namespace

std::string allowedText(const LightField& f, bool arrays) {
    return allowed(f.type, {}, {}, f.lo, f.hi, f.choices, f.nonZero, f.ordered, f.upperOpen, arrays);
}

void checkLightField(const LightField& f, ParameterValue& value) {
    check(f.type, f.lo, f.hi, f.choices, f.nonZero, f.ordered, f.upperOpen, true, value, allowedText(f));
}

LightSource parseLightSpec(const std::string& spec, int index) {
    std::vector<std::pair<const LightField*, std::string>> given;
    std::string names;
    std::vector<std::string_view> known;
    for (const LightField& f : lightFields()) {
        names.append(names.empty() ? "" : ", ").append(f.name);
        known.push_back(f.name);
    }
    std::size_t start = 0;
    while (start <= spec.size()) {
        const std::size_t end = std::min(spec.find(';', start), spec.size());
        const std::string part = spec.substr(start, end - start);
        start = end + 1;
        if (part.empty()) continue;
        const std::size_t colon = part.find(':');
        const std::string key = part.substr(0, colon);
        const LightField* f = findLightField(key);
        if (!f) {
            const std::string guess = closest(key, known);
            throw ParameterError(fill(tr("unknown key %s%s, expected KEY:VALUE pairs joined by ';' with the keys %s"),
                                      {quoted(key), guess.empty() ? "" : fill(tr(" (did you mean %s?)"), {guess}), names}));
        }
        if (colon == std::string::npos) throw ParameterError(fill(tr("%s has no value: write %s:VALUE"), {quoted(key), key}));
        for (const auto& g : given)
            if (g.first == f) throw ParameterError(fill(tr("%s is given twice"), {quoted(key)}));
        given.emplace_back(f, part.substr(colon + 1));
    }
    const auto find = [&](const LightField& f) -> const std::string* {
        for (const auto& g : given)
            if (g.first == &f) return &g.second;
        return nullptr;
    };
    try {
        return buildLight([&](const LightField& f) -> std::optional<Value> {
            const std::string* text = find(f);
            return text ? std::optional<Value>(parseText(f.type, *text)) : std::nullopt;
        }, index);
    } catch (const LightError& e) {
        if (e.problem != LightError::Problem::Value) throw ParameterError(e.what());
        const std::string& text = *find(*e.field);
        const Value value = parseText(e.field->type, text);
        const auto* parts = e.field->name == "color" ? std::get_if<std::vector<double>>(&value) : nullptr;
        throw ParameterError(std::string(e.what()) + values::got(quoted(text)) +
                             (parts ? colourHint(*parts) : std::string()));
    }
}

std::vector<LightSource> parseLightSpecs(const std::vector<std::string>& specs) {
    std::vector<LightSource> lights;
    for (const std::string& spec : specs) {
        try {
            lights.push_back(parseLightSpec(spec, int(lights.size())));
        } catch (const ParameterError& e) {
            const std::string what = e.what();  // where it names the value, not the whole SPEC again
            const bool named = what.find(values::got("")) != std::string::npos;
            throw ParameterError("--light " + std::to_string(lights.size()) + ": " + what +
                                 (named ? std::string() : values::got(quoted(spec))));
        }
    }
    return lights;
}

LightSource buildLight(const LightValues& given, int index) {
    using P = LightError::Problem;
    const LightField& type = LIGHT_FIELDS[0];
    if (!given(type))
        throw LightError(P::Missing, &type, LightKind::Directional,
                         tr("'type' is missing: it must be one of directional, point, spot"));
    LightSource light;
    light.ambient = index == 0 ? 0.5f : 0.0f;  // light 0's ambient is the sheet's A_l
    for (const LightField& f : LIGHT_FIELDS) {  // the type first: it decides which fields mean something
        std::optional<Value> value = given(f);
        const std::string name = quoted(f.name), kindName(lightKindName(light.kind));
        if (!value) {
            const bool required = (f.name == "position" && light.kind != LightKind::Directional) ||
                                  (f.name == "direction" && light.kind != LightKind::Point);
            if (required)
                throw LightError(P::Missing, &f, light.kind,
                                 fill(tr("%s is missing: a %s light needs it (%s)"), {name, kindName, tr(f.help)}));
            continue;
        }
        if (!(f.kinds & (1u << unsigned(light.kind))))
            throw LightError(P::Unused, &f, light.kind,
                             fill(tr("%s means nothing to a %s light (%s)"), {name, kindName, tr(f.help)}));
        try {
            checkLightField(f, *value);
        } catch (const ParameterError&) {
            throw LightError(P::Value, &f, light.kind, name + " " + allowedText(f));
        }
        f.set(light, *value);
    }
    if (auto problem = validateLight(light)) throw LightError(P::Light, nullptr, light.kind, *problem);
    return light;
}

std::string formatLightSpec(const LightSource& light) {
    std::string out;
    const unsigned bit = 1u << unsigned(light.kind);
    for (const LightField& f : lightFields()) {
        if (!(f.kinds & bit)) continue;
        const ParameterValue value = f.get(light);
        std::string text = std::visit(
            [](const auto& v) -> std::string {
                using V = std::decay_t<decltype(v)>;
                if constexpr (std::is_same_v<V, double>) return shortestNumber(v);
                else if constexpr (std::is_same_v<V, std::string>) return v;
                else if constexpr (std::is_same_v<V, std::vector<double>>) {
                    std::string t;
                    for (double x : v) t.append(t.empty() ? "" : ",").append(shortestNumber(x));
                    return t;
                } else {
                    return "";
                }
            },
            value);
        out.append(out.empty() ? "" : ";").append(f.name).append(":").append(text);
    }
    return out;
}

std::span<const LightField> lightFields() { return LIGHT_FIELDS; }

const LightField* findLightField(std::string_view name) {
    for (const LightField& f : LIGHT_FIELDS)
        if (f.name == name) return &f;
    return nullptr;
}

std::string_view lightKindName(LightKind kind) { return LIGHT_KIND_CHOICES[std::size_t(kind)]; }

std::optional<LightKind> parseLightKind(std::string_view name) {
    for (std::size_t i = 0; i < LIGHT_KIND_CHOICES.size(); ++i)
        if (LIGHT_KIND_CHOICES[i] == name) return LightKind(i);
    return std::nullopt;
}

}  // namespace lightlab::core
