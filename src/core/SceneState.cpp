#include "core/SceneState.h"

#include "core/Materials.h"
#include "core/Species.h"

#include "core/Shapes.h"
#include "core/Translate.h"

#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <stdexcept>

namespace lightlab::core {
namespace {

template <class Enum, std::size_t N>
std::optional<Enum> parseName(const std::array<std::string_view, N>& names, std::string_view text) {
    for (std::size_t i = 0; i < N; ++i)
        if (names[i] == text) return Enum(i);
    return std::nullopt;
}

}  // namespace

double EggParams::effectiveD4() const { return d4 ? *d4 : hugelschafferD4(length, breadth, shift); }

bool SceneState::isEgg() const {
    const ObjectKind o = effectiveObject();
    return o == ObjectKind::Hugelschaffer || o == ObjectKind::UniversalEgg || o == ObjectKind::Pisanka;
}

ObjectKind SceneState::effectiveObject() const {
    if (object) return *object;
    switch (stage) {
        case Stage::Ambient:
        case Stage::Diffuse:
        case Stage::Specular:
        case Stage::Point:
        case Stage::Spot: return ObjectKind::Cube;
        case Stage::Ellipsoid: return ObjectKind::Ellipsoid;
        case Stage::Pisanka: return ObjectKind::Pisanka;
        case Stage::Lights: return ObjectKind::UniversalEgg;
        case Stage::Material: return ObjectKind::Hugelschaffer;
        case Stage::Texture: return ObjectKind::Ellipsoid;
    }
    return ObjectKind::Cube;
}

glm::vec3 SceneState::effectiveObjectColor() const {
    if (objectColor) return *objectColor;
    if (stage == Stage::Lights && !object) return {0.9f, 0.9f, 0.9f};  // white, to show the lights' colours
    switch (effectiveObject()) {
        case ObjectKind::Cube: return {0, 1, 0};  // the sheet's green cube
        case ObjectKind::Ellipsoid: return {0.95f, 0.75f, 0.3f};
        case ObjectKind::Hugelschaffer:
        case ObjectKind::UniversalEgg: return {0.93f, 0.8f, 0.62f};  // a brown hen's egg shell
        case ObjectKind::Pisanka: return pattern.background;
    }
    return {1, 1, 1};
}

NormalMode SceneState::effectiveNormals() const {
    if (effectiveObject() == ObjectKind::Cube) return NormalMode::Flat;  // a cube's faces are flat: no smooth normal
    if (normals) return *normals;
    // The sheet computes the ellipsoid's normals from its quads; the eggs are smooth.
    return isEgg() ? NormalMode::Smooth : NormalMode::Flat;
}

int SceneState::effectiveStacks() const {
    if (stacks) return *stacks;
    if (stage == Stage::Texture && !object) return 64;  // fine enough for the grid's lines
    return isEgg() ? 96 : 50;  // MakeEgg(1.3, 0.7, 50, 10)
}

int SceneState::effectiveSlices() const {
    if (slices) return *slices;
    if (stage == Stage::Texture && !object) return 64;
    return isEgg() ? 96 : 10;
}

LightingModel SceneState::lightingModel() const {
    if (stage == Stage::Ambient) return LightingModel::Ambient;
    return twoSided ? LightingModel::DiffuseTwoSided : LightingModel::Diffuse;
}

LightSource SceneState::sheetLight() {
    LightSource light;
    light.ambient = 0.5f;
    return light;
}

LightSource SceneState::addedLight() {
    LightSource light;
    light.kind = LightKind::Point;
    light.position = {2, 3, 2};
    return light;
}

float SceneState::pictureLineWidth() const {
    if (lineWidth > 0.0f) return lineWidth;
    return height < 1500 ? 1.0f : std::round(float(height) / 750.0f);
}

float SceneState::figureLineWidth() const { return lineWidth > 0.0f ? lineWidth : std::max(2.0f, float(height) / 300.0f); }

void SceneState::useMaterial(int index) {
    material = index;
    shininess = namedMaterial(index).shininess;
    ambientColor.reset(), diffuseColor.reset(), specularColor.reset();
}

std::optional<glm::vec3> SceneState::effectiveAmbientColor() const {
    if (ambientColor) return ambientColor;
    if (material) return namedMaterial(*material).ambient;
    return std::nullopt;
}

std::optional<glm::vec3> SceneState::effectiveDiffuseColor() const {
    if (diffuseColor) return diffuseColor;
    if (material) return namedMaterial(*material).diffuse;
    return std::nullopt;
}

glm::vec3 SceneState::effectiveSpecularColor() const {
    if (specularColor) return *specularColor;
    if (material) return namedMaterial(*material).specular;
    return glm::vec3(specular);
}

bool SceneState::hasMaterial() const {
    return material || ambientColor || diffuseColor || specularColor || emission != glm::vec3(0.0f) || textures.any();
}

bool SceneState::hasSpecular() const {
    const glm::vec3 ks = effectiveSpecularColor();
    return (ks.r > 0.0f || ks.g > 0.0f || ks.b > 0.0f) && effectiveTerms().specular;
}

Terms SceneState::effectiveTerms() const {
    if (stage == Stage::Ambient) return {terms.ambient, false, false, terms.emission};
    return terms;
}

SurfaceInput SceneState::surfaceInput(glm::dvec3 position, glm::dvec3 normal, glm::dvec3 materialColor) const {
    SurfaceInput in;
    in.position = position;
    in.normal = normal;
    in.eye = glm::dvec3(eye);
    in.materialColor = materialColor;
    in.specular = specular;
    if (const auto ka = effectiveAmbientColor()) in.ambientColor = glm::dvec3(*ka);
    if (const auto kd = effectiveDiffuseColor()) in.diffuseColor = glm::dvec3(*kd);
    if (specularColor || material) in.specularColor = glm::dvec3(effectiveSpecularColor());
    in.emission = glm::dvec3(emission);
    in.shininess = shininess;
    in.model = specularModel;
    in.twoSided = twoSided;
    in.terms = effectiveTerms();
    return in;
}

std::span<const std::string_view> stageParameters() {
    static constexpr std::string_view NAMES[] = {"object",        "normals",        "object-color", "specular",
                                                 "shininess",     "material",       "ambient-color",
                                                 "diffuse-color", "specular-color", "emission",
                                                 "texture",       "specular-map",   "emission-map",
                                                 "texture-filter", "texture-wrap",  "texture-repeat"};
    return NAMES;
}

void applyStage(SceneState& s, Stage stage) {
    const float ambient = s.lights[0].ambient;
    s.stage = stage;
    // A stage brings its own object, colour and normals ...
    s.object.reset();
    s.normals.reset();
    s.objectColor.reset();
    // ... its material ...
    s.material.reset();
    s.ambientColor.reset();
    s.diffuseColor.reset();
    s.specularColor.reset();
    s.emission = glm::vec3(0.0f);
    s.textures = {};
    // ... and its lights.
    LightSource light = SceneState::sheetLight();
    s.specular = 0.0f;
    s.shininess = 32.0f;
    s.lights.assign(1, light);
    switch (stage) {
        case Stage::Ambient:
        case Stage::Diffuse:
        case Stage::Ellipsoid:
        case Stage::Pisanka: break;
        case Stage::Specular:
            // From behind the cube and above, so that the top face, turned as in the README's
            // picture (rot_x 15, rot_y 25), mirrors it towards the eye at its centre.
            s.lights[0].direction = glm::normalize(glm::vec3(0.6f, -0.7f, 0.25f));
            s.specular = 0.8f;
            s.shininess = 128.0f;  // a spot on the face, not the whole face
            break;
        case Stage::Point:
            // Close above the cube's top face: it is brightest under the light and fades to its corners.
            s.lights[0].kind = LightKind::Point;
            s.lights[0].position = {0.2f, 1.8f, 0.4f};
            s.lights[0].attenuation = {1.0f, 0.0f, 0.5f};
            s.specular = 0.3f;
            break;
        case Stage::Spot:
            // Straight down onto the top face: a disc of light, soft between 12 and 20 degrees.
            s.lights[0].kind = LightKind::Spot;
            s.lights[0].position = {0.0f, 3.5f, 0.0f};
            s.lights[0].direction = {0.0f, -1.0f, 0.0f};
            s.lights[0].innerDegrees = 12.0f;
            s.lights[0].outerDegrees = 20.0f;
            s.specular = 0.3f;
            break;
        case Stage::Lights: {
            // Three colours, three kinds: a red directional light from the upper left, a green point
            // light at the right and a blue spot from below in front; where two overlap, colours add.
            s.lights[0].color = {1.0f, 0.25f, 0.2f};
            s.lights[0].direction = glm::normalize(glm::vec3(0.8f, -0.6f, -0.2f));
            LightSource point;
            point.kind = LightKind::Point;
            point.color = {0.2f, 1.0f, 0.3f};
            point.position = {2.4f, 0.4f, 1.0f};
            point.attenuation = {1.0f, 0.1f, 0.1f};
            LightSource spot;
            spot.kind = LightKind::Spot;
            spot.color = {0.3f, 0.45f, 1.0f};
            spot.position = {-0.3f, -1.6f, 3.0f};
            spot.direction = glm::normalize(glm::vec3(0.1f, 0.5f, -1.0f));
            spot.innerDegrees = 10.0f;
            spot.outerDegrees = 18.0f;
            s.lights.push_back(point);
            s.lights.push_back(spot);
            s.specular = 0.5f;
            break;
        }
        case Stage::Material: {
            // MATERIALS.md: gold on the egg under the Red Book's light (white, from (0, 3, 3)
            // towards the origin), where the highlight is yellow, not white.
            s.useMaterial(materialIndex("gold"));
            s.lights[0].direction = redBookLightDirection();
            break;
        }
        case Stage::Texture:
            // The sheet's ellipsoid with the UV test grid, mipmapped, smooth, lit from the upper left.
            s.normals = NormalMode::Smooth;
            s.objectColor = glm::vec3(1.0f);
            s.textures.diffuse = {"grid", loadTexture("grid")};
            s.lights[0].direction = glm::normalize(glm::vec3(0.4f, -1.0f, -0.6f));
            break;
    }
    s.lights[0].ambient = ambient;
}

const Ornament* SceneState::ornament() const {
    return effectiveObject() == ObjectKind::Pisanka ? &pattern : nullptr;
}

double SceneState::objectLength() const {
    switch (effectiveObject()) {
        case ObjectKind::Cube: return 2.0;
        case ObjectKind::Ellipsoid: return 2.0 * eggA;
        case ObjectKind::Hugelschaffer:
        case ObjectKind::UniversalEgg:
        case ObjectKind::Pisanka: return egg.length;
    }
    return 2.0;
}

glm::mat4 projectionMatrix(int width, int height, float zoom) {
    // At zoom 1 exactly the conventions' 45 degrees (no round trip through tan and atan).
    const float fov = zoom == 1.0f ? glm::radians(45.0f) : 2.0f * std::atan(std::tan(glm::radians(22.5f)) / zoom);
    return glm::perspective(fov, float(width) / float(height), 0.1f, 100.0f);
}

glm::mat4 viewMatrix(glm::vec3 eye) {
    const bool onY = eye.x == 0.0f && eye.z == 0.0f;  // looking straight up or down: (0, 1, 0) is no up
    return glm::lookAt(eye, glm::vec3(0), onY ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0));
}

