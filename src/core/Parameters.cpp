#include "core/Parameters.h"

#include "core/EggPresets.h"
#include "core/LightSpec.h"
#include "core/Materials.h"
#include "core/NumberText.h"
#include "core/Revolution.h"
#include "core/Shapes.h"
#include "core/Species.h"
#include "core/Text.h"
#include "core/Translate.h"
#include "core/ValueCheck.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace lightlab::core {
namespace {

using namespace values;

constexpr std::array<std::string_view, 2> SPECULAR_MODEL_CHOICES = {"phong", "blinn-phong"};
constexpr std::array<std::string_view, 2> SHADING_CHOICES = {"fragment", "vertex"};
constexpr std::array<std::string_view, 2> ORNAMENT_EDGES_CHOICES = {"smooth", "sharp"};
constexpr std::array<std::string_view, 4> TERM_CHOICES = {"ambient", "diffuse", "specular", "emission"};
constexpr std::array<std::string_view, 10> EGG_PRESET_CHOICES = {"hen",           "guillemot",    "ostrich", "mallard",
                                                                  "pigeon",        "blackbird",    "house-sparrow",
                                                                  "king-penguin",  "ural-owl",     "pear"};

LightSource& light0(SceneState& s) { return s.lights[0]; }

// A lighting map's row: a built-in image's name, a PNG or JPEG file, or "none".
constexpr std::string_view MAP_SOURCES = N_("a PNG or JPEG file (a path of at most 4096 characters), grid, checker or none");
void setMap(TextureMap& map, const std::string& source) {
    if (source == "none") {
        map = {};
        return;
    }
    try {
        map = {source, loadTexture(source)};
    } catch (const std::runtime_error& e) {
        throw ParameterError(e.what());
    }
}

std::optional<ParameterValue> mapSource(const TextureMap& map) {
    if (!map) return std::nullopt;
    return map.source;
}

// The rows. Setters get values already checked against the row's type and range.
const Parameter PARAMETERS[] = {
    {.name = "stage", .type = T::Choice, .valueName = "S", .choices = STAGE_NAMES, .defaultText = "diffuse",
     .help = N_("the lab's stage: the sheet's four, then specular, point and spot lights, several lights"),
     .set = [](SceneState& s, const Value& v) { applyStage(s, *parseStage(text(v))); },
     .get = [](const SceneState& s) -> std::optional<Value> { return std::string(stageName(s.stage)); },
     .mesh = true},
    {.name = "object", .type = T::Choice, .valueName = "O", .choices = OBJECT_NAMES,
     .help = N_("overrides the stage's object"),
     .set = [](SceneState& s, const Value& v) { s.object = *parseObject(text(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.object) return std::nullopt;
         return std::string(objectName(*s.object));
     },
     .mesh = true,
     .effective = [](const SceneState& s) -> std::optional<Value> { return std::string(objectName(s.effectiveObject())); }},
    {.name = "ambient", .type = T::Number, .valueName = "A", .lo = -AMBIENT_REACH, .hi = AMBIENT_REACH, .sliderLo = 0,
     .sliderHi = 1, .defaultText = "0.5",
     .help = N_("A_l, light 0's ambient light (outside [0, 1], where F1/F2 without a clamp take it, the colour is clamped as a GPU does)"), .title = NC_("window title", "ambient"),
     .set = [](SceneState& s, const Value& v) { light0(s).ambient = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.lights[0].ambient); }, .lightZero = true, .lightField = "ambient"},
    {.name = "light-color", .type = T::Triple, .valueName = "R,G,B", .lo = 0, .hi = LIGHT_COLOR_REACH, .sliderLo = 0,
     .sliderHi = 1, .defaultText = "1,1,1",
     .help = N_("C_l, light 0's colour (above 1 the colour is clamped as a GPU does)"),
     .set = [](SceneState& s, const Value& v) { light0(s).color = vec(v); },
     .get = [](const SceneState& s) -> std::optional<Value> { return of(s.lights[0].color); }, .lightZero = true, .lightField = "color"},
    {.name = "light-dir", .type = T::Triple, .valueName = "X,Y,Z", .lo = -INF, .hi = INF, .defaultText = "0,-1,0",
     .help = N_("L, the direction light 0 travels (a directional light), normalised"), .nonZero = true,
     .set =
         [](SceneState& s, const Value& v) {
             // A spot light's axis is --spot-dir: this is a directional light's direction only.
             if (light0(s).kind == LightKind::Directional) light0(s).direction = unit(v);
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return of(s.lights[0].direction); }, .lightZero = true, .lightField = "direction", .lightKinds = 3},
    {.name = "light-pos", .type = T::Triple, .valueName = "X,Y,Z", .lo = -1000, .hi = 1000,
     .help = N_("makes light 0 a point light at this position (world space)"),
     .set =
         [](SceneState& s, const Value& v) {
             if (light0(s).kind == LightKind::Directional) light0(s).kind = LightKind::Point;
             light0(s).position = vec(v);
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return of(s.lights[0].position); }, .lightZero = true, .lightField = "position"},
    {.name = "attenuation", .type = T::Triple, .valueName = "C,L,Q", .lo = 0, .hi = 1000, .defaultText = "1,0,0",
     .help = N_("light 0's k_c, k_l, k_q: att = 1 / (k_c + k_l d + k_q d^2) (point and spot lights)"), .nonZero = true,
     .set =
         [](SceneState& s, const Value& v) {
             // A directional light has none (what it holds would be lost on writing the scene).
             if (light0(s).kind != LightKind::Directional) light0(s).attenuation = vec(v);
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return of(s.lights[0].attenuation); }, .lightZero = true, .lightField = "attenuation"},
    {.name = "spot-dir", .type = T::Triple, .valueName = "X,Y,Z", .lo = -INF, .hi = INF,
     .help = N_("with --light-pos: makes light 0 a spot light pointing this way"), .nonZero = true,
     .set =
         [](SceneState& s, const Value& v) {
             if (light0(s).kind == LightKind::Directional)
                 throw ParameterError(tr("needs a position for light 0 (--light-pos X,Y,Z): a spot light is a point "
                                         "light with an axis"));
             light0(s).kind = LightKind::Spot;
             light0(s).direction = unit(v);
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return of(s.lights[0].direction); }, .lightZero = true, .lightField = "direction", .lightKinds = 4},
    {.name = "spot-angles", .type = T::Pair, .valueName = "INNER,OUTER", .lo = 0, .hi = 90, .defaultText = "20,30",
     .help = N_("light 0's spot half-angles in degrees, soft between them"), .ordered = true, .upperOpen = true,
     .set =
         [](SceneState& s, const Value& v) {
             if (light0(s).kind != LightKind::Spot) return;  // only a spot light has a cone
             light0(s).innerDegrees = float(numbers(v)[0]);
             light0(s).outerDegrees = float(numbers(v)[1]);
         },
     .get = [](const SceneState& s) -> std::optional<Value> {
         return std::vector<double>{s.lights[0].innerDegrees, s.lights[0].outerDegrees};
     },
     .lightZero = true, .lightField = "angles"},
    {.name = "object-color", .type = T::Triple, .valueName = "R,G,B", .lo = 0, .hi = 1, .defaultText = N_("the stage's"),
     .help = N_("C_m, the material colour (the pisanka's last dye)"),
     .set = [](SceneState& s, const Value& v) { s.objectColor = vec(v); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.objectColor) return std::nullopt;
         return of(*s.objectColor);
     },
     .mesh = true,
     .effective = [](const SceneState& s) -> std::optional<Value> { return of(s.effectiveObjectColor()); }},
    {.name = "material", .type = T::Choice, .valueName = "NAME", .choices = MATERIAL_NAMES, .defaultText = "none: C_m",
     .help = N_("one of the Red Book's 24 materials (docs/materials.md): sets k_a, k_d, k_s and the shininess at once "
             "(the table's 128 * fraction); the colour options given with it replace its"),
     .title = NC_("window title", "material"),
     .set =
         [](SceneState& s, const Value& v) { s.useMaterial(int(indexOf(MATERIAL_NAMES, v))); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.material) return std::nullopt;
         return std::string(MATERIAL_NAMES[std::size_t(*s.material)]);
     },
     .mesh = true},
    {.name = "ambient-color", .type = T::Triple, .valueName = "R,G,B", .lo = 0, .hi = 1, .defaultText = "C_m",
     .help = N_("k_a, the material's ambient colour (MATERIALS.md): the ambient term is k_a * A_i"),
     .set = [](SceneState& s, const Value& v) { s.ambientColor = vec(v); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.ambientColor) return std::nullopt;
         return of(*s.ambientColor);
     },
     .mesh = true,
     .effective = [](const SceneState& s) -> std::optional<Value> { return of(s.effectiveAmbientColor().value_or(s.effectiveObjectColor())); }},
    {.name = "diffuse-color", .type = T::Triple, .valueName = "R,G,B", .lo = 0, .hi = 1, .defaultText = "C_m",
     .help = N_("k_d, the material's diffuse colour: the diffuse term is k_d * d_i"),
     .set = [](SceneState& s, const Value& v) { s.diffuseColor = vec(v); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.diffuseColor) return std::nullopt;
         return of(*s.diffuseColor);
     },
     .mesh = true,
     .effective = [](const SceneState& s) -> std::optional<Value> { return of(s.effectiveDiffuseColor().value_or(s.effectiveObjectColor())); }},
    {.name = "specular-color", .type = T::Triple, .valueName = "R,G,B", .lo = 0, .hi = 1, .defaultText = "k_s,k_s,k_s",
     .help = N_("k_s as a colour (a metal's highlight has its colour, a plastic's is white); replaces --specular's grey"),
     .set = [](SceneState& s, const Value& v) { s.specularColor = vec(v); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.specularColor) return std::nullopt;
         return of(*s.specularColor);
     },
     .mesh = true,
     .effective = [](const SceneState& s) -> std::optional<Value> { return of(s.effectiveSpecularColor()); }},
    {.name = "emission", .type = T::Triple, .valueName = "R,G,B", .lo = 0, .hi = 1, .defaultText = "0,0,0",
     .help = N_("k_e, light the surface gives itself: added unlit and unattenuated"),
     .set = [](SceneState& s, const Value& v) { s.emission = vec(v); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (s.emission == glm::vec3(0.0f)) return std::nullopt;
         return of(s.emission);
     },
     .mesh = true},
    {.name = "texture", .type = T::Name, .valueName = "FILE", .hi = 4096, .rangeText = MAP_SOURCES, .defaultText = "none",
     .help = N_("the diffuse map (docs/materials.md): the image multiplies k_a and k_d (the surface's colour, lit)"),
     .title = NC_("window title", "texture"),
     .set = [](SceneState& s, const Value& v) { setMap(s.textures.diffuse, text(v)); },
     .get = [](const SceneState& s) { return mapSource(s.textures.diffuse); },
     .mesh = true, .file = true},
    {.name = "specular-map", .type = T::Name, .valueName = "FILE", .hi = 4096, .rangeText = MAP_SOURCES, .defaultText = "none",
     .help = N_("the specular map: multiplies k_s, so that the highlight shows only where the image is bright"),
     .set = [](SceneState& s, const Value& v) { setMap(s.textures.specular, text(v)); },
     .get = [](const SceneState& s) { return mapSource(s.textures.specular); },
     .mesh = true, .file = true},
    {.name = "emission-map", .type = T::Name, .valueName = "FILE", .hi = 4096, .rangeText = MAP_SOURCES, .defaultText = "none",
     .help = N_("the emission map: added to k_e, unlit (the image glows)"),
     .set = [](SceneState& s, const Value& v) { setMap(s.textures.emission, text(v)); },
     .get = [](const SceneState& s) { return mapSource(s.textures.emission); },
     .mesh = true, .file = true},
    {.name = "texture-filter", .type = T::Choice, .valueName = "F", .choices = TEXTURE_FILTER_NAMES,
     .defaultText = "mipmap",
     .help = N_("how the maps are sampled: nearest texel, linear (bilinear) or mipmap (trilinear over box-filtered levels)"),
     .set = [](SceneState& s, const Value& v) { s.textures.filter = TextureFilter(indexOf(TEXTURE_FILTER_NAMES, v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.textures.any()) return std::nullopt;
         return std::string(TEXTURE_FILTER_NAMES[std::size_t(s.textures.filter)]);
     }},
    {.name = "texture-wrap", .type = T::Choice, .valueName = "W", .choices = TEXTURE_WRAP_NAMES, .defaultText = "repeat",
     .help = N_("outside [0, 1]: the image repeated, its edge texels clamped, or mirrored"),
     .set = [](SceneState& s, const Value& v) { s.textures.wrap = TextureWrap(indexOf(TEXTURE_WRAP_NAMES, v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.textures.any()) return std::nullopt;
         return std::string(TEXTURE_WRAP_NAMES[std::size_t(s.textures.wrap)]);
     }},
    {.name = "texture-repeat", .type = T::Pair, .valueName = "U,V", .lo = 0.01, .hi = 1000, .defaultText = "1,1",
     .help = N_("the image repeated U times around (a cube face: across) and V times along"),
     .set =
         [](SceneState& s, const Value& v) {
             s.textures.repeat = {float(numbers(v)[0]), float(numbers(v)[1])};
         },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.textures.any()) return std::nullopt;
         return std::vector<double>{s.textures.repeat.x, s.textures.repeat.y};
     }},
    {.name = "rotate-x", .type = T::Number, .valueName = "DEG", .lo = -36000, .hi = 36000, .defaultText = "0",
     .help = N_("rot_x in degrees"),
     .set = [](SceneState& s, const Value& v) { s.rotateX = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.rotateX); }},
    {.name = "rotate-y", .type = T::Number, .valueName = "DEG", .lo = -36000, .hi = 36000, .defaultText = "0",
     .help = N_("rot_y in degrees"),
     .set = [](SceneState& s, const Value& v) { s.rotateY = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.rotateY); }},
    {.name = "object-scale", .type = T::Number, .valueName = "S", .lo = 0.01, .hi = 100, .defaultText = "1",
     .help = N_("the object's size: scaled by S about its centre (the sheet gives none; lightlab's cube is 2 wide, 2 * S with it)"),
     .set = [](SceneState& s, const Value& v) { s.scale = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (s.scale == 1.0f) return std::nullopt;
         return double(s.scale);
     }},
    {.name = "egg-a", .type = T::Number, .valueName = "A", .lo = 0.001, .hi = 100, .defaultText = "1.3",
     .help = N_("the ellipsoid's a, half its length along X"),
     .set = [](SceneState& s, const Value& v) { s.eggA = number(v); },
     .get = [](const SceneState& s) -> std::optional<Value> { return s.eggA; },
     .mesh = true},
    {.name = "egg-b", .type = T::Number, .valueName = "B", .lo = 0.001, .hi = 100, .defaultText = "0.7",
     .help = N_("the ellipsoid's b, its largest radius"),
     .set = [](SceneState& s, const Value& v) { s.eggB = number(v); },
     .get = [](const SceneState& s) -> std::optional<Value> { return s.eggB; },
     .mesh = true},
    {.name = "egg-length", .type = T::Number, .valueName = "L", .lo = 0.001, .hi = 1000, .defaultText = "2.6",
     .help = N_("the egg's length along X"),
     .set =
         [](SceneState& s, const Value& v) {
             s.egg.length = number(v);
             if (const Species* species = s.egg.species.empty() ? nullptr : findSpecies(s.egg.species))
                 s.egg = speciesEgg(*species, s.egg.length);  // its breadth and widest point at this length
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return s.egg.length; },
     .mesh = true},
    {.name = "egg-preset", .type = T::Choice, .valueName = "NAME", .choices = EGG_PRESET_CHOICES,
     .help = N_("an egg shape (docs/eggs.md), scaled to the egg's length"),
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
     .help = N_("a bird species' average egg, measured (Stoddard et al. 2017; lightlab eggs lists the 1,400): Baker's "
             "profile of its asymmetry and ellipticity at the egg's length; the paper's or the museum's scientific name, "
             "without case (\"Uria aalge\")"),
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
     .help = N_("the egg's largest diameter"),
     .set =
         [](SceneState& s, const Value& v) {
             if (s.egg.species.empty()) s.egg.breadth = number(v);  // a species' breadth is the table's
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return s.egg.breadth; },
     .mesh = true},
    {.name = "egg-shift", .type = T::Number, .valueName = "W", .lo = 0, .hi = 1000, .rangeText = N_("[0, L/2)"),
     .defaultText = "0.15",
     .help = N_("how far the widest point lies towards the blunt end"),
     .set =
         [](SceneState& s, const Value& v) {
             if (number(v) >= s.egg.length / 2)
                 throw ParameterError(fill(tr("must be a number in [0, L/2) = [0, %s)"),
                                           {shortestNumber(s.egg.length / 2, true)}));
             if (s.egg.species.empty()) s.egg.shift = number(v);
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return s.egg.shift; },
     .mesh = true},
    {.name = "egg-d4", .type = T::Number, .valueName = "D", .lo = 0.001, .hi = 1000, .defaultText = N_("Hugelschaffer's"),
     .help = N_("the diameter at L/4 from the pointed end (universal egg and pisanka)"),
     .set =
         [](SceneState& s, const Value& v) {
             if (s.egg.species.empty()) s.egg.d4 = number(v);
         },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.egg.d4) return std::nullopt;
         return *s.egg.d4;
     },
     .mesh = true,
     .effective = [](const SceneState& s) -> std::optional<Value> { return s.egg.effectiveD4(); }},
    {.name = "pattern", .type = T::Path, .valueName = "P", .defaultText = "classic",
     .help = N_("the pisanka's ornament: a preset (classic, bukovina, hutsul, lemko, opole, podlasie, sorbian) or a "
             ".toml file (docs/patterns.md)"),
     .title = NC_("window title", "pattern"),
     .get = [](const SceneState& s) -> std::optional<Value> { return s.patternFile.empty() ? s.patternName : s.patternFile; },
     .mesh = true},
    {.name = "ornament-edges", .type = T::Choice, .valueName = "E", .choices = ORNAMENT_EDGES_CHOICES,
     .defaultText = "smooth",
     .help = N_("the pisanka's motif edges: smooth (each filtered over its pixels; lines thinner than a pixel fade) or "
             "sharp (every pixel the reference's colour at its centre, for checking)"),
     .set = [](SceneState& s, const Value& v) { s.ornamentEdges = OrnamentEdges(indexOf(ORNAMENT_EDGES_CHOICES, v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         return std::string(ORNAMENT_EDGES_CHOICES[std::size_t(s.ornamentEdges)]);
     }},
    {.name = "stacks", .type = T::Integer, .valueName = "N", .lo = MIN_SEGMENTS, .hi = MAX_SEGMENTS,
     .defaultText = N_("50; eggs 96"), .help = N_("segments along X"),
     .set = [](SceneState& s, const Value& v) { s.stacks = int(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.stacks) return std::nullopt;
         return double(*s.stacks);
     },
     .mesh = true,
     .effective = [](const SceneState& s) -> std::optional<Value> { return double(s.effectiveStacks()); }},
    {.name = "slices", .type = T::Integer, .valueName = "N", .lo = MIN_SEGMENTS, .hi = MAX_SEGMENTS,
     .defaultText = N_("10; eggs 96"), .help = N_("segments around X"),
     .set = [](SceneState& s, const Value& v) { s.slices = int(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.slices) return std::nullopt;
         return double(*s.slices);
     },
     .mesh = true,
     .effective = [](const SceneState& s) -> std::optional<Value> { return double(s.effectiveSlices()); }},
    {.name = "normals", .type = T::Choice, .valueName = "M", .choices = NORMALS_NAMES,
     .defaultText = N_("flat; eggs smooth"), .help = N_("flat (per quad, eq. 7-12) or smooth (analytic)"),
     .set = [](SceneState& s, const Value& v) { s.normals = *parseNormals(text(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (!s.normals) return std::nullopt;
         return std::string(normalsName(*s.normals));
     },
     .mesh = true,
     .effective = [](const SceneState& s) -> std::optional<Value> { return std::string(normalsName(s.effectiveNormals())); }},
    {.name = "two-sided", .type = T::Flag, .help = N_("|A_d| as eq. 3 writes it instead of max(0, A_d): n flipped per light"),
     .set = [](SceneState& s, const Value& v) { s.twoSided = std::get<bool>(v); },
     .get = [](const SceneState& s) -> std::optional<Value> { return s.twoSided; }},
    {.name = "show-normals", .type = T::Flag, .help = N_("draws the normals the lighting uses as short orange lines"),
     .set = [](SceneState& s, const Value& v) { s.showNormals = std::get<bool>(v); },
     .get = [](const SceneState& s) -> std::optional<Value> { return s.showNormals; }},
    {.name = "no-axes", .type = T::Flag, .help = N_("do not draw the axes"),
     .set = [](SceneState& s, const Value& v) { s.axes = !std::get<bool>(v); },
     .get = [](const SceneState& s) -> std::optional<Value> { return !s.axes; }},
    {.name = "width", .type = T::Integer, .valueName = "W", .lo = MIN_SIZE, .hi = MAX_SIZE, .defaultText = "800",
     .help = N_("picture or window width in pixels"),
     .set = [](SceneState& s, const Value& v) { s.width = int(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.width); }},
    {.name = "height", .type = T::Integer, .valueName = "H", .lo = MIN_SIZE, .hi = MAX_SIZE, .defaultText = "600",
     .help = N_("picture or window height in pixels"),
     .set = [](SceneState& s, const Value& v) { s.height = int(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.height); }},
    {.name = "zoom", .type = T::Number, .valueName = "Z", .lo = MIN_ZOOM, .hi = MAX_ZOOM, .defaultText = N_("1: 45 degrees"),
     .help = N_("narrows the field of view for close-ups"),
     .set = [](SceneState& s, const Value& v) { s.zoom = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.zoom); }},
    {.name = "specular", .type = T::Number, .valueName = "KS", .lo = 0, .hi = 1, .defaultText = N_("0; the stage's"),
     .help = N_("k_s, the specular strength"), .title = NC_("window title", "specular"),
     .set = [](SceneState& s, const Value& v) { s.specular = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.specular); }},
    {.name = "shininess", .type = T::Number, .valueName = "N", .lo = 1, .hi = 1024, .defaultText = "32",
     .help = N_("alpha, the specular exponent"), .title = NC_("window title", "shininess"),
     .set = [](SceneState& s, const Value& v) { s.shininess = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.shininess); }},
    {.name = "specular-model", .type = T::Choice, .valueName = "M", .choices = SPECULAR_MODEL_CHOICES,
     .defaultText = "phong", .help = N_("Phong's reflected vector r or Blinn-Phong's half vector h"), .title = "",
     .set = [](SceneState& s, const Value& v) { s.specularModel = SpecularModel(indexOf(SPECULAR_MODEL_CHOICES, v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         return std::string(SPECULAR_MODEL_CHOICES[std::size_t(s.specularModel)]);
     }},
    {.name = "shading", .type = T::Choice, .valueName = "S", .choices = SHADING_CHOICES, .defaultText = "fragment",
     .help = N_("where the sum is evaluated: per fragment (Phong shading) or per vertex (Gouraud)"), .title = NC_("window title", "shading"),
     .set = [](SceneState& s, const Value& v) { s.shading = Shading(indexOf(SHADING_CHOICES, v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return std::string(SHADING_CHOICES[std::size_t(s.shading)]); }},
    {.name = "eye", .type = T::Triple, .valueName = "X,Y,Z", .lo = -50, .hi = 50, .defaultText = "5,5,5",
     .help = N_("the camera's position; it looks at the origin"), .nonZero = true,
     .set = [](SceneState& s, const Value& v) { s.eye = vec(v); },
     .get = [](const SceneState& s) -> std::optional<Value> { return of(s.eye); }},
    {.name = "gamma", .type = T::Number, .valueName = "G", .lo = 1, .hi = 3, .defaultText = N_("1: none"),
     .help = N_("C_out = C_f^(1/G); 2.2 approximates a display's sRGB curve"), .title = NC_("window title", "gamma"),
     .set = [](SceneState& s, const Value& v) { s.gamma = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.gamma); }},
    {.name = "mistake", .type = T::Choice, .valueName = "NAME", .choices = MISTAKE_NAMES, .defaultText = "none",
     .help = N_("draws a student's mistake on purpose, the ones lightlab check names (docs/check.md)"),
     .title = NC_("window title", "mistake"),
     .set = [](SceneState& s, const Value& v) { s.mistake = Mistake(indexOf(MISTAKE_NAMES, v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (s.mistake == Mistake::None) return std::nullopt;
         return std::string(MISTAKE_NAMES[std::size_t(s.mistake)]);
     },
     .mesh = true},
    {.name = "terms", .type = T::List, .valueName = "LIST", .choices = TERM_CHOICES,
     .defaultText = "ambient,diffuse,specular,emission", .help = N_("the terms the sum keeps (emission: k_e, MATERIALS.md)"), .title = NC_("window title", "terms"),
     .set =
         [](SceneState& s, const Value& v) {
             const auto& names = std::get<std::vector<std::string>>(v);
             const auto has = [&](std::string_view n) { return std::find(names.begin(), names.end(), n) != names.end(); };
             s.terms = {has("ambient"), has("diffuse"), has("specular"), has("emission")};
         },
     .get = [](const SceneState& s) -> std::optional<Value> { return termNames(s.terms); }},
    {.name = "background", .type = T::Triple, .valueName = "R,G,B", .lo = 0, .hi = 1, .defaultText = "0,0,0",
     .help = N_("the background colour (1,1,1 for printed handouts), or transparent: a PNG with alpha, clear where "
             "nothing is drawn"),
     .word = "transparent",
     .set = [](SceneState& s, const Value& v) {
         s.transparentBackground = std::holds_alternative<std::string>(v);
         s.background = s.transparentBackground ? glm::vec3(0.0f) : vec(v);
     },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (s.transparentBackground) return std::string("transparent");
         return of(s.background);
     }},
    {.name = "line-width", .type = T::Number, .valueName = "PX", .lo = 0, .hi = MAX_LINE_WIDTH,
     .defaultText = N_("0: by the height (the axes 1 pixel below 1500 rows, height/750 above; a figure's lines max(2, height/300))"),
     .help = N_("the width in pixels of the axes, the normals' lines, the gizmos and the vectors, outlined where wider "
             "than 1 (figures for print)"),
     .set = [](SceneState& s, const Value& v) { s.lineWidth = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (s.lineWidth == 0.0f) return std::nullopt;
         return double(s.lineWidth);
     },
     .effective = [](const SceneState& s) -> std::optional<Value> { return double(s.pictureLineWidth()); }},
    {.name = "vector-length", .type = T::Number, .valueName = "L", .lo = 0.1, .hi = 5, .defaultText = "0.6",
     .help = N_("the length of the probe's and --show-vectors' arrows n, l, v, r, h, in world units (the cube's side is 2)"),
     .set = [](SceneState& s, const Value& v) { s.vectorLength = float(number(v)); },
     .get = [](const SceneState& s) -> std::optional<Value> {
         if (s.vectorLength == DEFAULT_VECTOR_LENGTH) return std::nullopt;  // scene files keep their lines
         return double(s.vectorLength);
     },
     .effective = [](const SceneState& s) -> std::optional<Value> { return double(s.vectorLength); }},
    {.name = "samples", .type = T::Integer, .valueName = "N", .lo = 1, .hi = 8, .rangeText = N_("{1, 2, 4, 8}"),
     .defaultText = N_("1: the exact pixels"), .help = N_("samples a pixel for smooth silhouettes and edges (multisampling)"),
     .set = [](SceneState& s, const Value& v) {
         const int n = int(number(v));
         if (n != 1 && n != 2 && n != 4 && n != 8) throw ParameterError(tr("must be 1, 2, 4 or 8"));
         s.samples = n;
     },
     .get = [](const SceneState& s) -> std::optional<Value> { return double(s.samples); }},
};



}  // namespace

std::span<const Parameter> parameters() { return PARAMETERS; }

std::vector<std::string> termNames(const Terms& terms) {
    std::vector<std::string> names;
    for (auto [on, name] : {std::pair{terms.ambient, TERM_CHOICES[0]}, {terms.diffuse, TERM_CHOICES[1]},
                            {terms.specular, TERM_CHOICES[2]}, {terms.emission, TERM_CHOICES[3]}})
        if (on) names.emplace_back(name);
    return names;
}

const Parameter* lightZeroParameter(std::string_view field, LightKind kind) {
    for (const Parameter& p : PARAMETERS)
        if (p.lightZero && p.lightField == field && (p.lightKinds & (1u << unsigned(kind)))) return &p;
    return nullptr;
}

const Parameter* findParameter(std::string_view name) {
    for (const Parameter& p : PARAMETERS)
        if (p.name == name) return &p;
    return nullptr;
}

std::string allowedText(const Parameter& p, bool arrays) {
    const std::string text =
        allowed(p.type, p.valueName, p.rangeText, p.lo, p.hi, p.choices, p.nonZero, p.ordered, p.upperOpen, arrays);
    return p.word.empty() ? text : fill(tr("%s, or %s"), {text, p.word});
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

ParameterValue parseParameter(const Parameter& p, const std::string& text) {
    Value value = !p.word.empty() && text == p.word ? Value(text) : parseText(p.type, text);
    if (p.type == T::Integer && text.find_first_of(".eE") != std::string::npos) value = std::string();
    checkParameter(p, value);
    return value;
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


}  // namespace lightlab::core
