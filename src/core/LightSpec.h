#pragma once
// A light's fields in one table, as a scene file's [[light]] table, --light's KEY:VALUE spec and
// the web page's address write them: each field's name, type, range, help and the kinds of light
// that use it, with the rules that bind them (the fields a kind needs, those it ignores).
#include "core/ParameterTypes.h"
#include "core/SceneState.h"

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::core {

// The fields of a [[light]] table in a scene file.
struct LightField {
    std::string_view name;        // "position"
    ParameterType type;           // Choice (type), Number, Triple or Pair
    double lo = 0.0, hi = 0.0;
    double sliderLo = 0.0, sliderHi = 0.0;  // the panel's slider where narrower (Parameter's); 0, 0: [lo, hi]
    std::span<const std::string_view> choices = {};
    std::string_view help = {};
    bool nonZero = false, ordered = false, upperOpen = false;
    unsigned kinds = 7;           // the kinds that use it: bit 0 directional, 1 point, 2 spot
    void (*set)(LightSource&, const ParameterValue&) = nullptr;
    ParameterValue (*get)(const LightSource&) = nullptr;
};
std::span<const LightField> lightFields();
const LightField* findLightField(std::string_view name);
// The same checks as for a parameter, for a light's field.
void checkLightField(const LightField& f, ParameterValue& value);
// What a field allows, "must be ..."; with `arrays`, in a scene file's words.
std::string allowedText(const LightField& f, bool arrays = false);
std::string_view lightKindName(LightKind kind);
// What is wrong with a light's fields: one missing that its kind needs, one its kind ignores, a
// value its field does not allow (the caller says what was written), or the light as a whole
// (`field` null). `kind` is the light's kind as far as it was read, for the caller's words.
struct LightError : ParameterError {
    enum class Problem { Missing, Unused, Value, Light };
    LightError(Problem problem, const LightField* field, LightKind kind, const std::string& what)
        : ParameterError(what), problem(problem), field(field), kind(kind) {}
    Problem problem;
    const LightField* field;
    LightKind kind;
};
// The value given for a field, of its shape (unchecked: a wrong shape as an empty text), or
// nothing where the field is not given.
using LightValues = std::function<std::optional<ParameterValue>(const LightField&)>;
// A light from its fields, the rules of every source of lights (a scene file's [[light]] table,
// --light and the address): the type first (it decides which fields mean something), light
// `index`'s ambient 0.5 for light 0, else 0, the fields a kind needs and those it ignores, each
// value's check, then the light as a whole. Throws LightError.
LightSource buildLight(const LightValues& given, int index);
// A light written as KEY:VALUE pairs joined by ';', with the keys of the [[light]] tables
// ("type:spot;position:0,4,0;direction:0,-1,0;angles:15,25"): --light and the web page's
// address. The same defaults and checks as a scene file's table (light `index`'s ambient is 0.5
// for light 0, else 0); throws ParameterError.
LightSource parseLightSpec(const std::string& spec, int index);
// Every --light in order, light i from specs[i], with the command line's words for a bad one:
// "--light 1: 'position' is missing: ..., got 'type:point'". Throws ParameterError.
std::vector<LightSource> parseLightSpecs(const std::vector<std::string>& specs);
// Every key the light's kind uses, as parseLightSpec reads it back to the same light.
std::string formatLightSpec(const LightSource& light);
std::optional<LightKind> parseLightKind(std::string_view name);

}  // namespace lightlab::core
