#include "render/Renderer.h"

#include "core/Shapes.h"
#include "render/OrnamentShader.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <span>
#include <string_view>
#include <vector>

namespace lightlab::render {

namespace {

// The uniforms of the lit programs, by position in litUniforms() (the ornament's parameters are
// constants of its own program). Kept consistent with shaders/lit.vert, lit.frag, lighting.glsl.
enum LitUniform : std::size_t {
    PROJECTION,
    MODEL_VIEW,
    NORMAL_MATRIX,
    MODEL,
    LIGHT_COUNT,
    EYE,
    DIFFUSE_WEIGHT,
    SPECULAR_STRENGTH,
    SHININESS,
    INVERSE_GAMMA,
    LIGHTS  // then Lights[i].<field> for each light i and field, LIGHT_FIELDS per light
};
constexpr std::string_view SCALAR_UNIFORMS[LIGHTS] = {
    "projectionMatrix", "modelViewMatrix",  "normalMatrix", "modelMatrix", "LightCount", "Eye",
    "DiffuseWeight",    "SpecularStrength", "Shininess",    "InverseGamma"};
enum LightField : std::size_t { COLOR, AMBIENT, SOURCE, ATTENUATION, AXIS, SPOT, LIGHT_FIELDS };
constexpr std::string_view LIGHT_FIELD_NAMES[LIGHT_FIELDS] = {"color",       "ambient", "source",
                                                              "attenuation", "axis",    "spot"};

constexpr std::size_t lightUniform(std::size_t light, LightField field) {
    return LIGHTS + light * LIGHT_FIELDS + field;
}

// Every name, "Lights[3].axis" included, built once for the process and looked up once per program.
std::span<const std::string_view> litUniforms() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n(std::begin(SCALAR_UNIFORMS), std::end(SCALAR_UNIFORMS));
        for (int i = 0; i < core::MAX_LIGHTS; ++i)
            for (std::string_view field : LIGHT_FIELD_NAMES)
                n.push_back("Lights[" + std::to_string(i) + "]." + std::string(field));
        return n;
    }();
    static const std::vector<std::string_view> views(names.begin(), names.end());
    return views;
}

constexpr std::string_view UNLIT_UNIFORMS[] = {"projectionMatrix", "modelViewMatrix"};

// normalize(x), or 0 for a zero vector (as the reference). A vector already of unit length to
// float precision is passed on as it is: the sheet's light direction then reaches the shader
// with the bits it always had, and its pictures stay the same.
glm::vec3 unitVector(glm::vec3 x) {
    const double length = glm::length(glm::dvec3(x));
    if (std::abs(length - 1.0) < 1e-6) return x;
    return length > 0.0 ? glm::vec3(glm::dvec3(x) / length) : glm::vec3(0.0f);
}

double cosDegrees(float degrees) { return std::cos(double(degrees) * std::numbers::pi / 180.0); }

// What lighting.glsl's Lights[i] holds for a light (see its header).
struct LightUniforms {
    glm::vec3 color{0.0f};
    float ambient = 0.0f;
    glm::vec4 source{0.0f};
    glm::vec3 attenuation{1, 0, 0}, axis{0.0f};
    glm::vec3 spot{-2, 1, 0};  // spot_i = clamp((c + 2) * 1, 0, 1) = 1 for every c in [-1, 1]
};

LightUniforms lightUniforms(const core::LightSource& light, bool ambientTerm) {
    LightUniforms u;
    u.color = light.color;
    u.ambient = ambientTerm ? light.ambient : 0.0f;
    if (light.kind == core::LightKind::Directional) {
        u.source = glm::vec4(-unitVector(light.direction), 0.0f);
        return u;
    }
    u.source = glm::vec4(light.position, 1.0f);
    u.attenuation = light.attenuation;
    if (light.kind == core::LightKind::Spot) {
        u.axis = -unitVector(light.direction);
        const double cosOuter = cosDegrees(light.outerDegrees);
        const bool hard = light.innerDegrees == light.outerDegrees;
        // cos of the angles on the CPU, and the division as a factor: no trigonometry per fragment.
        u.spot = {float(cosOuter), hard ? 0.0f : float(1.0 / (cosDegrees(light.innerDegrees) - cosOuter)),
                  hard ? 1.0f : 0.0f};
    }
    return u;
}

}  // namespace

Renderer::Renderer()
    : mUnlit({"locations.glsl", "unlit.vert"}, {"unlit.frag"}, UNLIT_UNIFORMS),
      mAxes(core::makeAxes(core::AXES_LENGTH)) {
    litProgram(variant(core::SceneState{}));  // the default: a broken shader fails at once, not at the first frame
}

std::string Renderer::contextDescription() {
    auto text = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "?");
    };
    return text(GL_RENDERER) + " / " + text(GL_VERSION);
}

void Renderer::prepareObject(const core::SceneState& state) {
    const core::MeshParams params = core::meshParams(state);
    if (mObject && params == mObjectParams) return;
    mObject.emplace(core::makeObjectMesh(params));
    mObjectParams = params;
}

