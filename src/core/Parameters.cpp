#include "core/Parameters.h"

#include "core/EggPresets.h"
#include "core/Revolution.h"
#include "core/Shapes.h"
#include "core/Species.h"
#include "core/Text.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <glm/geometric.hpp>
#include <limits>
#include <sstream>

namespace lightlab::core {
namespace {

using T = ParameterType;
using Value = ParameterValue;
constexpr double INF = std::numeric_limits<double>::infinity();

constexpr std::array<std::string_view, 2> SPECULAR_MODEL_CHOICES = {"phong", "blinn-phong"};
constexpr std::array<std::string_view, 2> SHADING_CHOICES = {"fragment", "vertex"};
constexpr std::array<std::string_view, 2> ORNAMENT_EDGES_CHOICES = {"smooth", "sharp"};
constexpr std::array<std::string_view, 3> TERM_CHOICES = {"ambient", "diffuse", "specular"};
constexpr std::array<std::string_view, 3> LIGHT_KIND_CHOICES = {"directional", "point", "spot"};
constexpr std::array<std::string_view, 10> EGG_PRESET_CHOICES = {"hen",           "guillemot",    "ostrich", "mallard",
                                                                  "pigeon",        "blackbird",    "house-sparrow",
                                                                  "king-penguin",  "ural-owl",     "pear"};

double number(const Value& v) { return std::get<double>(v); }
const std::string& text(const Value& v) { return std::get<std::string>(v); }
const std::vector<double>& numbers(const Value& v) { return std::get<std::vector<double>>(v); }
glm::vec3 vec(const Value& v) { return {float(numbers(v)[0]), float(numbers(v)[1]), float(numbers(v)[2])}; }
Value of(glm::vec3 v) { return std::vector<double>{v.x, v.y, v.z}; }

// A direction normalised in double: a tiny but non-zero vector would underflow when squared in float.
// One that is unit length already, as far as a float can be, is kept as it is, so that a direction
// written out and read back is the same float vector.
glm::vec3 unit(const Value& v) {
    const glm::dvec3 d(numbers(v)[0], numbers(v)[1], numbers(v)[2]);
    if (std::abs(glm::length(d) - 1.0) < 1e-6) return glm::vec3(d);
    const glm::dvec3 scaled = d / std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    return glm::vec3(scaled / glm::length(scaled));
}

template <std::size_t N>
std::size_t indexOf(const std::array<std::string_view, N>& names, const Value& v) {
    return std::size_t(std::find(names.begin(), names.end(), text(v)) - names.begin());
}

LightSource& light0(SceneState& s) { return s.lights[0]; }

// The rows. Setters get values already checked against the row's type and range.
const Parameter PARAMETERS[] = {
    {.name = "stage", .type = T::Choice, .valueName = "S", .choices = STAGE_NAMES, .defaultText = "diffuse",
     .help = "the lab's stage: the sheet's four, then specular, point and spot lights, several lights",
     .set = [](SceneState& s, const Value& v) { applyStage(s, *parseStage(text(v))); },
     .get = [](const SceneState& s) -> std::optional<Value> { return std::string(stageName(s.stage)); },
     .mesh = true},
    {.name = "object", .type = T::Choice, .valueName = "O", .choices = OBJECT_NAMES,
     .help = "overrides the stage's object",
     .set = [](SceneState& s, const Value& v) { s.object = *parseObject(text(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.object) return std::nullopt;
         return std::string(objectName(*s.object));
     },
     .mesh = true},
    {.name = "ambient", .type = T::Number, .valueName = "A", .lo = 0, .hi = 1, .defaultText = "0.5",
     .help = "A_l, light 0's ambient light", .title = "ambient",
     .set = [](SceneState& s, const Value& v) { light0(s).ambient = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.lights[0].ambient); }, .lightZero = true},
    {.name = "light-color", .type = T::Triple, .valueName = "R,G,B", .lo = 0, .hi = 1, .defaultText = "1,1,1",
     .help = "C_l, light 0's colour",
     .set = [](SceneState& s, const Value& v) { light0(s).color = vec(v); },
     .get = [](const SceneState& s) -> std::optional<Value> { return of(s.lights[0].color); }, .lightZero = true},
    {.name = "light-dir", .type = T::Triple, .valueName = "X,Y,Z", .lo = -INF, .hi = INF, .defaultText = "0,-1,0",
     .help = "L, the direction light 0 travels (a directional light), normalised", .nonZero = true,
     .set =
         [](SceneState& s, const Value& v) {
             // A spot light's axis is --spot-dir: this is a directional light's direction only.
             if (light0(s).kind == LightKind::Directional) light0(s).direction = unit(v);
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return of(s.lights[0].direction); }, .lightZero = true},
    {.name = "light-pos", .type = T::Triple, .valueName = "X,Y,Z", .lo = -1000, .hi = 1000,
     .help = "makes light 0 a point light at this position (world space)",
     .set =
         [](SceneState& s, const Value& v) {
             if (light0(s).kind == LightKind::Directional) light0(s).kind = LightKind::Point;
             light0(s).position = vec(v);
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return of(s.lights[0].position); }, .lightZero = true},
    {.name = "attenuation", .type = T::Triple, .valueName = "C,L,Q", .lo = 0, .hi = 1000, .defaultText = "1,0,0",
     .help = "light 0's k_c, k_l, k_q: att = 1 / (k_c + k_l d + k_q d^2) (point and spot lights)", .nonZero = true,
     .set =
         [](SceneState& s, const Value& v) {
             // A directional light has none (what it holds would be lost on writing the scene).
             if (light0(s).kind != LightKind::Directional) light0(s).attenuation = vec(v);
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return of(s.lights[0].attenuation); }, .lightZero = true},
    {.name = "spot-dir", .type = T::Triple, .valueName = "X,Y,Z", .lo = -INF, .hi = INF,
     .help = "with --light-pos: makes light 0 a spot light pointing this way", .nonZero = true,
     .set =
         [](SceneState& s, const Value& v) {
             if (light0(s).kind == LightKind::Directional)
                 throw ParameterError("needs a position for light 0 (--light-pos X,Y,Z): a spot light is a point "
                                      "light with an axis");
             light0(s).kind = LightKind::Spot;
             light0(s).direction = unit(v);
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return of(s.lights[0].direction); }, .lightZero = true},
    {.name = "spot-angles", .type = T::Pair, .valueName = "INNER,OUTER", .lo = 0, .hi = 90, .defaultText = "20,30",
     .help = "light 0's spot half-angles in degrees, soft between them", .ordered = true, .upperOpen = true,
     .set =
         [](SceneState& s, const Value& v) {
             if (light0(s).kind != LightKind::Spot) return;  // only a spot light has a cone
             light0(s).innerDegrees = float(numbers(v)[0]);
             light0(s).outerDegrees = float(numbers(v)[1]);
         },
     .get = [](const SceneState& s) -> std::optional<Value> {
         return std::vector<double>{s.lights[0].innerDegrees, s.lights[0].outerDegrees};
     },
     .lightZero = true},
    {.name = "object-color", .type = T::Triple, .valueName = "R,G,B", .lo = 0, .hi = 1, .defaultText = "the stage's",
     .help = "C_m, the material colour (the pisanka's last dye)",
     .set = [](SceneState& s, const Value& v) { s.objectColor = vec(v); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.objectColor) return std::nullopt;
         return of(*s.objectColor);
     },
     .mesh = true},
    {.name = "rotate-x", .type = T::Number, .valueName = "DEG", .lo = -36000, .hi = 36000, .defaultText = "0",
     .help = "rot_x in degrees",
     .set = [](SceneState& s, const Value& v) { s.rotateX = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.rotateX); }},
    {.name = "rotate-y", .type = T::Number, .valueName = "DEG", .lo = -36000, .hi = 36000, .defaultText = "0",
     .help = "rot_y in degrees",
     .set = [](SceneState& s, const Value& v) { s.rotateY = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.rotateY); }},
    {.name = "egg-a", .type = T::Number, .valueName = "A", .lo = 0.001, .hi = 100, .defaultText = "1.3",
     .help = "the ellipsoid's a, half its length along X",
     .set = [](SceneState& s, const Value& v) { s.eggA = number(v); },
     .get = [](const SceneState& s) -> std::optional<Value> { return s.eggA; },
     .mesh = true},
    {.name = "egg-b", .type = T::Number, .valueName = "B", .lo = 0.001, .hi = 100, .defaultText = "0.7",
     .help = "the ellipsoid's b, its largest radius",
     .set = [](SceneState& s, const Value& v) { s.eggB = number(v); },
     .get = [](const SceneState& s) -> std::optional<Value> { return s.eggB; },
     .mesh = true},
    {.name = "egg-length", .type = T::Number, .valueName = "L", .lo = 0.001, .hi = 1000, .defaultText = "2.6",
     .help = "the egg's length along X",
     .set =
         [](SceneState& s, const Value& v) {
             s.egg.length = number(v);
             if (const Species* species = s.egg.species.empty() ? nullptr : findSpecies(s.egg.species))
                 s.egg = speciesEgg(*species, s.egg.length);  // its breadth and widest point at this length
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return s.egg.length; },
     .mesh = true},
    {.name = "egg-preset", .type = T::Choice, .valueName = "NAME", .choices = EGG_PRESET_CHOICES,
     .help = "an egg shape (docs/eggs.md), scaled to the egg's length",
     .set =
         [](SceneState& s, const Value& v) {
             s.egg = scaledEgg(*findEggPreset(text(v)), s.egg.length);
             s.eggPreset = text(v);
         },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (s.eggPreset.empty()) return std::nullopt;
         return s.eggPreset;
     },
     .mesh = true},
    {.name = "egg-species", .type = T::Name, .valueName = "NAME",
     .help = "a bird species' average egg, measured (Stoddard et al. 2017; lightlab eggs lists the 1,400): Baker's "
             "profile of its asymmetry and ellipticity at the egg's length; the paper's or the museum's scientific name, "
             "without case (\"Uria aalge\")",
     .set =
         [](SceneState& s, const Value& v) {
             const Species* species = findSpecies(text(v));
             if (!species) throw ParameterError(quoted(text(v)) + " " + speciesProblem(text(v)));
             s.egg = speciesEgg(*species, s.egg.length);
             s.eggPreset.clear();
         },
     .get = [](const SceneState& s) -> std::optional<Value> {
         const EggPreset* preset = findEggPreset(s.eggPreset);
         if (s.egg.species.empty() || (preset && preset->species == s.egg.species)) return std::nullopt;  // the preset's
         return std::string(s.egg.species);
     },
     .mesh = true},
    {.name = "egg-breadth", .type = T::Number, .valueName = "B", .lo = 0.001, .hi = 1000, .defaultText = "1.9",
     .help = "the egg's largest diameter",
     .set =
         [](SceneState& s, const Value& v) {
             if (s.egg.species.empty()) s.egg.breadth = number(v);  // a species' breadth is the table's
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return s.egg.breadth; },
     .mesh = true},
    {.name = "egg-shift", .type = T::Number, .valueName = "W", .lo = 0, .hi = 1000, .rangeText = "[0, L/2)",
     .defaultText = "0.15",
     .help = "how far the widest point lies towards the blunt end",
     .set =
         [](SceneState& s, const Value& v) {
             if (number(v) >= s.egg.length / 2)
                 throw ParameterError("must be a number in [0, L/2) = [0, " + shortestNumber(s.egg.length / 2, true) +
                                      ")");
             if (s.egg.species.empty()) s.egg.shift = number(v);
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return s.egg.shift; },
     .mesh = true},
    {.name = "egg-d4", .type = T::Number, .valueName = "D", .lo = 0.001, .hi = 1000, .defaultText = "Hugelschaffer's",
     .help = "the diameter at L/4 from the pointed end (universal egg and pisanka)",
     .set =
         [](SceneState& s, const Value& v) {
             if (s.egg.species.empty()) s.egg.d4 = number(v);
         },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.egg.d4) return std::nullopt;
         return *s.egg.d4;
     },
     .mesh = true},
    {.name = "pattern", .type = T::Path, .valueName = "P", .defaultText = "classic",
     .help = "the pisanka's ornament: a preset (classic, bukovina, hutsul, lemko, opole, podlasie, sorbian) or a "
             ".toml file (docs/patterns.md)",
     .title = "pattern",
     .get = [](const SceneState& s) -> std::optional<Value> { return s.patternFile.empty() ? s.patternName : s.patternFile; },
     .mesh = true},
    {.name = "ornament-edges", .type = T::Choice, .valueName = "E", .choices = ORNAMENT_EDGES_CHOICES,
     .defaultText = "smooth",
     .help = "the pisanka's motif edges: smooth (each filtered over its pixels; lines thinner than a pixel fade) or "
             "sharp (every pixel the reference's colour at its centre, for checking)",
     .set = [](SceneState& s, const Value& v) { s.ornamentEdges = OrnamentEdges(indexOf(ORNAMENT_EDGES_CHOICES, v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         return std::string(ORNAMENT_EDGES_CHOICES[std::size_t(s.ornamentEdges)]);
     }},
    {.name = "stacks", .type = T::Integer, .valueName = "N", .lo = MIN_SEGMENTS, .hi = MAX_SEGMENTS,
     .defaultText = "50; eggs 96", .help = "segments along X",
     .set = [](SceneState& s, const Value& v) { s.stacks = int(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.stacks) return std::nullopt;
         return double(*s.stacks);
     },
     .mesh = true},
    {.name = "slices", .type = T::Integer, .valueName = "N", .lo = MIN_SEGMENTS, .hi = MAX_SEGMENTS,
     .defaultText = "10; eggs 96", .help = "segments around X",
     .set = [](SceneState& s, const Value& v) { s.slices = int(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.slices) return std::nullopt;
         return double(*s.slices);
     },
     .mesh = true},
    {.name = "normals", .type = T::Choice, .valueName = "M", .choices = NORMALS_NAMES,
     .defaultText = "flat; eggs smooth", .help = "flat (per quad, eq. 7-12) or smooth (analytic)",
     .set = [](SceneState& s, const Value& v) { s.normals = *parseNormals(text(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.normals) return std::nullopt;
         return std::string(normalsName(*s.normals));
     },
     .mesh = true},
    {.name = "two-sided", .type = T::Flag, .help = "|A_d| as eq. 3 writes it instead of max(0, A_d): n flipped per light",
     .set = [](SceneState& s, const Value& v) { s.twoSided = std::get<bool>(v); },
     .get = [](const SceneState& s) -> std::optional<Value> { return s.twoSided; }},
    {.name = "show-normals", .type = T::Flag, .help = "draws the normals the lighting uses as short orange lines",
     .set = [](SceneState& s, const Value& v) { s.showNormals = std::get<bool>(v); },
     .get = [](const SceneState& s) -> std::optional<Value> { return s.showNormals; }},
    {.name = "no-axes", .type = T::Flag, .help = "do not draw the axes",
     .set = [](SceneState& s, const Value& v) { s.axes = !std::get<bool>(v); },
     .get = [](const SceneState& s) -> std::optional<Value> { return !s.axes; }},
    {.name = "width", .type = T::Integer, .valueName = "W", .lo = MIN_SIZE, .hi = MAX_SIZE, .defaultText = "800",
     .help = "picture or window width in pixels",
     .set = [](SceneState& s, const Value& v) { s.width = int(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.width); }},
    {.name = "height", .type = T::Integer, .valueName = "H", .lo = MIN_SIZE, .hi = MAX_SIZE, .defaultText = "600",
     .help = "picture or window height in pixels",
     .set = [](SceneState& s, const Value& v) { s.height = int(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.height); }},
    {.name = "zoom", .type = T::Number, .valueName = "Z", .lo = MIN_ZOOM, .hi = MAX_ZOOM, .defaultText = "1: 45 degrees",
     .help = "narrows the field of view for close-ups",
     .set = [](SceneState& s, const Value& v) { s.zoom = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.zoom); }},
    {.name = "specular", .type = T::Number, .valueName = "KS", .lo = 0, .hi = 1, .defaultText = "0; the stage's",
     .help = "k_s, the specular strength", .title = "specular",
     .set = [](SceneState& s, const Value& v) { s.specular = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.specular); }},
    {.name = "shininess", .type = T::Number, .valueName = "N", .lo = 1, .hi = 1024, .defaultText = "32",
     .help = "alpha, the specular exponent", .title = "shininess",
     .set = [](SceneState& s, const Value& v) { s.shininess = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.shininess); }},
    {.name = "specular-model", .type = T::Choice, .valueName = "M", .choices = SPECULAR_MODEL_CHOICES,
     .defaultText = "phong", .help = "Phong's reflected vector r or Blinn-Phong's half vector h", .title = "",
     .set = [](SceneState& s, const Value& v) { s.specularModel = SpecularModel(indexOf(SPECULAR_MODEL_CHOICES, v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         return std::string(SPECULAR_MODEL_CHOICES[std::size_t(s.specularModel)]);
     }},
    {.name = "shading", .type = T::Choice, .valueName = "S", .choices = SHADING_CHOICES, .defaultText = "fragment",
     .help = "where the sum is evaluated: per fragment (Phong shading) or per vertex (Gouraud)", .title = "shading",
     .set = [](SceneState& s, const Value& v) { s.shading = Shading(indexOf(SHADING_CHOICES, v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return std::string(SHADING_CHOICES[std::size_t(s.shading)]); }},
    {.name = "eye", .type = T::Triple, .valueName = "X,Y,Z", .lo = -50, .hi = 50, .defaultText = "5,5,5",
     .help = "the camera's position; it looks at the origin", .nonZero = true,
     .set = [](SceneState& s, const Value& v) { s.eye = vec(v); },
     .get = [](const SceneState& s) -> std::optional<Value> { return of(s.eye); }},
    {.name = "gamma", .type = T::Number, .valueName = "G", .lo = 1, .hi = 3, .defaultText = "1: none",
     .help = "C_out = C_f^(1/G); 2.2 approximates a display's sRGB curve", .title = "gamma",
     .set = [](SceneState& s, const Value& v) { s.gamma = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.gamma); }},
    {.name = "mistake", .type = T::Choice, .valueName = "NAME", .choices = MISTAKE_NAMES, .defaultText = "none",
     .help = "draws a student's mistake on purpose, the ones lightlab check names (README: Checking a screenshot)",
     .title = "mistake",
     .set = [](SceneState& s, const Value& v) { s.mistake = Mistake(indexOf(MISTAKE_NAMES, v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (s.mistake == Mistake::None) return std::nullopt;
         return std::string(MISTAKE_NAMES[std::size_t(s.mistake)]);
     },
     .mesh = true},
    {.name = "terms", .type = T::List, .valueName = "LIST", .choices = TERM_CHOICES,
     .defaultText = "ambient,diffuse,specular", .help = "the terms the sum keeps", .title = "terms",
     .set =
         [](SceneState& s, const Value& v) {
             const auto& names = std::get<std::vector<std::string>>(v);
             const auto has = [&](std::string_view n) { return std::find(names.begin(), names.end(), n) != names.end(); };
             s.terms = {has("ambient"), has("diffuse"), has("specular")};
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return termNames(s.terms); }},
    {.name = "background", .type = T::Triple, .valueName = "R,G,B", .lo = 0, .hi = 1, .defaultText = "0,0,0",
     .help = "the background colour (1,1,1 for printed handouts), or transparent: a PNG with alpha, clear where "
             "nothing is drawn",
     .word = "transparent",
     .set = [](SceneState& s, const Value& v) {
         s.transparentBackground = std::holds_alternative<std::string>(v);
         s.background = s.transparentBackground ? glm::vec3(0.0f) : vec(v);
     },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (s.transparentBackground) return std::string("transparent");
         return of(s.background);
     }},
    {.name = "samples", .type = T::Integer, .valueName = "N", .lo = 1, .hi = 8, .rangeText = "{1, 2, 4, 8}",
     .defaultText = "1: the exact pixels", .help = "samples a pixel for smooth silhouettes and edges (multisampling)",
     .set = [](SceneState& s, const Value& v) {
         const int n = int(number(v));
         if (n != 1 && n != 2 && n != 4 && n != 8) throw ParameterError("must be 1, 2, 4 or 8");
         s.samples = n;
     },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.samples); }},
};

const LightField LIGHT_FIELDS[] = {
    {.name = "type", .type = T::Choice, .choices = LIGHT_KIND_CHOICES, .help = "directional, point or spot",
     .set = [](LightSource& l, const Value& v) { l.kind = LightKind(indexOf(LIGHT_KIND_CHOICES, v)); },
     .get = [](const LightSource& l) -> Value { return std::string(lightKindName(l.kind)); }},
    {.name = "color", .type = T::Triple, .lo = 0, .hi = 1, .help = "C_i, each 0..1 (default 1, 1, 1)",
     .set = [](LightSource& l, const Value& v) { l.color = vec(v); },
     .get = [](const LightSource& l) { return of(l.color); }},
    {.name = "ambient", .type = T::Number, .lo = 0, .hi = 1, .help = "A_i, 0..1 (default 0.5 for the first light, 0 for the others)",
     .set = [](LightSource& l, const Value& v) { l.ambient = float(number(v)); },
     .get = [](const LightSource& l) -> Value { return double(l.ambient); }},
    {.name = "position", .type = T::Triple, .lo = -1000, .hi = 1000, .help = "P_i (point and spot, required)",
     .kinds = 6, .set = [](LightSource& l, const Value& v) { l.position = vec(v); },
     .get = [](const LightSource& l) { return of(l.position); }},
    {.name = "direction", .type = T::Triple, .lo = -INF, .hi = INF,
     .help = "directional: where the light travels (required); spot: its axis (required)", .nonZero = true,
     .kinds = 5, .set = [](LightSource& l, const Value& v) { l.direction = unit(v); },
     .get = [](const LightSource& l) { return of(l.direction); }},
    {.name = "attenuation", .type = T::Triple, .lo = 0, .hi = 1000, .help = "k_c, k_l, k_q (default 1, 0, 0)",
     .nonZero = true, .kinds = 6, .set = [](LightSource& l, const Value& v) { l.attenuation = vec(v); },
     .get = [](const LightSource& l) { return of(l.attenuation); }},
    {.name = "angles", .type = T::Pair, .lo = 0, .hi = 90, .help = "inner and outer half-angles in degrees (default 20, 30)",
     .ordered = true, .upperOpen = true, .kinds = 4,
     .set =
         [](LightSource& l, const Value& v) {
             l.innerDegrees = float(numbers(v)[0]);
             l.outerDegrees = float(numbers(v)[1]);
         },
     .get = [](const LightSource& l) -> Value { return std::vector<double>{l.innerDegrees, l.outerDegrees}; }},
};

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
std::string allowed(ParameterType type, std::string_view valueName, std::string_view rangeText, double lo, double hi,
                    std::span<const std::string_view> choices, bool nonZero, bool ordered, bool upperOpen) {
    const bool bounded = std::isfinite(lo);
    const std::string range = !rangeText.empty() ? " in " + std::string(rangeText)
                              : bounded          ? " in " + interval(lo, hi, upperOpen)
                                                 : "";
    const std::string names = valueName.empty() ? "" : std::string(valueName) + ", ";
    switch (type) {
        case T::Number: return "must be a number" + range;
        case T::Integer: return "must be an integer" + range;
        case T::Flag: return "must be true or false";
        case T::Choice:
        case T::Path: return "must be one of " + list(choices);
        case T::Name:
            return "must be the name of a species of the table, at most " + std::to_string(MAX_SPECIES_NAME) +
                   " characters (lightlab eggs lists them)";
        case T::Triple:
            if (valueName == "R,G,B") return "must be R,G,B with each a number" + range;
            return "must be " + names + "three numbers" + range + (nonZero ? (bounded ? ", not all zero" : " not all zero") : "");
        case T::Pair:
            return "must be " + names + "two numbers" + range + (ordered ? ", the first <= the second" : "");
        case T::List: return "must be a comma-separated list of " + list(choices) + " (at least one)";
    }
    return "";
}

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
            if (type == T::Name && text(value).size() > MAX_SPECIES_NAME) fail();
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

}  // namespace

