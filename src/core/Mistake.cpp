#include "core/Mistake.h"

#include "core/SceneState.h"
#include "core/Translate.h"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

namespace lightlab::core {

namespace {

constexpr MistakeText TEXTS[MISTAKES] = {
    {N_("no mistake"), "", ""},
    {N_("the normals are not turned with the object: the vertex shader passes the normal attribute on as it is, so "
        "each face is lit as if the cube had not turned"),
     N_("sheet 1.2, eq. 5: normalMatrix = transpose(inverse(mTransform)), and in the vertex shader vNormal = normalMatrix "
        "* normal"),
     N_("set the normalMatrix uniform from mTransform each frame and multiply the normal by it in the vertex shader"),
     N_("the vertex shader's vNormal = ... line, and where the normalMatrix uniform is set")},
    {N_("the light's direction has the wrong sign: dot(n, L) instead of dot(n, -L), so the faces turned away from the "
        "light are lit and those facing it are dark"),
     N_("sheet 1.2, eq. 3: A_d = max(0, dot(normalize(n), -L)); L = LightDirection is where the light travels, -L points "
        "to the light"),
     N_("write dot(normalize(vNormal), -LightDirection)"),
     N_("the dot product in the fragment shader: the sign in front of LightDirection")},
    {N_("the lighting is done in eye space while the light stays in world space: the light turns with the camera"),
     N_("sheet 1.2: normalMatrix = transpose(inverse(mTransform)) is built from mTransform alone (the model), not from "
        "the model-view, so that n and LightDirection are both in world space"),
     N_("build the normal matrix from mTransform, not from view * mTransform (or turn LightDirection into eye space "
        "as well)"),
     N_("where the normal matrix is built: from mTransform, or from the model-view")},
    {N_("the interpolated normal is not normalised again in the fragment shader: between the vertices it is shorter "
        "than 1, so the surface is darker there (a pattern of the mesh's faces shows)"),
     N_("sheet 1.2, eq. 3: A_d = max(0, dot(normalize(n), -L)): normalize(n) in the fragment shader"),
     N_("write normalize(vNormal) in the fragment shader, not vNormal"),
     N_("the fragment shader: normalize(vNormal) before the dot product")},
    {N_("abs where max was meant, or the reverse: with abs a face turned away from the light is lit as brightly as "
        "one facing it; with max it is dark"),
     N_("sheet 1.2, eq. 3 writes |A_d|, the shader max(0, A_d): one-sided max is lightlab's default (--two-sided for "
        "|A_d|)"),
     N_("use max(0.0, dot(...)) (or, if you meant |A_d|, check with --two-sided)"),
     N_("the fragment shader: max(0.0, ...) or abs(...) around the dot product")},
    {N_("the ambient term is left out: what the light does not reach is black"),
     N_("sheet 1.1, eq. 1-2 and 1.2, eq. 3: C_f = C_m * C_l * (A_l + A_d), with A_l = LightAmbient inside the bracket"),
     N_("add LightAmbient to A_d (and check that the LightAmbient uniform is set)"),
     N_("the fragment shader's sum: LightAmbient inside the bracket, and where its uniform is set")},
    {N_("only the ambient term is drawn: every face has the same colour, as if the diffuse term were 0"),
     N_("sheet 1.2, eq. 3: C_f = C_m * C_l * (A_l + A_d), A_d = max(0, dot(normalize(n), -L))"),
     N_("add A_d (and check that the normal attribute, location 2, and LightDirection reach the shader)"),
     N_("the fragment shader's sum, and the normal attribute's location (2) in glVertexAttribPointer")},
    {N_("the normals point into the object: the cross product is taken the wrong way round, so faces are lit from "
        "inside"),
     N_("sheet 1.3-1.4, eq. 7-10: U = A - B, V = B - C, N = U x V, for the vertices in counter-clockwise order seen from "
        "outside"),
     N_("swap the operands of the cross product (V x U is -N), or take the vertices in the other order"),
     N_("where the normals are made: the cross product's order (U x V, not V x U), or the signs of the normals your SetNormal calls give")},
    {N_("the angles are in the wrong unit: degrees given where radians are expected (or converted to radians twice), "
        "so the object is turned by another angle"),
     N_("sheet 1.1: mTransform = rotate(I, rot_x, X) * rotate(.., rot_y, Y); glm::rotate takes radians"),
     N_("pass glm::radians(rot_x) to glm::rotate, converting once"),
     N_("the glm::rotate calls: glm::radians(...) once around each angle")},
    {N_("the two rotations are multiplied the other way round"),
     N_("sheet 1.1: mTransform = rotate(I, rot_x, X) * rotate(.., rot_y, Y), the rotation about X on the left"),
     N_("write rotate(rotate(I, rot_x, X), rot_y, Y): X first, then Y, as the sheet does"),
     N_("the order of the two rotate calls that make mTransform")},
    {N_("a gamma correction is applied where none is meant (or the scene's is left out): the colours are lighter (or "
        "darker) than the equations give"),
     N_("the conventions (docs/lab.md): the output colour is written clamped, without gamma correction, unless the scene "
        "asks for one (--gamma)"),
     N_("remove the pow(color, 1/2.2) or GL_FRAMEBUFFER_SRGB (or apply the scene's --gamma)"),
     N_("the end of the fragment shader (a pow) and glEnable(GL_FRAMEBUFFER_SRGB)")},
    {N_("the reflected vector has the wrong sign: reflect(l, n) instead of reflect(-l, n), so the highlight is where "
        "the light would not mirror to the eye"),
     N_("LIGHTING.md, terms of one light: r = 2 dot(n, l) n - l, that is reflect(-l, n): reflect takes the incoming "
        "direction"),
     N_("write reflect(-l, n) (l points to the light; reflect wants the light's direction of travel)"),
     N_("the reflect call: its first argument")},
    {N_("a highlight is drawn on faces turned away from the light"),
     N_("LIGHTING.md, terms of one light: the specular term only where dot(n, l) > 0"),
     N_("add the specular term only where dot(n, l) > 0"),
     N_("the specular term's condition: dot(n, l) > 0")},
    {N_("the eye is taken at the origin of world space: v = normalize(-p) instead of normalize(e - p), so the highlight "
        "moves"),
     N_("LIGHTING.md: v = normalize(e - p), e the camera's position (5, 5, 5) in world space; (0, 0, 0) is the eye only "
        "in eye space"),
     N_("pass the camera's world position as a uniform and use it for v"),
     N_("the view vector v: the camera's position uniform")},
    {N_("the shininess is the table's fraction, not the exponent: the highlight spreads over the whole face"),
     N_("MATERIALS.md: a named material's exponent is the table's shininess, 128 times the fraction that teapots.c "
        "writes (GL_SHININESS = 128 * 0.4 for gold)"),
     N_("multiply the table's shininess by 128 before passing it to pow (or take the table's exponent column)"),
     N_("where the material's shininess uniform is set: the fraction or 128 times it")},
    {N_("the image is upside down on the surface: its top row is read at v = 1"),
     N_("MATERIALS.md, coordinates: the image's top-left texel is at (0, 0), v down; OpenGL's glTexImage2D takes the "
        "first row as t = 0, so an image uploaded as a PNG stores it must be read with v as given"),
     N_("flip the image's rows when uploading it, or use 1 - v consistently, not both or neither"),
     N_("the texture upload (stbi_set_flip_vertically_on_load) and the texture coordinates' v")},
    {N_("the texel is written as the colour: the lighting is left out, every face as bright as the image"),
     N_("MATERIALS.md, textures: a diffuse map replaces k_a and k_d by k_a * D and k_d * D; the sum is still lit"),
     N_("multiply the texel into the material's colours and keep the sum: C_f = k_e + sum C_i (k_a D A_i + k_d D d_i + ...)"),
     N_("the fragment shader's last line: fragColor = texture(...) alone")},
    {N_("the image is corrected twice: its texels are not linearised, and gamma is still applied to the output, so "
        "the image looks washed out"),
     N_("MATERIALS.md, gamma: where gamma != 1 each texel is linearised, T^gamma, before it is filtered (an sRGB "
        "texture format does it), so that the output's C^(1/gamma) gives the image's colours back"),
     N_("upload the image as GL_SRGB8_ALPHA8 (or raise the texel to gamma) when the output is gamma corrected"),
     N_("the texture's internal format (GL_RGBA8 or GL_SRGB8_ALPHA8) and the pow at the end of the fragment shader")},
};

// rotation-order's rotate(I, y, Y) * rotate(.., x, X), radians.
glm::mat4 rotationYThenX(float x, float y) {
    const glm::mat4 ry = glm::rotate(glm::mat4(1.0f), y, glm::vec3(0, 1, 0));
    return glm::rotate(ry, x, glm::vec3(1, 0, 0));
}

}  // namespace

std::string_view mistakeName(Mistake m) { return MISTAKE_NAMES[std::size_t(m)]; }

std::optional<Mistake> parseMistake(std::string_view name) {
    const auto at = std::find(MISTAKE_NAMES.begin(), MISTAKE_NAMES.end(), name);
    if (at == MISTAKE_NAMES.end()) return std::nullopt;
    return Mistake(at - MISTAKE_NAMES.begin());
}

const MistakeText& mistakeText(Mistake m) { return TEXTS[std::size_t(m)]; }

SceneState mistakenState(const SceneState& s) {
    SceneState out = s;
    switch (s.mistake) {
        case Mistake::AbsMax: out.twoSided = !s.twoSided; break;
        case Mistake::NoAmbient: out.terms.ambient = false; break;
        case Mistake::AmbientOnly: out.terms = Terms{s.terms.ambient, false, false}; break;
        case Mistake::Gamma:
            // The output's gamma added (or left out); the maps' texels linearised as the scene's own.
            out.gamma = s.gamma == 1.0f ? MISTAKEN_GAMMA : 1.0f;
            out.textures.texelGamma = s.gamma;
            break;
        case Mistake::ShininessFraction: out.shininess = s.shininess / 128.0f; break;
        case Mistake::DoubleGamma: out.textures.texelGamma = 1.0f; break;
        default: break;
    }
    return out;
}

MistakenView mistakenView(const SceneState& s) {
    MistakenView v;
    v.model = modelMatrix(s);
    if (s.mistake == Mistake::Radians) v.model = scaledModel(rotationMatrix(s.rotateX, s.rotateY), s.scale);
    if (s.mistake == Mistake::RotationOrder)
        v.model = scaledModel(rotationYThenX(glm::radians(s.rotateX), glm::radians(s.rotateY)), s.scale);
    v.lightingModel = v.model;
    // Unit length under the object's scale too (eq. 5's matrix divides by it; the shader normalises).
    v.normalMatrix = s.scale == 1.0f ? normalMatrix(v.model) : normalMatrix(v.model) * s.scale;
    v.eye = s.eye;
    v.textureGamma = s.textures.texelGamma.value_or(s.gamma);
    switch (s.mistake) {
        case Mistake::NormalMatrix: v.normalMatrix = glm::mat3(1.0f); break;
        case Mistake::InwardNormals: v.normalMatrix = -v.normalMatrix; break;
        case Mistake::EyeSpace: {
            const glm::mat4 view = viewMatrix(s.eye);
            v.lightingModel = view * v.model;
            v.normalMatrix = glm::mat3(view) * v.normalMatrix;
            v.eye = glm::vec3(0.0f);
            break;
        }
        case Mistake::EyeOrigin: v.eye = glm::vec3(0.0f); break;
        case Mistake::LightSign: v.lightSign = true; break;
        case Mistake::NoRenormalize: v.noRenormalize = true; break;
        case Mistake::ReflectSign: v.reflectSign = true; break;
        case Mistake::BackSpecular: v.backSpecular = true; break;
        case Mistake::FlippedV: v.flippedV = true; break;
        case Mistake::UnlitTexture: v.unlitTexture = true; break;
        default: break;
    }
    return v;
}

std::pair<float, float> radiansTwice(const SceneState& s) {
    constexpr double toRadians = std::numbers::pi / 180.0;
    return {float(double(s.rotateX) * toRadians), float(double(s.rotateY) * toRadians)};
}

}  // namespace lightlab::core