std::size_t Renderer::variant(const core::SceneState& state) {
    bool directional = true;
    for (const core::LightSource& light : state.lights)
        directional = directional && light.kind == core::LightKind::Directional;
    const bool specular = state.specular > 0.0f && state.effectiveTerms().specular;
    const bool blinn = specular && state.specularModel == core::SpecularModel::BlinnPhong;
    const bool sheet = directional && !specular && state.lights.size() == 1;
    return std::size_t(state.gamma != 1.0f) | std::size_t(state.shading == core::Shading::Vertex) << 1 |
           std::size_t(directional) << 2 | std::size_t(specular) << 3 | std::size_t(blinn) << 4 |
           std::size_t(state.twoSided) << 5 | std::size_t(sheet) << 6;
}

namespace {
// The lit program of a variant (Renderer::variant's bits): GAMMA, GOURAUD, DIRECTIONAL, SPECULAR,
// BLINN_PHONG, TWO_SIDED, SHEET;
// ORNAMENT with the pattern's ornamentColor() appended.
ShaderProgram litVariant(std::size_t variant, std::string_view ornamentSource) {
    std::array<std::string_view, 8> defines;
    std::size_t count = 0;
    if (!ornamentSource.empty()) defines[count++] = "ORNAMENT";
    if (variant & 1) defines[count++] = "GAMMA";
    if (variant & 2) defines[count++] = "GOURAUD";
    if (variant & 4) defines[count++] = "DIRECTIONAL";
    if (variant & 8) defines[count++] = "SPECULAR";
    if (variant & 16) defines[count++] = "BLINN_PHONG";
    if (variant & 32) defines[count++] = "TWO_SIDED";
    if (variant & 64) defines[count++] = "SHEET";
    const std::span<const std::string_view> used(defines.data(), count);
    if (ornamentSource.empty())
        return ShaderProgram({"locations.glsl", "lighting.glsl", "lit.vert"}, {"lighting.glsl", "lit.frag"},
                             litUniforms(), used);
    return ShaderProgram({"locations.glsl", "lighting.glsl", "lit.vert"},
                         {"ornament.glsl", "lighting.glsl", "lit.frag"}, litUniforms(), used, ornamentSource);
}
}  // namespace

const ShaderProgram& Renderer::litProgram(std::size_t variant) {
    std::optional<ShaderProgram>& program = mLit[variant];
    if (!program) program.emplace(litVariant(variant, {}));
    return *program;
}

const ShaderProgram& Renderer::ornamentProgram(std::size_t variant, const core::Ornament& ornament, double length) {
    OrnamentProgram& o = mLitOrnament[variant];
    if (!o.program || !(*o.ornament == ornament) || length != o.length) {
        // A new pattern: a program of its own, with the motifs as constants (built once, not per frame).
        o.program.emplace(litVariant(variant, ornamentShaderSource(ornament, float(length))));
        o.ornament = ornament;
        o.length = length;
    }
    return *o.program;
}

void Renderer::setLighting(const ShaderProgram& p, const core::SceneState& state) {
    const core::Terms terms = state.effectiveTerms();
    // In the state's order, as the reference sums (one loop in the shader serves every kind).
    const std::size_t count = std::min(state.lights.size(), std::size_t(core::MAX_LIGHTS));
    for (std::size_t i = 0; i < count; ++i) {
        const LightUniforms u = lightUniforms(state.lights[i], terms.ambient);
        p.setAt(lightUniform(i, COLOR), u.color);
        p.setAt(lightUniform(i, AMBIENT), u.ambient);
        p.setAt(lightUniform(i, SOURCE), u.source);
        p.setAt(lightUniform(i, ATTENUATION), u.attenuation);
        p.setAt(lightUniform(i, AXIS), u.axis);
        p.setAt(lightUniform(i, SPOT), u.spot);
    }
    p.setAt(LIGHT_COUNT, int(count));
    p.setAt(EYE, state.eye);
    p.setAt(DIFFUSE_WEIGHT, terms.diffuse ? 1.0f : 0.0f);
    p.setAt(SPECULAR_STRENGTH, terms.specular ? state.specular : 0.0f);
    p.setAt(SHININESS, state.shininess);
    p.setAt(INVERSE_GAMMA, 1.0f / state.gamma);
}

void Renderer::render(const core::SceneState& state, int width, int height) {
    prepareObject(state);

    glViewport(0, 0, width, height);
    glClearColor(state.background.r, state.background.g, state.background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);  // every object is closed and winds counter-clockwise outward
    glDisable(GL_DITHER);    // exact 8-bit values, the same on every run

    const glm::mat4 projection = core::projectionMatrix(width, height, state.zoom);
    const glm::mat4 view = core::viewMatrix(state.eye);
    const glm::mat4 model = core::modelMatrix(state);

    const core::Ornament* ornament = state.ornament();
    const ShaderProgram& lit =
        ornament ? ornamentProgram(variant(state), *ornament, state.objectLength()) : litProgram(variant(state));
    lit.use();
    lit.setAt(PROJECTION, projection);
    lit.setAt(MODEL_VIEW, view * model);
    lit.setAt(NORMAL_MATRIX, core::normalMatrix(model));
    lit.setAt(MODEL, model);
    setLighting(lit, state);
    mObject->draw();

    if (state.axes) {
        // The axes stand still in the world (the viewer's frame) while the object turns.
        mUnlit.use();
        mUnlit.set("projectionMatrix", projection);
        mUnlit.set("modelViewMatrix", view);
        mAxes.draw();
    }
    glUseProgram(0);
}

}  // namespace lightlab::render
