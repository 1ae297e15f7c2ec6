#include "render/Renderer.h"

#include "core/Gizmos.h"
#include "core/Shapes.h"
#include "render/OrnamentShader.h"
#include "core/LightSpec.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>
#include <optional>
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
    EYE,
    DIFFUSE_WEIGHT,
    SPECULAR_STRENGTH,
    SHININESS,
    INVERSE_GAMMA,
    AMBIENT_COLOR,
    DIFFUSE_COLOR,
    SPECULAR_COLOR,
    EMISSION,
    TEXTURE_REPEAT,
    EMISSION_MAP_WEIGHT,
    DIFFUSE_MAP,
    SPECULAR_MAP,
    EMISSION_MAP,
    LIGHTS  // then Lights[i].<field> for each light i and field, LIGHT_FIELDS per light
};
constexpr std::string_view SCALAR_UNIFORMS[LIGHTS] = {
    "projectionMatrix", "modelViewMatrix", "normalMatrix", "modelMatrix",
    "Eye",              "DiffuseWeight",   "SpecularStrength", "Shininess", "InverseGamma",
    "AmbientColor",     "DiffuseColor",    "SpecularColor",    "Emission",
    "TextureRepeat",    "EmissionMapWeight", "DiffuseMap",     "SpecularMap",   "EmissionMap"};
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

constexpr std::string_view UNLIT_UNIFORMS[] = {"projectionMatrix", "modelViewMatrix", "colorScale"};
constexpr float NORMAL_LINE_LENGTH = 0.15f;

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
    glm::vec3 source{0.0f};
    glm::vec3 attenuation{1, 0, 0}, axis{0.0f};
    glm::vec2 spot{0.0f};
};

// A light's kind as the program writes it in (lighting.glsl's LIGHT_<KIND>).
enum class ProgramLight : std::uint32_t { Directional, Point, Spot, HardSpot };
constexpr std::string_view PROGRAM_LIGHT_MACROS[] = {"LIGHT_DIRECTIONAL", "LIGHT_POINT", "LIGHT_SPOT",
                                                     "LIGHT_HARD_SPOT"};
ProgramLight programLight(const core::LightSource& light) {
    switch (light.kind) {
    case core::LightKind::Directional: return ProgramLight::Directional;
    case core::LightKind::Point: return ProgramLight::Point;
    case core::LightKind::Spot: break;
    }
    return light.innerDegrees == light.outerDegrees ? ProgramLight::HardSpot : ProgramLight::Spot;
}
constexpr std::uint32_t KEY_FLAGS = 19, KEY_COUNT_BITS = 4, KEY_LIGHTS = KEY_FLAGS + KEY_COUNT_BITS;

LightUniforms lightUniforms(const core::LightSource& light, bool ambientTerm) {
    LightUniforms u;
    u.color = light.color;
    u.ambient = ambientTerm ? light.ambient : 0.0f;
    if (light.kind == core::LightKind::Directional) {
        u.source = -unitVector(light.direction);
        return u;
    }
    u.source = light.position;
    u.attenuation = light.attenuation;
    if (light.kind == core::LightKind::Spot) {
        u.axis = -unitVector(light.direction);
        const double cosOuter = cosDegrees(light.outerDegrees);
        const bool hard = light.innerDegrees == light.outerDegrees;
        // cos of the angles on the CPU, and the division as a factor: no trigonometry per fragment.
        u.spot = {float(cosOuter), hard ? 0.0f : float(1.0 / (cosDegrees(light.innerDegrees) - cosOuter))};
    }
    return u;
}

}  // namespace

Renderer::Renderer()
    : mUnlit({"locations.glsl", "unlit.vert"}, {"unlit.frag"}, UNLIT_UNIFORMS),
      mAxes(core::makeAxes(core::AXES_LENGTH)), mAxesOnLight(core::makeAxes(core::AXES_LENGTH, true)) {
    litProgram(programKey(core::SceneState{}, core::mistakenView(core::SceneState{})));  // the default: a broken shader fails at once, not at the first frame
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
    const core::Mesh mesh = core::makeObjectMesh(params);
    mObject.emplace(mesh);
    mObjectMin = glm::vec3(1e30f);
    mObjectMax = glm::vec3(-1e30f);
    for (const core::Vertex& v : mesh.vertices) {
        mObjectMin = glm::min(mObjectMin, v.position);
        mObjectMax = glm::max(mObjectMax, v.position);
    }
    mNormals.reset();
    mObjectParams = params;
}

