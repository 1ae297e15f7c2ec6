#pragma once
// Everything that decides a picture: the stage, the object and its parameters, the light, the
// view. The window and `lightlab render` draw from the same SceneState, so the same state gives
// the same pixels. Derived quantities (matrices, the stage's defaults) are functions, not copies.
#include "core/LightModel.h"
#include "core/Lighting.h"
#include "core/Mesh.h"
#include "core/Mistake.h"
#include "core/Ornament.h"
#include "core/Revolution.h"
#include "core/Texture.h"

#include <array>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <optional>
#include <string>
#include <vector>
#include <string_view>

namespace lightlab::core {

// The sheet's four stages (keys 1-4), the four of LIGHTING.md past it (keys 5-8) and MATERIALS.md's two (9, 0).
// Then MATERIALS.md's material and texture stages (keys 9 and 0).
enum class Stage { Ambient, Diffuse, Ellipsoid, Pisanka, Specular, Point, Spot, Lights, Material, Texture };
constexpr int STAGES = 10;
// Where the sum of LIGHTING.md is evaluated: per fragment (Phong shading) or per vertex (Gouraud).
enum class Shading { Fragment, Vertex };
// A pisanka's motif edges: filtered over each pixel (figures) or each pixel the colour at its
// centre (exactly the CPU reference's, for checking).
enum class OrnamentEdges { Smooth, Sharp };
enum class ObjectKind { Cube, Ellipsoid, Hugelschaffer, UniversalEgg, Pisanka };
constexpr int OBJECT_KINDS = 5;

// The egg's shape (Hugelschaffer's and the universal egg; the pisanka is a decorated universal
// egg). Units are the scene's: the default is as long as the sheet's ellipsoid (2a = 2.6), with a
// hen's egg's breadth/length ratio and its widest point shifted towards the blunt end.
struct EggParams {
    double length = 2.6;         // L, along X, blunt end at -L/2
    double breadth = 1.9;        // B, the largest diameter, at x = -w
    double shift = 0.15;         // w, in [0, L/2)
    std::optional<double> d4;    // D, the diameter at L/4 from the pointed end; absent: Hugelschaffer's
    // A measured species (core/Species.h, its key): Baker's profile of its asymmetry and
    // ellipticity at this length takes the place of B, w and D (which then hold the species'
    // breadth and widest point at this length, for the record). Empty: the formulas above. It
    // views the key in the table (speciesTable(), which lives as long as the program).
    std::string_view species;
    double effectiveD4() const;
    bool operator==(const EggParams&) const = default;
};

constexpr int AMBIENT_STEPS = 10;  // F1 / F2 move the ambient by 1 / AMBIENT_STEPS, within [0, 1]
constexpr float ROTATION_STEP_DEGREES = 5.0f;
constexpr int MIN_SEGMENTS = 3, MAX_SEGMENTS = 4096;  // --stacks, --slices
constexpr int MIN_SIZE = 16, MAX_SIZE = 8192;          // --width, --height
constexpr float MIN_ZOOM = 1.0f, MAX_ZOOM = 10.0f;     // --zoom
constexpr float DEFAULT_VECTOR_LENGTH = 0.6f;          // the probe's arrows (--vector-length)
constexpr float MAX_LINE_WIDTH = 64.0f;                // --line-width
constexpr float AXES_LENGTH = 2.5f;                    // long enough to leave the cube

struct SceneState {
    Stage stage = Stage::Diffuse;
    std::optional<ObjectKind> object;        // overrides the stage's object
    // 1 to MAX_LIGHTS lights; light 0 is the sheet's (A_l = lights[0].ambient, C_l, L).
    std::vector<LightSource> lights{sheetLight()};
    std::optional<glm::vec3> objectColor;    // C_m, overrides the stage's
    float rotateX = 0.0f, rotateY = 0.0f;    // degrees
    float scale = 1.0f;                      // the object scaled about its centre (the sheet gives no size; the cube is 2 * scale wide)
    double eggA = 1.3, eggB = 0.7;           // MakeEgg(a, b, ...)
    EggParams egg;                           // hugelschaffer, universal-egg, pisanka
    std::string eggPreset;                   // the preset egg came from, for the title ("" if none)
    std::optional<int> stacks, slices;       // override the stage's tessellation
    std::optional<NormalMode> normals;       // overrides the stage's
    bool twoSided = false;                   // |A_d| (eq. 3 as written) instead of max(0, A_d)
    bool axes = true;
    bool showNormals = false;                // the normals drawn as short lines (--show-normals)
    int width = 800, height = 600;           // the picture (headless) or the window
    float zoom = 1.0f;                       // narrows the field of view: 45 degrees at 1
    Ornament pattern = defaultOrnament();    // the pisanka's decoration
    std::string patternName = "classic";     // its preset's name or file, for the title
    std::string patternFile;                 // the .toml file it came from, as given; empty for a preset
    OrnamentEdges ornamentEdges = OrnamentEdges::Smooth;
    float specular = 0.0f;                   // k_s in [0, 1] (grey; a specular colour replaces it)
    // MATERIALS.md's material: a named one of the table (an index into MATERIAL_NAMES), and the
    // colours given one by one, each replacing the named material's (or C_m's, the grey k_s's).
    std::optional<int> material;
    std::optional<glm::vec3> ambientColor, diffuseColor, specularColor;  // k_a, k_d, k_s
    glm::vec3 emission{0.0f};                // k_e
    Textures textures;                       // MATERIALS.md's diffuse, specular and emission maps
    float shininess = 32.0f;                 // alpha in [1, 1024]
    SpecularModel specularModel = SpecularModel::Phong;
    Shading shading = Shading::Fragment;
    glm::vec3 eye{5, 5, 5};                  // the camera, looking at the origin; not the origin
    float gamma = 1.0f;                      // C_out = C_f^(1 / gamma), gamma in [1, 3]
    Terms terms;                             // the parts the sum keeps (--terms)
    glm::vec3 background{0.0f};              // the clear colour
    bool transparentBackground = false;      // cleared to alpha 0 instead (the picture's PNG has alpha)
    int samples = 1;                         // multisampling: 1, 2, 4 or 8 (1: the exact pixels)
    Mistake mistake = Mistake::None;         // a student's mistake drawn on purpose (core/Mistake.h)
    float lineWidth = 0.0f;                  // the lines' width in pixels (--line-width); 0: by the height
    float vectorLength = DEFAULT_VECTOR_LENGTH;  // the probe's and --show-vectors' arrows, in world units