std::span<const Parameter> parameters() { return PARAMETERS; }

std::vector<std::string> termNames(const Terms& terms) {
    std::vector<std::string> names;
    for (auto [on, name] : {std::pair{terms.ambient, TERM_CHOICES[0]}, {terms.diffuse, TERM_CHOICES[1]},
                            {terms.specular, TERM_CHOICES[2]}})
        if (on) names.emplace_back(name);
    return names;
}

const Parameter* findParameter(std::string_view name) {
    for (const Parameter& p : PARAMETERS)
        if (p.name == name) return &p;
    return nullptr;
}

std::optional<double> decimalNumber(std::string_view t) {
    std::size_t i = 0, digits = 0;
    const auto digit = [&](std::size_t k) { return k < t.size() && t[k] >= '0' && t[k] <= '9'; };
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    while (digit(i)) ++i, ++digits;
    if (i < t.size() && t[i] == '.') {
        ++i;
        while (digit(i)) ++i, ++digits;
    }
    if (digits == 0) return std::nullopt;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
        if (!digit(i)) return std::nullopt;
        while (digit(i)) ++i;
    }
    if (i != t.size()) return std::nullopt;
    const double v = std::strtod(std::string(t).c_str(), nullptr);
    if (!std::isfinite(v)) return std::nullopt;
    return v;
}