Renderer::ProgramKey Renderer::programKey(const core::SceneState& state, const core::MistakenView& mistaken) {
    const std::size_t count = std::min(state.lights.size(), std::size_t(core::MAX_LIGHTS));
    bool directional = true;
    ProgramKey layout = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const ProgramLight kind = programLight(state.lights[i]);
        directional = directional && kind == ProgramLight::Directional;
        layout |= ProgramKey(kind) << (2 * i);
    }
    const bool specular = state.hasSpecular();
    const bool blinn = specular && state.specularModel == core::SpecularModel::BlinnPhong;
    const bool material = state.hasMaterial();
    const bool sheet = directional && !specular && count == 1 && !material;
    const bool smoothOrnament = state.ornament() && state.ornamentEdges == core::OrnamentEdges::Smooth;
    // A mistake's own arithmetic (core::MistakenView), where it can show: the reflected vector's
    // sign and the back faces' highlight only with a Phong highlight.
    const bool phong = specular && !blinn;
    return ProgramKey(state.gamma != 1.0f) | ProgramKey(state.shading == core::Shading::Vertex) << 1 |
           ProgramKey(specular) << 2 | ProgramKey(blinn) << 3 | ProgramKey(state.twoSided) << 4 |
           ProgramKey(sheet) << 5 | ProgramKey(smoothOrnament) << 6 | ProgramKey(mistaken.lightSign) << 7 |
           ProgramKey(mistaken.noRenormalize) << 8 | ProgramKey(phong && mistaken.reflectSign) << 9 |
           ProgramKey(specular && mistaken.backSpecular) << 10 | ProgramKey(material) << 11 |
           ProgramKey(bool(state.textures.diffuse)) << 12 | ProgramKey(bool(state.textures.specular)) << 13 |
           ProgramKey(bool(state.textures.emission)) << 14 | ProgramKey(state.textures.any() && mistaken.flippedV) << 15 |
           ProgramKey(bool(state.textures.diffuse) && mistaken.unlitTexture) << 16 |
           ProgramKey(material && !state.effectiveAmbientColor()) << 17 |
           ProgramKey(material && !state.effectiveDiffuseColor()) << 18 |
           ProgramKey(count) << KEY_FLAGS | layout << KEY_LIGHTS;
}

namespace {
// The lit program of a key (Renderer::programKey's bits): GAMMA, GOURAUD, SPECULAR, BLINN_PHONG,
// TWO_SIDED, SHEET, and LIGHTS as "LIGHT_POINT(0) LIGHT_SPOT(1) ..."; ORNAMENT with the
// pattern's ornamentColor() appended.
ShaderProgram litVariant(std::uint64_t key, std::string_view ornamentSource) {
    constexpr std::string_view FLAGS[KEY_FLAGS] = {"GAMMA",          "GOURAUD",      "SPECULAR",     "BLINN_PHONG",
                                                   "TWO_SIDED",      "SHEET",        "SMOOTH_ORNAMENT", "LIGHT_SIGN",
                                                   "NO_RENORMALIZE", "REFLECT_SIGN", "BACK_SPECULAR", "MATERIAL",
                                                   "DIFFUSE_MAP",    "SPECULAR_MAP", "EMISSION_MAP", "FLIPPED_V",
                                                   "UNLIT_TEXTURE",  "AMBIENT_CM",   "DIFFUSE_CM"};
    std::array<std::string_view, KEY_FLAGS + 2> defines;
    std::size_t count = 0;
    if (!ornamentSource.empty()) defines[count++] = "ORNAMENT";
    for (std::uint32_t bit = 0; bit < KEY_FLAGS; ++bit)
        if (key >> bit & 1) defines[count++] = FLAGS[bit];
    std::string lights = "LIGHTS";
    const std::uint64_t lightCount = key >> KEY_FLAGS & ((1u << KEY_COUNT_BITS) - 1);
    for (std::uint64_t i = 0; i < lightCount; ++i) {
        lights += ' ';
        lights += PROGRAM_LIGHT_MACROS[key >> (KEY_LIGHTS + 2 * i) & 3];
        lights += '(';
        lights += char('0' + i);
        lights += ')';
    }
    defines[count++] = lights;
    const std::span<const std::string_view> used(defines.data(), count);
    if (ornamentSource.empty())
        return ShaderProgram({"locations.glsl", "lighting.glsl", "lit.vert"}, {"lighting.glsl", "lit.frag"},
                             litUniforms(), used);
    return ShaderProgram({"locations.glsl", "lighting.glsl", "lit.vert"},
                         {"ornament.glsl", "lighting.glsl", "lit.frag"}, litUniforms(), used, ornamentSource);
}
}  // namespace