    // The light the sheet's stages are lit by: directional, white, straight down, A_l 0.5.
    static LightSource sheetLight();
    // The light the window's panel and the page add: a white point light above and in front,
    // where it lights the object.
    static LightSource addedLight();

    ObjectKind effectiveObject() const;
    glm::vec3 effectiveObjectColor() const;
    NormalMode effectiveNormals() const;
    int effectiveStacks() const;
    int effectiveSlices() const;
    LightingModel lightingModel() const;  // the sheet's model of light 0 (Lighting.h)
    Light light() const { return {lights[0].color, lights[0].direction, lights[0].ambient}; }
    // A named material (an index into MATERIAL_NAMES): its colours and its shininess, the colours
    // given one by one taken back (--material, the material stage).
    void useMaterial(int index);
    // MATERIALS.md's k_a, k_d (nothing: C_m), k_s and k_e as the picture uses them: the one given,
    // else the named material's, else the default.
    std::optional<glm::vec3> effectiveAmbientColor() const;
    std::optional<glm::vec3> effectiveDiffuseColor() const;
    glm::vec3 effectiveSpecularColor() const;
    // Whether anything of MATERIALS.md's colours differs from LIGHTING.md's C_m and grey k_s.
    bool hasMaterial() const;  // (a map included)
    // Whether a highlight can show: some k_s > 0 and the specular term kept.
    bool hasSpecular() const;
    // The terms the sum keeps: the ambient stage shows eq. 1, its ambient term alone.
    Terms effectiveTerms() const;
    // The width in pixels of the lines drawn in the picture (the axes, the normals): --line-width,
    // else 1 (the exact pixels) below 1500 rows and height / 750 from there (3 at 2250 rows: a
    // quarter of a millimetre at 300 dpi, visible on paper).
    float pictureLineWidth() const;
    // ... of the lines drawn over a figure (the lights' gizmos, the vectors): --line-width, else
    // max(2, height / 300).
    float figureLineWidth() const;
    // LIGHTING.md's input at a world-space point with unit world normal n and material colour.
    SurfaceInput surfaceInput(glm::dvec3 position, glm::dvec3 normal, glm::dvec3 materialColor) const;
    // The pisanka's decoration, or nullptr for the other objects. Where no layer covers the shell,
    // the mesh's own colour (the last dye: effectiveObjectColor) shows.
    const Ornament* ornament() const;
    // Length along X of the object (for the ornament's metric).
    double objectLength() const;
    bool isEgg() const;  // hugelschaffer, universal-egg or pisanka
    bool operator==(const SceneState&) const = default;
};

// The projection and camera of the conventions table; the model matrix of the sheet,
// rotate(I, rot_x, X) * rotate(I, rot_y, Y); the normal matrix transpose(inverse(model)) (eq. 5).
glm::mat4 projectionMatrix(int width, int height, float zoom = 1.0f);
// The camera at `eye` looking at the origin, up (0, 1, 0); (0, 0, -1) where the eye lies on the Y axis.
glm::mat4 viewMatrix(glm::vec3 eye = {5, 5, 5});
glm::mat4 modelMatrix(const SceneState& s);
// A rotation followed by the object's scale (exactly the rotation at 1).
glm::mat4 scaledModel(const glm::mat4& rotation, float scale);
// The sheet's rotate(I, x, X) * rotate(.., y, Y), angles in radians (modelMatrix's, and the radians
// mistake's with the degrees taken as radians).
glm::mat4 rotationMatrix(float xRadians, float yRadians);
glm::mat3 normalMatrix(const glm::mat4& model);

// What decides the object's mesh: equal parameters give equal meshes, so the renderer rebuilds
// and uploads only when these change.
struct MeshParams {
    ObjectKind object = ObjectKind::Cube;
    double eggA = 1.3, eggB = 0.7;
    EggParams egg;
    int stacks = 50, slices = 10;
    NormalMode normals = NormalMode::Flat;
    glm::vec3 color{1.0f};
    bool operator==(const MeshParams&) const = default;
};
MeshParams meshParams(const SceneState& s);

// The object as a CPU mesh (cube, ellipsoid or pisanka).
Mesh makeObjectMesh(const MeshParams& p);
// The profile of a solid of revolution (not for the cube).
Profile objectProfile(const MeshParams& p);

// Sets the stage and what it brings: its object, colour and normals (the stage's defaults), its
// lights, specular strength and shininess. Light 0's ambient A_l stays (F1 / F2 set it).
void applyStage(SceneState& s, Stage stage);
// The parameters applyStage sets besides the lights, by name: a stage given on the command line
// takes them back from a scene file.
std::span<const std::string_view> stageParameters();

// The names of the stages, objects and normal modes, in their enums' order (the options' and
// scene files' words).
inline constexpr std::array<std::string_view, STAGES> STAGE_NAMES = {
    "ambient", "diffuse", "ellipsoid", "pisanka", "specular", "point", "spot", "lights", "material", "texture"};
inline constexpr std::array<std::string_view, OBJECT_KINDS> OBJECT_NAMES = {"cube", "ellipsoid", "hugelschaffer",
                                                                            "universal-egg", "pisanka"};
inline constexpr std::array<std::string_view, 2> NORMALS_NAMES = {"flat", "smooth"};

std::string_view stageName(Stage);
std::string_view objectName(ObjectKind);
std::string_view normalsName(NormalMode);
std::optional<Stage> parseStage(std::string_view);
std::optional<ObjectKind> parseObject(std::string_view);
std::optional<NormalMode> parseNormals(std::string_view);

}  // namespace lightlab::core
