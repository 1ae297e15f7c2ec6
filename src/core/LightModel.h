#pragma once
// The CPU reference of the whole lighting model of LIGHTING.md (past the sheet): up to
// MAX_LIGHTS directional, point and spot lights, ambient, diffuse and Phong or Blinn-Phong
// specular terms, two-sided lighting, --terms, and gamma. Double precision, no GL. At a surface
// point p with unit normal n, v = normalize(e - p), and for each light i:
//
//   l_i      directional: -normalize(L_i);  point, spot: normalize(P_i - p), d = length(P_i - p)
//   att_i    directional: 1;  point, spot: 1 / (k_c + k_l d + k_q d^2)
//   spot_i   directional, point: 1;
//            spot: clamp((dot(-l, S) - cos(outer)) / (cos(inner) - cos(outer)), 0, 1), S the
//            normalised axis; where inner == outer, 1 if dot(-l, S) >= cos(outer), else 0
//   two-sided: where dot(n, l) < 0, n becomes -n for this light before both terms
//   d_i      max(0, dot(n, l))
//   s_i      0 unless dot(n, l) > 0; then
//            Phong:       r = 2 dot(n, l) n - l,   s_i = max(0, dot(r, v))^alpha
//            Blinn-Phong: h = normalize(l + v),    s_i = max(0, dot(n, h))^alpha
//
//   C_f = clamp( k_e + sum_i att_i * spot_i * C_i * ( k_a * A_i + k_d * d_i + k_s * s_i ), 0, 1 )
//
// per channel (MATERIALS.md: k_a and k_d are C_m unless given, k_s the grey (k_s, k_s, k_s) unless
// a colour is given, k_e the emission, 0 unless given); --terms keeps only the chosen parts
// (k_a * A_i, k_d * d_i, k_s * s_i, each still scaled by att_i * spot_i * C_i, and k_e). Then
// C_out = C_f^(1 / gamma) (applyGamma).
//
// With one directional light and k_s = 0 this is core::shade() (Lighting.h): LightingModel
// Diffuse for twoSided false, DiffuseTwoSided for twoSided true, and Ambient for terms
// {ambient only}.
//
// Where a vector to normalise has length 0 (a point or spot light at p itself, the eye at p,
// l + v = 0 for Blinn-Phong) its normalisation is the zero vector: that light then gives no
// diffuse, no highlight and (a spot) a spot factor 0, instead of NaN. att_i is the formula's
// even there: 1 / k_c, infinite where k_c = 0 (then the light's share is not finite).
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace lightlab::core {

constexpr int MAX_LIGHTS = 8;  // GL_MAX_LIGHTS of the fixed-function model

enum class LightKind { Directional, Point, Spot };

// How far an ambient value and a light's colour may go: a student's program that does not clamp
// them (the sheet's F1/F2 do not) reaches 1.1 with six presses of F2; the picture is drawn as a
// GPU draws it, the colour clamped to [0, 1].
constexpr double AMBIENT_REACH = 10.0;      // ambient in [-10, 10]
constexpr double LIGHT_COLOR_REACH = 10.0;  // each part of a light's colour in [0, 10]

// One light as a scene gives it (single precision, like SceneState); validateLight says whether
// the model can use it. Only the fields of its kind are read.
struct LightSource {
    LightKind kind = LightKind::Directional;
    glm::vec3 color{1.0f};                 // C_i
    float ambient = 0.0f;                  // A_i (light 0: the sheet's A_l, --ambient)
    glm::vec3 direction{0, -1, 0};         // directional: L_i, where light travels; spot: its axis S_i
                                           // (both normalised here, so any length but 0)
    glm::vec3 position{0.0f};              // P_i, point and spot
    glm::vec3 attenuation{1, 0, 0};        // (k_c, k_l, k_q), point and spot
    float innerDegrees = 20.0f, outerDegrees = 30.0f;  // spot half-angles, 0 <= inner <= outer < 90
    bool operator==(const LightSource&) const = default;
};

enum class SpecularModel { Phong, BlinnPhong };

// Which parts the sum keeps (--terms).
struct Terms {
    bool ambient = true, diffuse = true, specular = true, emission = true;
    bool operator==(const Terms&) const = default;
};

struct SurfaceInput {
    glm::dvec3 position{0.0};       // p, world space
    glm::dvec3 normal{0, 1, 0};     // n, unit length, world space (used as given)
    glm::dvec3 eye{5, 5, 5};        // e, the camera's position
    glm::dvec3 materialColor{1.0};  // C_m
    double specular = 0.0;          // k_s, in [0, 1] (grey), where specularColor is not given
    // MATERIALS.md's colours per term; absent: k_a = k_d = C_m, k_s = (specular, specular, specular).
    std::optional<glm::dvec3> ambientColor, diffuseColor, specularColor;
    glm::dvec3 emission{0.0};       // k_e
    double shininess = 32.0;        // alpha, in [1, 1024]
    SpecularModel model = SpecularModel::Phong;
    bool twoSided = false;
    Terms terms;
    glm::dvec3 ka() const { return ambientColor.value_or(materialColor); }
    glm::dvec3 kd() const { return diffuseColor.value_or(materialColor); }
    glm::dvec3 ks() const { return specularColor.value_or(glm::dvec3(specular)); }
};

// What one light gives at the point, term by term (for lightlab probe and the tests).
struct LightTerm {
    glm::dvec3 l{0.0};          // towards the light, unit length
    glm::dvec3 reflected{0.0};  // r (Phong) or h (Blinn-Phong), from the normal after the flip
    double distance = 0.0;      // d = length(P_i - p); 0 for a directional light
    double dotNL = 0.0;         // dot(n, l) with n as given, before the two-sided flip
    bool flipped = false;       // two-sided and dotNL < 0: n became -n for this light
    double diffuse = 0.0;       // d_i
    double specular = 0.0;      // s_i (0 where dot(n, l) <= 0 after the flip)
    double attenuation = 1.0;   // att_i
    double spot = 1.0;          // spot_i
    glm::dvec3 share{0.0};      // att_i * spot_i * C_i * (the chosen terms)
};

struct LightingResult {
    glm::dvec3 v{0.0};           // normalize(e - p), towards the eye
    std::vector<LightTerm> lights;  // one per light, in order
    glm::dvec3 emission{0.0};    // k_e (0 without the emission term)
    glm::dvec3 sum{0.0};         // k_e plus the sum of the shares, unclamped
    glm::dvec3 color{0.0};       // C_f: sum clamped to [0, 1] per channel
};

// The model at one surface point, for any number of lights (validateLights limits a scene's).
LightingResult evaluateLighting(const SurfaceInput& surface, std::span<const LightSource> lights);

// C_out = C^(1 / gamma) per channel, for C in [0, 1] and gamma in [1, 3]; gamma 1 returns C
// exactly.
glm::dvec3 applyGamma(glm::dvec3 color, double gamma);

// What is wrong with a light, in a short message that names the field ("attenuation must be
// three numbers >= 0, not all 0"), or nothing when it is fine. Checks colour and ambient
// (finite), and the fields its kind uses: direction (finite, not zero; directional and spot),
// position (finite; point and spot), attenuation (finite, each >= 0, not all 0; point and
// spot), angles (finite, 0 <= inner <= outer < 90; spot). Ranges of the user interface (colour
// in [0, 1], ...) are the parameter table's, not checked here.
std::optional<std::string> validateLight(const LightSource& light);

// validateLight for each light, its message prefixed by "light N: " (N counted from 0, as
// LIGHTING.md counts: light 0 is the sheet's), after checking that there are 1 to MAX_LIGHTS.
std::optional<std::string> validateLights(std::span<const LightSource> lights);

}  // namespace lightlab::core