const ShaderProgram& Renderer::litProgram(ProgramKey key) {
    auto found = mLit.find(key);
    if (found == mLit.end()) found = mLit.emplace(key, litVariant(key, {})).first;
    return found->second;
}

const ShaderProgram& Renderer::ornamentProgram(ProgramKey key, const core::Ornament& ornament, double length) {
    OrnamentProgram& o = mLitOrnament[key];
    if (!o.program || !(*o.ornament == ornament) || length != o.length) {
        // A new pattern: a program of its own, with the motifs as constants (built once, not per frame).
        o.program.emplace(litVariant(key, ornamentShaderSource(ornament, float(length))));
        o.ornament = ornament;
        o.length = length;
    }
    return *o.program;
}

void Renderer::setLighting(const ShaderProgram& p, const core::SceneState& state, glm::vec3 eye) {
    const core::Terms terms = state.effectiveTerms();
    // In the state's order, as the reference sums (and as programKey wrote the kinds).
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
    p.setAt(EYE, eye);
    p.setAt(DIFFUSE_WEIGHT, terms.diffuse ? 1.0f : 0.0f);
    p.setAt(SPECULAR_STRENGTH, terms.specular ? state.specular : 0.0f);
    p.setAt(SHININESS, state.shininess);
    p.setAt(INVERSE_GAMMA, 1.0f / state.gamma);
    if (!state.hasMaterial()) return;
    const auto ka = state.effectiveAmbientColor(), kd = state.effectiveDiffuseColor();
    p.setAt(AMBIENT_COLOR, ka.value_or(glm::vec3(0.0f)));  // C_m where not given (the program's AMBIENT_CM)
    p.setAt(DIFFUSE_COLOR, kd.value_or(glm::vec3(0.0f)));
    p.setAt(SPECULAR_COLOR, terms.specular ? state.effectiveSpecularColor() : glm::vec3(0.0f));
    p.setAt(EMISSION, terms.emission ? state.emission : glm::vec3(0.0f));
    if (!state.textures.any()) return;
    p.setAt(TEXTURE_REPEAT, state.textures.repeat);
    p.setAt(EMISSION_MAP_WEIGHT, terms.emission ? 1.0f : 0.0f);
    p.setAt(DIFFUSE_MAP, 0);
    p.setAt(SPECULAR_MAP, 1);
    p.setAt(EMISSION_MAP, 2);
}

DrawnRegion Renderer::screenRegion(const core::SceneState& state, const core::FrameView& frame, int width, int height,
                                   std::span<const glm::vec3> alsoDrawn) const {
    const glm::mat4 toClip = frame.toClip();
    const glm::mat4 objectToClip = toClip * frame.mistaken.model;
    glm::vec2 lo(1e30f), hi(-1e30f);
    bool behind = false;
    const auto add = [&](const glm::mat4& m, glm::vec3 p) {
        const glm::vec4 c = m * glm::vec4(p, 1.0f);
        if (c.w < 1e-3f) {
            behind = true;
            return;
        }
        const glm::vec2 ndc = glm::vec2(c) / c.w;
        lo = glm::min(lo, ndc);
        hi = glm::max(hi, ndc);
    };
    const glm::vec3 grow(state.showNormals ? NORMAL_LINE_LENGTH : 0.0f);
    for (int corner = 0; corner < 8; ++corner)
        add(objectToClip, glm::vec3(corner & 1 ? mObjectMax.x + grow.x : mObjectMin.x - grow.x,
                                    corner & 2 ? mObjectMax.y + grow.y : mObjectMin.y - grow.y,
                                    corner & 4 ? mObjectMax.z + grow.z : mObjectMin.z - grow.z));
    if (state.axes)
        for (glm::vec3 p : {glm::vec3(0.0f), glm::vec3(core::AXES_LENGTH, 0, 0), glm::vec3(0, core::AXES_LENGTH, 0),
                            glm::vec3(0, 0, core::AXES_LENGTH)})
            add(toClip, p);
    for (glm::vec3 p : alsoDrawn) add(toClip, p);
    DrawnRegion region{0, 0, width, height, glm::vec4(state.background, state.transparentBackground ? 0.0f : 1.0f)};
    if (behind || lo.x > hi.x) return region;
    // A margin: a multisampled edge reaches into the pixel it ends in, a figure's wide lines and
    // their outlines a few pixels further (drawOverlay).
    const int margin = 4 + height / 300 + int(std::ceil(std::max(state.pictureLineWidth(), state.figureLineWidth())));
    const int x0 = std::max(0, int(std::floor((lo.x * 0.5f + 0.5f) * float(width))) - margin);
    const int y0 = std::max(0, int(std::floor((lo.y * 0.5f + 0.5f) * float(height))) - margin);
    const int x1 = std::min(width, int(std::ceil((hi.x * 0.5f + 0.5f) * float(width))) + margin);
    const int y1 = std::min(height, int(std::ceil((hi.y * 0.5f + 0.5f) * float(height))) + margin);
    region.x = std::min(x0, width);
    region.y = std::min(y0, height);
    region.width = std::max(0, x1 - region.x);
    region.height = std::max(0, y1 - region.y);
    return region;
}