std::string shortestNumber(double value, bool isDouble) {
    // What std::to_chars(value) writes (the browser's C++ library has no floating-point to_chars):
    // the fewest significant digits that read back as the same number (the nearest such where
    // several do), then fixed or scientific notation, whichever is shorter (fixed where they tie;
    // a whole number in fixed notation with its exact digits, "94443503616", not "94443500000").
    if (!isDouble) value = double(float(value));
    if (!std::isfinite(value)) return std::isnan(value) ? "nan" : value < 0 ? "-inf" : "inf";
    if (value == 0.0) return std::signbit(value) ? "-0" : "0";
    const bool negative = value < 0;
    const double magnitude = std::fabs(value);
    const auto readsBack = [&](const char* text) {
        return isDouble ? std::strtod(text, nullptr) == magnitude : std::strtof(text, nullptr) == float(magnitude);
    };
    char text[64];
    std::uint64_t mantissa = 0;  // the digits, as a whole number of `count` digits
    int count = 0, exponent = 0;  // magnitude ~ mantissa * 10^(exponent - count + 1)
    for (int digits = 1; digits <= (isDouble ? 17 : 9) && count == 0; ++digits) {
        std::snprintf(text, sizeof text, "%.*e", digits - 1, magnitude);
        const int e = std::atoi(std::strchr(text, 'e') + 1);
        std::uint64_t rounded = 0;
        for (const char* c = text; *c != 'e'; ++c)
            if (*c != '.') rounded = rounded * 10 + std::uint64_t(*c - '0');
        // The rounded digits, and the numbers one unit in their last place either side of them
        // (the nearest may not read back where the float's neighbours are unevenly far).
        std::uint64_t top = 1;
        for (int i = 0; i < digits; ++i) top *= 10;
        long double best = 0.0L;
        for (std::uint64_t m : {rounded, rounded - 1, rounded + 1}) {
            int me = e;
            if (m == top) m /= 10, ++me;
            if (m < top / 10) m = top - 1, --me;
            std::snprintf(text, sizeof text, "%llue%d", static_cast<unsigned long long>(m), me - digits + 1);
            if (!readsBack(text)) continue;
            const long double off = std::fabs(std::strtold(text, nullptr) - static_cast<long double>(magnitude));
            if (count == 0 || off < best) mantissa = m, count = digits, exponent = me, best = off;
        }
    }
    std::string digits = std::to_string(mantissa);
    while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
    const int n = int(digits.size());
    std::string scientific = digits.substr(0, 1);
    if (n > 1) scientific.append(".").append(digits, 1);
    const std::string power = std::to_string(std::abs(exponent));
    scientific.append(exponent < 0 ? "e-" : "e+").append(power.size() < 2 ? "0" : "").append(power);
    std::string fixed;
    if (exponent >= n - 1) {
        std::snprintf(text, sizeof text, "%.0f", magnitude);
        fixed = text;
    } else if (exponent >= 0) {
        fixed = digits.substr(0, std::size_t(exponent + 1)) + "." + digits.substr(std::size_t(exponent + 1));
    } else {
        fixed = "0." + std::string(std::size_t(-exponent - 1), '0') + digits;
    }
    return (negative ? "-" : "") + (scientific.size() < fixed.size() ? scientific : fixed);
}