glm::mat4 rotationMatrix(float xRadians, float yRadians) {
    // The identity is glm::mat4(1); the sheet's glm::mat4(4) would scale by 4 (its error 1).
    const glm::mat4 rx = glm::rotate(glm::mat4(1.0f), xRadians, glm::vec3(1, 0, 0));
    return glm::rotate(rx, yRadians, glm::vec3(0, 1, 0));
}

glm::mat4 modelMatrix(const SceneState& s) {
    return scaledModel(rotationMatrix(glm::radians(s.rotateX), glm::radians(s.rotateY)), s.scale);
}

glm::mat4 scaledModel(const glm::mat4& rotation, float scale) {
    return scale == 1.0f ? rotation : glm::scale(rotation, glm::vec3(scale));
}

glm::mat3 normalMatrix(const glm::mat4& model) { return glm::transpose(glm::inverse(glm::mat3(model))); }

MeshParams meshParams(const SceneState& s) {
    return {s.effectiveObject(), s.eggA, s.eggB, s.egg, s.effectiveStacks(), s.effectiveSlices(), s.effectiveNormals(),
            s.effectiveObjectColor()};
}

Profile objectProfile(const MeshParams& p) {
    if (p.object != ObjectKind::Cube && p.object != ObjectKind::Ellipsoid && !p.egg.species.empty()) {
        const Species* species = findSpecies(p.egg.species);
        if (!species) throw std::invalid_argument(fill(tr("no species %s in the table"), {p.egg.species}));
        return bakerProfile(p.egg.length, species->t(), species->lambda());
    }
    switch (p.object) {
        case ObjectKind::Ellipsoid: return ellipsoidProfile(p.eggA, p.eggB);
        case ObjectKind::Hugelschaffer:
            if (!p.egg.species.empty()) break;
            return hugelschafferProfile(p.egg.length, p.egg.breadth, p.egg.shift);
        case ObjectKind::UniversalEgg:
        case ObjectKind::Pisanka:
            return universalEggProfile(p.egg.length, p.egg.breadth, p.egg.shift, p.egg.effectiveD4());
        case ObjectKind::Cube: break;
    }
    throw std::logic_error("the cube is not a solid of revolution");
}

Mesh makeObjectMesh(const MeshParams& p) {
    if (p.object == ObjectKind::Cube) return makeCube(p.color);
    RevolutionOptions o;
    o.stacks = p.stacks;
    o.slices = p.slices;
    o.normals = p.normals;
    o.color = p.color;
    // The sheet's MakeEgg steps x evenly; the egg crowds its rings at the poles where it curves most.
    o.spacing = p.object == ObjectKind::Ellipsoid ? Spacing::Uniform : Spacing::Cosine;
    return makeRevolution(objectProfile(p), o);
}

std::string_view stageName(Stage v) { return STAGE_NAMES[std::size_t(v)]; }
std::string_view objectName(ObjectKind v) { return OBJECT_NAMES[std::size_t(v)]; }
std::string_view normalsName(NormalMode v) { return NORMALS_NAMES[std::size_t(v)]; }
std::optional<Stage> parseStage(std::string_view t) { return parseName<Stage>(STAGE_NAMES, t); }
std::optional<ObjectKind> parseObject(std::string_view t) { return parseName<ObjectKind>(OBJECT_NAMES, t); }
std::optional<NormalMode> parseNormals(std::string_view t) { return parseName<NormalMode>(NORMALS_NAMES, t); }

}  // namespace lightlab::core