void Renderer::render(const core::SceneState& given, int width, int height, std::span<const glm::vec3> alsoDrawn) {
    // A mistake drawn on purpose changes parts of the state and the lighting's matrices (the copy
    // only then: a frame allocates nothing).
    std::optional<core::SceneState> withMistake;
    if (given.mistake != core::Mistake::None) withMistake = core::mistakenState(given);
    const core::SceneState& state = withMistake ? *withMistake : given;
    const core::FrameView frame = core::frameView(state, width, height);  // once a frame, handed down
    const core::MistakenView& mistaken = frame.mistaken;
    prepareObject(state);

    glViewport(0, 0, width, height);
    glClearColor(state.background.r, state.background.g, state.background.b, state.transparentBackground ? 0.0f : 1.0f);
    GLint samples = 0;
    glGetIntegerv(GL_SAMPLES, &samples);  // the bound draw framebuffer's
    mDrawnRegion.reset();
    if (samples > 1) {
        // Samples cost memory bandwidth per pixel (llvmpipe clears and resolves them at a quarter
        // of the speed of a frame): only where the scene can draw, the rest is the clear colour.
        mDrawnRegion = screenRegion(state, frame, width, height, alsoDrawn);
        glEnable(GL_SCISSOR_TEST);
        glScissor(mDrawnRegion->x, mDrawnRegion->y, mDrawnRegion->width, mDrawnRegion->height);
    }
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);  // every object is closed and winds counter-clockwise outward
    glDisable(GL_DITHER);    // exact 8-bit values, the same on every run

    const glm::mat4& projection = frame.projection;
    const glm::mat4& view = frame.view;
    const glm::mat4 model = mistaken.model;

    const core::Ornament* ornament = state.ornament();
    const ProgramKey key = programKey(state, mistaken);
    const ShaderProgram& lit = ornament ? ornamentProgram(key, *ornament, state.objectLength()) : litProgram(key);
    lit.use();
    lit.setAt(PROJECTION, projection);
    lit.setAt(MODEL_VIEW, view * model);
    lit.setAt(NORMAL_MATRIX, mistaken.normalMatrix);
    lit.setAt(MODEL, mistaken.lightingModel);
    setLighting(lit, state, mistaken.eye);
    const core::TextureMap* maps[3] = {&state.textures.diffuse, &state.textures.specular, &state.textures.emission};
    // Each prepared on unit 0 first (an upload binds there), then all bound to their units.
    for (int unit = 0; unit < 3; ++unit)
        if (*maps[unit]) mMaps[unit].prepare(*maps[unit], state.textures.filter, state.textures.wrap, mistaken.textureGamma);
    for (int unit = 0; unit < 3; ++unit)
        if (*maps[unit]) mMaps[unit].bind(unit);
    mObject->draw();

    const float lineRadius = std::max(0.0f, 0.5f * state.pictureLineWidth() - 0.5f);  // 0: one pixel
    if (state.showNormals) {
        // Normals of the object's own mesh, turning with it, hidden behind it where it hides them.
        if (!mNormals) mNormals.emplace(core::normalLines(core::makeObjectMesh(mObjectParams), NORMAL_LINE_LENGTH));
        mUnlit.use();
        mUnlit.set("colorScale", 1.0f);
        mUnlit.set("modelViewMatrix", view * model);
        wideLines(*mNormals, projection, width, height, lineRadius);
    }
    if (state.axes) {
        // The axes stand still in the world (the viewer's frame) while the object turns; on a
        // light background in darker colours (a pure green vanishes on white).
        const bool light = !state.transparentBackground && core::luminance(state.background) > 0.5f;
        mUnlit.use();
        mUnlit.set("colorScale", 1.0f);
        mUnlit.set("modelViewMatrix", view);
        wideLines(light ? mAxesOnLight : mAxes, projection, width, height, lineRadius);
    }
    glUseProgram(0);
    glDisable(GL_SCISSOR_TEST);
}