std::string allowedText(const Parameter& p) {
    const std::string text = allowed(p.type, p.valueName, p.rangeText, p.lo, p.hi, p.choices, p.nonZero, p.ordered, p.upperOpen);
    return p.word.empty() ? text : text + ", or " + std::string(p.word);
}

std::string allowedText(const LightField& f) {
    return allowed(f.type, {}, {}, f.lo, f.hi, f.choices, f.nonZero, f.ordered, f.upperOpen);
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
    std::string hint(" (a colour's parts are fractions of 1, not 0-255: write ");
    return hint.append(fractions).append(")");
}

std::string valueHint(const Parameter& p, const ParameterValue& value) {
    const std::vector<std::string_view> choices(p.choices.begin(), p.choices.end());
    const auto nearest = [&](const std::string& written) { return didYouMean(written, choices); };
    if (p.type == T::Choice)
        if (const auto* written = std::get_if<std::string>(&value)) return nearest(*written);
    if (p.type == T::List)
        if (const auto* names = std::get_if<std::vector<std::string>>(&value))
            for (const std::string& n : *names)
                if (std::find(choices.begin(), choices.end(), n) == choices.end()) return nearest(n);
    if (p.type == T::Triple && p.valueName == "R,G,B")
        if (const auto* parts = std::get_if<std::vector<double>>(&value)) return colourHint(*parts);
    return "";
}

