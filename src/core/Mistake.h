#pragma once
// The mistakes students make in this lab, each a switch of lightlab's own renderer (--mistake
// NAME) so that a teacher can show it, and the hypotheses `lightlab check` tries on a
// screenshot. A mistake is what it changes in the picture: the matrices and the eye the lighting
// uses, parts of the state (terms, two-sided, gamma, the rotations), and four changes of the
// shader's arithmetic that no uniform can make (lighting.glsl, lit.frag: LIGHT_SIGN,
// NO_RENORMALIZE, REFLECT_SIGN, BACK_SPECULAR).
#include <array>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <string_view>

namespace lightlab::core {

struct SceneState;

enum class Mistake {
    None,
    NormalMatrix,   // normals not transformed by the normal matrix
    LightSign,      // dot(n, L) instead of dot(n, -L)
    EyeSpace,       // lit in eye space while the light stays in world space
    NoRenormalize,  // the interpolated normal not normalised again
    AbsMax,         // abs where max was meant, or the reverse (two-sided toggled)
    NoAmbient,      // the ambient term left out
    AmbientOnly,    // only the ambient term
    InwardNormals,  // the cross product the wrong way round: normals point in
    Radians,        // degrees given where radians are expected (the check also tries the reverse)
    RotationOrder,  // rotate(Y) * rotate(X) instead of rotate(X) * rotate(Y)
    Gamma,          // gamma applied where none was meant (2.2), or the scene's left out
    ReflectSign,    // reflect(l, n) instead of reflect(-l, n)
    BackSpecular,   // a highlight on faces turned away from the light
    EyeOrigin,      // the eye taken at the origin of world space
    // MATERIALS.md's chapters:
    ShininessFraction,  // the table's shininess fraction used as the exponent, without the factor 128
    FlippedV,           // the image upside down on the surface: v read as 1 - v
    UnlitTexture,       // the texel written as the colour, the lighting left out
    DoubleGamma,        // the texels not linearised, and gamma still applied to the output
};
constexpr int MISTAKES = 19;  // None included

inline constexpr std::array<std::string_view, MISTAKES> MISTAKE_NAMES = {
    "none",   "normal-matrix",  "light-sign", "eye-space",      "no-renormalize", "abs-max",      "no-ambient", "ambient-only",
    "inward-normals", "radians", "rotation-order", "gamma", "reflect-sign", "back-specular", "eye-origin",
    "shininess-fraction", "flipped-v", "unlit-texture", "double-gamma"};

std::string_view mistakeName(Mistake m);
std::optional<Mistake> parseMistake(std::string_view name);

// What a student reads about a mistake: what it is, the line of the sheet (or of LIGHTING.md
// for the later stages) it concerns, and what to change.
struct MistakeText {
    std::string_view what;
    std::string_view sheet;
    std::string_view fix;
    std::string_view look = {};  // where in the program to look: what tells it from another that draws the same
};
const MistakeText& mistakeText(Mistake m);

// The gamma a `gamma` mistake draws where the scene has none.
constexpr float MISTAKEN_GAMMA = 2.2f;

// How the renderer draws a state, its mistake applied: `state` is the state with what the mistake
// changes in it (terms, two-sided, gamma), the matrices and the eye those of the lighting's space
// (world space, or eye space for eye-space), and the shader's own changes.
struct MistakenView {
    glm::mat4 model{1.0f};          // object to world: the positions on the screen
    glm::mat4 lightingModel{1.0f};  // object to the space the lighting is done in (vPosition)
    glm::mat3 normalMatrix{1.0f};   // object normals to that space (vNormal)
    glm::vec3 eye{5, 5, 5};         // the eye in that space
    bool lightSign = false, noRenormalize = false, reflectSign = false, backSpecular = false;
    bool flippedV = false, unlitTexture = false;  // the maps' mistakes (lit.frag: FLIPPED_V, UNLIT_TEXTURE)
    float textureGamma = 1.0f;  // what the maps' texels are linearised by (the gamma's; double-gamma's 1)
};
// The state a mistake draws (terms, two-sided, gamma changed; the mistake kept in it).
SceneState mistakenState(const SceneState& s);
MistakenView mistakenView(const SceneState& s);

// The reverse of the radians mistake: radians converted a second time, so a rotation of
// rot * pi / 180 degrees. Returns the rotations (x, y) in degrees that draw it correctly.
std::pair<float, float> radiansTwice(const SceneState& s);

}  // namespace lightlab::core