void Renderer::wideLines(const GpuMesh& lines, const glm::mat4& projection, int width, int height, float radius,
                         float skipWithin) {
    const int reach = int(std::floor(radius));
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
            const float d2 = float(dx * dx + dy * dy);
            if (d2 > radius * radius + 0.01f || (skipWithin >= 0.0f && d2 <= skipWithin * skipWithin + 0.01f)) continue;
            if (dx == 0 && dy == 0) {
                mUnlit.set("projectionMatrix", projection);  // the one-pixel line, exactly as it always was
            } else {
                const glm::vec3 shift(2.0f * float(dx) / float(width), 2.0f * float(dy) / float(height), 0.0f);
                mUnlit.set("projectionMatrix", glm::translate(glm::mat4(1.0f), shift) * projection);
            }
            lines.draw();
        }
}

void Renderer::drawImage(const core::Image& image, int framebufferHeight, int x0, int top) {
    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    ++mImageCalls;
    // All the textures at the first image (each bound once: a name is an object from then on),
    // so that the number of GL objects stays as it is after.
    if (mImages.empty()) {
        mImages.resize(KEPT_IMAGES);
        for (const UploadedImage& u : mImages) {
            glBindTexture(GL_TEXTURE_2D, u.texture.id());
            glBindFramebuffer(GL_READ_FRAMEBUFFER, u.framebuffer.id());
        }
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    auto found = std::find_if(mImages.begin(), mImages.end(), [&](const UploadedImage& u) {
        return u.used > 0 && u.image.width == image.width && u.image.height == image.height && u.image.pixels == image.pixels;
    });
    if (found == mImages.end()) {  // an unused one, or the least recently used, uploaded again
        found = std::min_element(mImages.begin(), mImages.end(),
                                 [](const UploadedImage& a, const UploadedImage& b) { return a.used < b.used; });
        found->image = image;
        glBindTexture(GL_TEXTURE_2D, found->texture.id());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        // Rows top to bottom, as the image stores them: uploaded as they are, the texture is
        // upside down for GL, so the blit turns it back.
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     image.pixels.data());
        glBindTexture(GL_TEXTURE_2D, 0);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, found->framebuffer.id());
        glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, found->texture.id(), 0);
    }
    found->used = mImageCalls;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, found->framebuffer.id());
    glBlitFramebuffer(0, 0, image.width, image.height, x0, framebufferHeight - top, x0 + image.width,
                      framebufferHeight - top - image.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(target));
}

void Renderer::drawOverlay(const GpuMesh& lines, const core::SceneState& state, int width, int height, float lineWidth,
                           int x0) {
    glViewport(x0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    mUnlit.use();
    mUnlit.set("modelViewMatrix", core::viewMatrix(state.eye));
    const glm::mat4 projection = core::projectionMatrix(width, height, state.zoom);
    // A wider line over a black outline one pixel wider (its offsets that the line's own cover
    // left out: drawn over anyway).
    const float radius = std::max(0.0f, 0.5f * lineWidth - 0.5f);
    if (lineWidth > 1.0f) {
        mUnlit.set("colorScale", 0.0f);
        wideLines(lines, projection, width, height, 0.5f * lineWidth + 1.0f, radius);
    }
    mUnlit.set("colorScale", 1.0f);
    wideLines(lines, projection, width, height, radius);
    glUseProgram(0);
    glEnable(GL_DEPTH_TEST);
}

}  // namespace lightlab::render