void checkParameter(const Parameter& p, ParameterValue& value) {
    if (const auto* t = std::get_if<std::string>(&value); t && !p.word.empty() && *t == p.word) return;
    const ParameterValue given = value;
    try {
        check(p.type, p.lo, p.hi, p.choices, p.nonZero, p.ordered, p.upperOpen, !isDoubleParameter(p), value, allowedText(p));
    } catch (const ParameterError& e) {
        throw ParameterError(e.what(), valueHint(p, given));
    }
}

void checkLightField(const LightField& f, ParameterValue& value) {
    check(f.type, f.lo, f.hi, f.choices, f.nonZero, f.ordered, f.upperOpen, true, value, allowedText(f));
}

std::vector<std::pair<const Parameter*, ParameterValue>> writtenParameters(const SceneState& s) {
    const EggPreset* preset = findEggPreset(s.eggPreset);
    const bool impliedEgg = (preset && scaledEgg(*preset, s.egg.length) == s.egg) || !s.egg.species.empty();
    std::vector<std::pair<const Parameter*, ParameterValue>> out;
    for (const Parameter& p : PARAMETERS) {
        if (p.lightZero) continue;
        if (impliedEgg && (p.name == "egg-breadth" || p.name == "egg-shift" || p.name == "egg-d4")) continue;
        if (auto value = p.get(s)) out.emplace_back(&p, std::move(*value));  // else left to the stage
    }
    return out;
}

bool isDoubleParameter(const Parameter& p) { return p.name.starts_with("egg-"); }

namespace {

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

}  // namespace

ParameterValue parseParameter(const Parameter& p, const std::string& text) {
    Value value = !p.word.empty() && text == p.word ? Value(text) : parseText(p.type, text);
    if (p.type == T::Integer && text.find_first_of(".eE") != std::string::npos) value = std::string();
    checkParameter(p, value);
    return value;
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
            throw ParameterError("unknown key " + quoted(key) + (guess.empty() ? "" : " (did you mean " + guess + "?)") +
                                 ", expected KEY:VALUE pairs joined by ';' with the keys " + names);
        }
        if (colon == std::string::npos) throw ParameterError(quoted(key) + " has no value: write " + key + ":VALUE");
        for (const auto& g : given)
            if (g.first == f) throw ParameterError(quoted(key) + " is given twice");
        given.emplace_back(f, part.substr(colon + 1));
    }
    const auto find = [&](std::string_view name) -> const std::string* {
        for (const auto& g : given)
            if (g.first->name == name) return &g.second;
        return nullptr;
    };
    if (!find("type")) throw ParameterError("'type' is missing: it must be one of directional, point, spot");
    LightSource light;
    light.ambient = index == 0 ? 0.5f : 0.0f;  // light 0's ambient is the sheet's A_l, as in scene files
    for (const LightField& f : lightFields()) {  // the type first: it decides which keys mean something
        const std::string* text = find(f.name);
        const std::string kindName(lightKindName(light.kind));
        if (!text) {
            const bool required = (f.name == "position" && light.kind != LightKind::Directional) ||
                                  (f.name == "direction" && light.kind != LightKind::Point);
            if (required)
                throw ParameterError("'" + std::string(f.name) + "' is missing: a " + kindName + " light needs it (" +
                                     std::string(f.help) + ")");
            continue;
        }
        if (!(f.kinds & (1u << unsigned(light.kind))))
            throw ParameterError("'" + std::string(f.name) + "' means nothing to a " + kindName + " light (" +
                                 std::string(f.help) + ")");
        Value value = parseText(f.type, *text);
        try {
            checkLightField(f, value);
        } catch (const ParameterError&) {
            const auto* parts = f.name == "color" ? std::get_if<std::vector<double>>(&value) : nullptr;
            throw ParameterError("'" + std::string(f.name) + "' " + allowedText(f) + ", got " + quoted(*text) +
                                 (parts ? colourHint(*parts) : std::string()));
        }
        f.set(light, value);
    }
    if (auto problem = validateLight(light)) throw ParameterError(*problem);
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

std::string formatParameter(const Parameter& p, const ParameterValue& value) {
    const bool isDouble = isDoubleParameter(p);
    return std::visit(
        [&](const auto& v) -> std::string {
            using V = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<V, bool>) return v ? "true" : "false";
            else if constexpr (std::is_same_v<V, double>) return shortestNumber(v, isDouble);
            else if constexpr (std::is_same_v<V, std::string>) return v;
            else if constexpr (std::is_same_v<V, std::vector<double>>) {
                std::string out;
                for (double x : v) out.append(out.empty() ? "" : ",").append(shortestNumber(x, isDouble));
                return out;
            } else {
                std::string out;
                for (const std::string& x : v) out.append(out.empty() ? "" : ",").append(x);
                return out;
            }
        },
        value);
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

void SceneInput::add(Setting setting) {
    for (Setting& s : settings)
        if (s.parameter == setting.parameter) {
            s = std::move(setting);
            return;
        }
    settings.push_back(std::move(setting));
}

const Setting* SceneInput::find(std::string_view name) const {
    for (const Setting& s : settings)
        if (s.parameter->name == name) return &s;
    return nullptr;
}

SceneState buildScene(const SceneInput& input, const PatternLoader& loadPattern) {
    SceneState s;
    const auto apply = [&](const Setting& setting) {
        try {
            if (setting.parameter->type == T::Path) {
                PatternChoice pattern = loadPattern(text(setting.value), setting.origin);
                s.pattern = std::move(pattern.ornament);
                s.patternName = std::move(pattern.name);
                s.patternFile = std::move(pattern.file);
            } else {
                setting.parameter->set(s, setting.value);
            }
        } catch (const ParameterError& e) {
            const std::string what = e.what();
            const bool range = what.starts_with("must be") && !setting.written.empty();
            throw ParameterError(setting.origin + " " + what + (range ? ", got " + setting.written + e.hint : ""));
        }
    };
    if (const Setting* stage = input.find("stage")) apply(*stage);
    if (input.lights) s.lights = *input.lights;
    for (const Parameter& p : PARAMETERS)
        if (const Setting* setting = input.find(p.name); setting && p.name != "stage") apply(*setting);

    if (auto problem = sceneProblem(s)) {
        if (problem->parameter.empty())  // the lights
            throw ParameterError((input.lights ? input.lightsOrigin + ": " : std::string()) + problem->message);
        // Named by the parameter at fault where it was given, else by the one given that made it so.
        const Setting* setting = input.find(problem->parameter);
        for (const char* given : {"egg-length", "egg-preset", "egg-breadth", "egg-shift", "egg-d4"})
            if (!setting) setting = input.find(given);
        const std::string origin = setting ? setting->origin : "--" + problem->parameter;
        throw ParameterError(origin + ": " + problem->message);
    }
    return s;
}

std::optional<SceneProblem> sceneProblem(const SceneState& s) {
    if (auto egg = s.egg.species.empty() ? eggProblem(s.egg.length, s.egg.breadth, s.egg.shift, s.egg.d4) : std::nullopt)
        return SceneProblem{"egg-" + egg->parameter, "no valid egg: " + egg->message};
    if (auto lights = validateLights(s.lights)) return SceneProblem{"", *lights};
    return std::nullopt;
}

}  // namespace lightlab::core
