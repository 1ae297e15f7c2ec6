// LIGHTING.md's whole model on the GPU (up to 8 directional, point and spot lights, Phong and
// Blinn-Phong specular, two-sided, --terms, gamma, the eye, the background) against the CPU
// reference of core/LightModel.h, reached through the per-pixel ray cast (core/RayCast.h):
// per fragment the reference at the ray's hit (PixelExplanation::output); per vertex (Gouraud)
// the reference at the hit triangle's three corners, interpolated with the hit's
// perspective-correct barycentrics, then gamma. Within 3/255 per channel (piglit's tolerance).
//
// A pixel is probed only where the comparison is fair: its 8 neighbours meet the object (the same
// cube face, the same ornament layer), so that no edge or silhouette is near; and the reference
// changes by at most 2/255 between the pixel's centre and four points a quarter of a pixel away,
// so that a steep highlight (shininess up to 1024) or a hard spot edge, where a float shader and a
// double reference may fall a fraction of a pixel apart, is left out. Each test counts what it
// left out and requires that most probes were kept.
#include "core/Materials.h"
#include "core/RayCast.h"
#include "render/EmbeddedShaders.h"
#include "io/PatternFile.h"
#include "support/GlFixture.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <random>
#include <sstream>

using namespace lightlab;
using lightlab::test::pixelNear;

namespace {

// What the reference says at one ray's hit.
struct Sample {
    std::size_t triangle = 0;
    int layer = -1;
    glm::dvec3 output{0.0};  // after gamma
    double highlight = 0.0;   // the largest channel of the specular shares (per fragment)
    double positional = 0.0;  // the largest channel of the point and spot lights' shares (per fragment)
};

// C_out per vertex (Gouraud) at a hit: each corner's clamped C_f (world position and normal of the
// vertex, as lit.vert computes them), interpolated with the perspective-correct barycentrics. On a
// pisanka, whose C_m varies inside a triangle, the light factor and the highlight are interpolated
// instead and C_f = clamp(C_m * factor + highlight) (as lit.vert documents).
glm::dvec3 gouraudOutput(const core::Mesh& mesh, const core::SceneState& s, const core::RayHit& hit,
                         const core::PixelExplanation& e) {
    if (s.ornament())
        return core::applyGamma(core::gouraudOrnament(mesh, s, hit, glm::dvec3(e.materialColor), e.maps), s.gamma);
    if (e.maps) return core::applyGamma(core::gouraudMapped(mesh, s, hit, *e.maps).color, s.gamma);
    const glm::mat4 model = core::modelMatrix(s);
    const glm::mat3 normalMatrix = core::normalMatrix(model);
    glm::dvec3 color(0.0);
    for (int k = 0; k < 3; ++k) {
        const core::Vertex& v = mesh.vertices[mesh.indices[3 * hit.triangle + std::size_t(k)]];
        const glm::dvec3 p(glm::vec3(model * glm::vec4(v.position, 1.0f)));
        const glm::dvec3 n = glm::normalize(glm::dvec3(normalMatrix * v.normal));
        color += double(hit.barycentric[k]) * core::evaluateLighting(s.surfaceInput(p, n, glm::dvec3(v.color)), s.lights).color;
    }
    return core::applyGamma(color, s.gamma);
}

// The ray through the centre of pixel (x, y) of the state's picture scaled `scale` times.
std::optional<Sample> sample(const core::Mesh& mesh, core::SceneState s, int x, int y, int scale = 1) {
    s.width *= scale;
    s.height *= scale;
    const auto hit = core::castPixel(mesh, s, x, y);
    if (!hit) return std::nullopt;
    const core::PixelExplanation e = core::explainHit(s, *hit);
    Sample result{hit->triangle, e.ornamentLayer,
                  s.shading == core::Shading::Vertex ? gouraudOutput(mesh, s, *hit, e) : e.output};
    const bool specular = s.effectiveTerms().specular;
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        const core::LightTerm& t = e.lighting.lights[i];
        const glm::dvec3 c(s.lights[i].color);
        if (specular) {
            const glm::dvec3 h = t.attenuation * t.spot * c * (glm::dvec3(s.effectiveSpecularColor()) * t.specular);
            result.highlight = std::max(result.highlight, std::max({h.r, h.g, h.b}));
        }
        if (s.lights[i].kind != core::LightKind::Directional)
            result.positional = std::max(result.positional, std::max({t.share.r, t.share.g, t.share.b}));
    }
    return result;
}

struct Tally {
    int background = 0;  // pixels of the background checked
    int nearEdge = 0;    // hits left out: an edge, a silhouette or an ornament's border nearby
    int steep = 0;       // hits left out: the reference changes too fast within the pixel
    int probed = 0;      // hits compared with the picture
    int highlighted = 0;  // of those, where the highlight gives more than 4/255 (per fragment)
    int positional = 0;   // of those, where point and spot lights give more than 4/255 (per fragment)
};

constexpr int WIDTH = test::GlTest::WIDTH, HEIGHT = test::GlTest::HEIGHT;

// Draws the state and compares random pixels with the reference until `wanted` hits were probed
// (or 40 times as many pixels were tried). `sameFace`: the neighbours must meet the same cube
// face (two triangles 2k, 2k + 1); otherwise any triangle (smooth shading is continuous).
void checkPixels(core::SceneState s, int wanted, std::mt19937& random, bool sameFace, Tally& tally,
                 const std::string& what) {
    s.width = WIDTH;
    s.height = HEIGHT;
    const core::Image image = test::GlTest::draw(s);
    const core::Mesh mesh = core::makeObjectMesh(core::meshParams(s));
    std::uniform_int_distribution<int> px(1, WIDTH - 2), py(1, HEIGHT - 2);
    int probed = 0, backgroundHere = 0;
    for (int i = 0; i < 40 * wanted && probed < wanted; ++i) {
        const int x = px(random), y = py(random);
        const auto centre = sample(mesh, s, x, y);
        if (!centre) {
            // Nothing drawn here: the background (the axes are off in these scenes).
            if (backgroundHere++ < 10) {
                ASSERT_TRUE(pixelNear(image, {x, y}, s.background)) << what << ", background at " << x << "," << y;
                ++tally.background;
            }
            continue;
        }
        bool interior = true;
        for (int dy = -1; dy <= 1 && interior; ++dy)
            for (int dx = -1; dx <= 1 && interior; ++dx) {
                const auto n = sample(mesh, s, x + dx, y + dy);
                interior = n && (!sameFace || n->triangle / 2 == centre->triangle / 2) && n->layer == centre->layer;
            }
        if (!interior) {
            ++tally.nearEdge;
            continue;
        }
        // A quarter of a pixel from the centre: pixels 2x, 2x + 1 of the picture twice as large.
        bool smooth = true;
        for (int j = 0; j < 2 && smooth; ++j)
            for (int k = 0; k < 2 && smooth; ++k) {
                const auto near = sample(mesh, s, 2 * x + k, 2 * y + j, 2);
                smooth = near && near->layer == centre->layer &&
                         glm::all(glm::lessThanEqual(glm::abs(near->output - centre->output), glm::dvec3(2.0 / 255.0)));
            }
        if (!smooth) {
            ++tally.steep;
            continue;
        }
        ASSERT_TRUE(pixelNear(image, {x, y}, glm::vec3(centre->output))) << what << ", pixel " << x << "," << y;
        ++probed;
        ++tally.probed;
        tally.highlighted += centre->highlight > 4.0 / 255.0;
        tally.positional += centre->positional > 4.0 / 255.0;
    }
}

class LightModelProbe : public test::GlTest {};

std::string describe(const core::SceneState& s) {
    std::ostringstream out;
    out << core::objectName(s.effectiveObject()) << (s.shading == core::Shading::Vertex ? ", vertex" : ", fragment")
        << ", eye " << s.eye.x << "," << s.eye.y << "," << s.eye.z << ", rotate " << s.rotateX << "," << s.rotateY
        << ", k_s " << s.specular << ", alpha " << s.shininess
        << (s.specularModel == core::SpecularModel::BlinnPhong ? " blinn-phong" : " phong") << ", gamma " << s.gamma
        << (s.twoSided ? ", two-sided" : "") << ", terms " << s.terms.ambient << s.terms.diffuse << s.terms.specular
        << s.terms.emission;
    const auto colour = [&](const char* name, std::optional<glm::vec3> c) {
        if (c) out << ", " << name << " " << c->r << "," << c->g << "," << c->b;
    };
    if (s.material) out << ", material " << core::MATERIAL_NAMES[std::size_t(*s.material)];
    colour("k_a", s.ambientColor);
    colour("k_d", s.diffuseColor);
    colour("k_s", s.specularColor);
    if (s.emission != glm::vec3(0.0f)) colour("k_e", s.emission);
    if (s.textures.any()) {
        const auto size = [&](const char* name, const core::TextureMap& m) {
            if (m) out << ", " << name << " " << m.image->width << "x" << m.image->height;
        };
        size("D", s.textures.diffuse);
        size("S", s.textures.specular);
        size("E", s.textures.emission);
        out << " " << core::TEXTURE_FILTER_NAMES[std::size_t(s.textures.filter)] << " "
            << core::TEXTURE_WRAP_NAMES[std::size_t(s.textures.wrap)] << " repeat " << s.textures.repeat.x << ","
            << s.textures.repeat.y;
    }
    out << ", lights";
    for (const core::LightSource& l : s.lights) {
        const bool point = l.kind == core::LightKind::Point;
        out << " [" << (l.kind == core::LightKind::Directional ? "dir" : point ? "point" : "spot")
            << " C " << l.color.r << "," << l.color.g << "," << l.color.b << " A " << l.ambient;
        if (!point) out << " dir " << l.direction.x << "," << l.direction.y << "," << l.direction.z;
        if (l.kind != core::LightKind::Directional)
            out << " pos " << l.position.x << "," << l.position.y << "," << l.position.z << " att "
                << l.attenuation.x << "," << l.attenuation.y << "," << l.attenuation.z;
        if (l.kind == core::LightKind::Spot) out << " angles " << l.innerDegrees << "," << l.outerDegrees;
        out << "]";
    }
    return out.str();
}

// A random unit vector.
glm::vec3 direction(std::mt19937& random) {
    std::uniform_real_distribution<float> coord(-1.0f, 1.0f);
    glm::vec3 d;
    do d = {coord(random), coord(random), coord(random)};
    while (glm::length(d) < 0.1f || glm::length(d) > 1.0f);
    return glm::normalize(d);
}

// A random scene of LIGHTING.md around an object of radius about `radius`: 1 to 8 lights of
// random kinds, the eye, the rotation, colours, specular, gamma, two-sided and terms.
core::SceneState randomScene(std::mt19937& random, float radius, int index) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), angle(-180.0f, 180.0f);
    core::SceneState s;
    s.stage = index % 10 == 9 ? core::Stage::Ambient : core::Stage::Diffuse;
    s.axes = false;  // the axes pierce the object
    const int count = 1 + int(unit(random) * 8.0f) % 8;
    s.lights.assign(std::size_t(count), core::LightSource{});
    // Dimmer with more lights, so that the sum is not clamped to white everywhere.
    const float scale = 1.0f / std::sqrt(float(count));
    for (core::LightSource& l : s.lights) {
        const float kind = unit(random);
        l.kind = kind < 0.3f   ? core::LightKind::Directional
                 : kind < 0.6f ? core::LightKind::Point
                               : core::LightKind::Spot;
        l.color = scale * glm::vec3(unit(random), unit(random), unit(random));
        l.ambient = 0.4f * unit(random);
        l.direction = direction(random);
        if (l.kind != core::LightKind::Directional) {
            l.position = (radius + 0.5f + 3.0f * unit(random)) * direction(random);
            l.attenuation = {0.3f + unit(random), 0.3f * unit(random), 0.1f * unit(random)};
            // A spot mostly towards the object, so that its cone falls on it.
            l.direction = glm::normalize(-glm::normalize(l.position) + 0.4f * direction(random));
            l.outerDegrees = 10.0f + 70.0f * unit(random);
            l.innerDegrees = unit(random) < 0.25f ? l.outerDegrees : l.outerDegrees * unit(random);
        }
    }
    s.lights[0].ambient = unit(random);  // the sheet's A_l
    s.eye = (3.0f * radius + 5.0f * unit(random)) * direction(random);
    s.rotateX = angle(random);
    s.rotateY = angle(random);
    s.objectColor = glm::vec3(unit(random), unit(random), unit(random));
    s.specular = unit(random);
    s.shininess = std::exp2(10.0f * unit(random));  // 1 to 1024, as many small as large
    s.specularModel = unit(random) < 0.5f ? core::SpecularModel::Phong : core::SpecularModel::BlinnPhong;
    s.gamma = unit(random) < 0.4f ? 1.0f : 1.0f + 2.0f * unit(random);
    s.twoSided = unit(random) < 0.3f;
    if (unit(random) < 0.4f) {
        do s.terms = {unit(random) < 0.5f, unit(random) < 0.5f, unit(random) < 0.5f};
        while (!s.terms.ambient && !s.terms.diffuse && !s.terms.specular);
    }
    s.background = glm::vec3(unit(random), unit(random), unit(random));
    return s;
}

// MATERIALS.md's colours at random on a random scene: a named material or none, then each colour
// given or not, the emission, and the emission term kept or not.
void randomMaterial(core::SceneState& s, std::mt19937& random) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const auto colour = [&] { return glm::vec3(unit(random), unit(random), unit(random)); };
    if (unit(random) < 0.4f) s.useMaterial(int(unit(random) * float(core::MATERIAL_COUNT)) % core::MATERIAL_COUNT);
    if (unit(random) < 0.5f) s.ambientColor = colour();
    if (unit(random) < 0.5f) s.diffuseColor = colour();
    if (unit(random) < 0.5f) s.specularColor = colour();
    if (unit(random) < 0.5f) s.emission = 0.4f * colour();
    if (unit(random) < 0.2f) s.terms.emission = false;
    if (!s.hasMaterial()) s.specularColor = colour();  // always something of MATERIALS.md
}

// A small image of random texels, 2 to 8 a side: magnified on the object (12 pixels a texel and
// more), so that each filter's sample at a pixel's centre is the reference's.
std::shared_ptr<const core::Image> randomImage(std::mt19937& random) {
    std::uniform_int_distribution<int> side(2, 8), byte(0, 255);
    core::Image image(side(random), side(random));
    for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = i % 4 == 3 ? 255 : std::uint8_t(byte(random));
    return std::make_shared<const core::Image>(std::move(image));
}

// MATERIALS.md's maps at random: each map or not (at least one), the filter, the wrap, repeats.
void randomMaps(core::SceneState& s, std::mt19937& random) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    do {
        s.textures.diffuse = unit(random) < 0.7f ? core::TextureMap{"random", randomImage(random)} : core::TextureMap{};
        s.textures.specular = unit(random) < 0.5f ? core::TextureMap{"random", randomImage(random)} : core::TextureMap{};
        s.textures.emission = unit(random) < 0.4f ? core::TextureMap{"random", randomImage(random)} : core::TextureMap{};
    } while (!s.textures.any());
    s.textures.filter = core::TextureFilter(int(unit(random) * 3.0f) % 3);
    s.textures.wrap = core::TextureWrap(int(unit(random) * 3.0f) % 3);
    s.textures.repeat = unit(random) < 0.5f ? glm::vec2(1.0f) : glm::vec2(0.5f + 1.5f * unit(random), 0.5f + 1.5f * unit(random));
    if (s.textures.emission) s.emission *= 0.3f;
}

void expectMostKept(const Tally& t, int minimum, int steepShare = 5) {
    EXPECT_GE(t.probed, minimum);
    // The steep pixels are the highlights' cores and hard spot edges (and with maps the nearest
    // texels' borders): a small part of the object.
    EXPECT_LT(t.steep, t.probed / steepShare) << "probed " << t.probed << ", steep " << t.steep;
    EXPECT_GT(t.background, 0);
    std::printf("probed %d (%d with a highlight, %d lit by point or spot lights), left out %d near an edge and %d "
                "steep; %d background pixels\n",
                t.probed, t.highlighted, t.positional, t.nearEdge, t.steep, t.background);
}

void randomCubes(core::Shading shading, std::uint32_t seed) {
    std::mt19937 random(seed);  // fixed: a failure names its scene and reproduces
    Tally tally;
    for (int i = 0; i < 60; ++i) {
        core::SceneState s = randomScene(random, 1.8f, i);
        s.shading = shading;
        checkPixels(s, 40, random, true, tally, "scene " + std::to_string(i) + ": " + describe(s));
        if (::testing::Test::HasFatalFailure()) return;
    }
    expectMostKept(tally, 60 * 30);
    EXPECT_GT(tally.highlighted, 100);  // the highlights are probed, not only the diffuse light
    EXPECT_GT(tally.positional, 300);
}

}  // namespace

TEST_F(LightModelProbe, RandomCubesPerFragmentMatchTheReference) { randomCubes(core::Shading::Fragment, 20261214); }

TEST_F(LightModelProbe, RandomCubesPerVertexMatchTheReference) { randomCubes(core::Shading::Vertex, 20261215); }

// MATERIALS.md's k_a, k_d, k_s, k_e and the named materials on random cubes, both shadings.
TEST_F(LightModelProbe, RandomMaterialsMatchTheReference) {
    std::mt19937 random(20261222);
    Tally tally;
    for (int i = 0; i < 40; ++i) {
        core::SceneState s = randomScene(random, 1.8f, i);
        randomMaterial(s, random);
        s.shading = i % 2 ? core::Shading::Vertex : core::Shading::Fragment;
        checkPixels(s, 40, random, true, tally, "material scene " + std::to_string(i) + ": " + describe(s));
        if (HasFatalFailure()) return;
    }
    expectMostKept(tally, 40 * 30);
    EXPECT_GT(tally.highlighted, 60);
}

// The lighting maps (MATERIALS.md) on random cubes: each map alone and together, each filter and
// wrap, repeats, gamma (linearised texels), both shadings; the texel at a pixel the reference's.
TEST_F(LightModelProbe, RandomMapsOnCubesMatchTheReference) {
    std::mt19937 random(20261224);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    Tally tally;
    for (int i = 0; i < 40; ++i) {
        core::SceneState s = randomScene(random, 1.8f, i);
        if (unit(random) < 0.5f) randomMaterial(s, random);
        randomMaps(s, random);
        s.shading = i % 3 == 2 ? core::Shading::Vertex : core::Shading::Fragment;
        checkPixels(s, 40, random, true, tally, "maps scene " + std::to_string(i) + ": " + describe(s));
        if (HasFatalFailure()) return;
    }
    expectMostKept(tally, 40 * 30, 3);
}

// The maps on a finely tessellated ellipsoid (96 x 96) (the solids' coordinates: u around, v along).
TEST_F(LightModelProbe, MapsOnAnEllipsoidMatchTheReference) {
    std::mt19937 random(20261225);
    Tally tally;
    for (int i = 0; i < 10; ++i) {
        core::SceneState s = randomScene(random, 1.3f, i);
        s.stage = core::Stage::Diffuse;
        s.object = core::ObjectKind::Ellipsoid;
        s.normals = core::NormalMode::Smooth;
        s.stacks = 96;
        s.slices = 96;
        randomMaps(s, random);
        s.shading = core::Shading::Fragment;
        checkPixels(s, 40, random, false, tally, "ellipsoid maps scene " + std::to_string(i) + ": " + describe(s));
        if (HasFatalFailure()) return;
    }
    expectMostKept(tally, 10 * 30);
}

// The pisanka with material colours and maps (the ornament is C_m, a diffuse map multiplies it),
// per fragment and per vertex (the light's sums interpolated, lit.vert).
TEST_F(LightModelProbe, MaterialsAndMapsOnThePisankaMatchTheReference) {
    std::mt19937 random(20261226);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    Tally tally;
    for (int i = 0; i < 8; ++i) {
        core::SceneState s;
        s.stage = core::Stage::Pisanka;
        s.axes = false;
        s.zoom = 2.0f;
        s.rotateY = 360.0f * unit(random);
        s.specular = 0.5f;
        s.lights[0].direction = glm::normalize(glm::vec3(0.3f, -1, -0.5f));
        if (i % 2) s.specularColor = glm::vec3(0.9f, 0.6f, 0.2f);
        if (i % 4 >= 2) s.diffuseColor = glm::vec3(0.3f, 0.5f, 0.9f);
        s.emission = i % 3 == 0 ? glm::vec3(0.1f, 0.0f, 0.05f) : glm::vec3(0.0f);
        if (i >= 4) randomMaps(s, random);
        s.textures.filter = core::TextureFilter::Linear;
        s.shading = i % 2 ? core::Shading::Vertex : core::Shading::Fragment;
        checkPixels(s, 40, random, false, tally, "pisanka material scene " + std::to_string(i) + ": " + describe(s));
        if (HasFatalFailure()) return;
    }
    expectMostKept(tally, 8 * 30, 3);
}

// Each of the 24 named materials on the egg under the Red Book's light, per fragment.
TEST_F(LightModelProbe, NamedMaterialsOnTheEggMatchTheReference) {
    std::mt19937 random(20261223);
    Tally tally;
    for (int m = 0; m < core::MATERIAL_COUNT; ++m) {
        core::SceneState s;
        core::applyStage(s, core::Stage::Material);
        s.axes = false;
        s.zoom = 2.0f;
        s.useMaterial(m);
        s.lights[0].ambient = core::REDBOOK_AMBIENT;
        s.rotateY = float(15 * m);
        checkPixels(s, 30, random, false, tally, std::string("material ") + std::string(core::MATERIAL_NAMES[std::size_t(m)]));
        if (HasFatalFailure()) return;
    }
    expectMostKept(tally, 24 * 25);
}

// The eggs and the pisanka, smooth and finely tessellated, with specular light and point and
// spot lights; the pisanka per vertex too (its light factor and highlight interpolated).
TEST_F(LightModelProbe, EggsWithSpecularPointAndSpotLightsMatchTheReference) {
    std::mt19937 random(20261216);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    Tally tally;
    const core::ObjectKind objects[] = {core::ObjectKind::Hugelschaffer, core::ObjectKind::UniversalEgg,
                                        core::ObjectKind::Pisanka};
    const auto patterns = io::patternPresetNames();
    for (int i = 0; i < 12; ++i) {
        core::SceneState s;
        s.axes = false;
        s.zoom = 2.0f;
        const core::ObjectKind object = objects[i % 3];
        if (object == core::ObjectKind::Pisanka) {
            s.stage = core::Stage::Pisanka;
            s.pattern = io::loadPattern(patterns[std::size_t(i) % patterns.size()]).ornament;
        } else {
            s.stage = core::Stage::Diffuse;
            s.object = object;
            s.objectColor = 0.4f + 0.6f * glm::vec3(unit(random), unit(random), unit(random));
            if (object == core::ObjectKind::UniversalEgg) s.egg.d4 = 1.35;
        }
        s.rotateX = 40.0f * unit(random) - 20.0f;
        s.rotateY = 360.0f * unit(random);
        s.eye = glm::vec3(4, 4, 4) + 2.0f * glm::vec3(unit(random), unit(random), unit(random));
        s.lights.assign(3, core::LightSource{});
        s.lights[0].ambient = 0.2f;
        s.lights[0].color = glm::vec3(0.5f);
        s.lights[0].direction = glm::normalize(glm::vec3(0.3f, -1, -0.5f));
        s.lights[1].kind = core::LightKind::Point;
        s.lights[1].position = glm::vec3(2.5f, 2.0f, 1.0f + unit(random));
        s.lights[1].attenuation = {1.0f, 0.1f, 0.05f};
        s.lights[1].color = {0.8f, 0.6f, 0.4f};
        s.lights[2].kind = core::LightKind::Spot;
        s.lights[2].position = glm::vec3(0.5f, 3.0f, 3.0f);
        s.lights[2].direction = glm::normalize(-s.lights[2].position);
        s.lights[2].innerDegrees = i % 4 == 3 ? 12.0f : 8.0f;
        s.lights[2].outerDegrees = 12.0f;
        s.lights[2].color = {0.3f, 0.5f, 0.9f};
        s.specular = 0.3f + 0.7f * unit(random);
        s.shininess = std::exp2(1.0f + 8.0f * unit(random));
        s.specularModel = i % 2 ? core::SpecularModel::BlinnPhong : core::SpecularModel::Phong;
        s.gamma = i % 3 == 1 ? 2.2f : 1.0f;
        s.twoSided = i % 5 == 2;
        s.background = {0.1f, 0.15f, 0.2f};
        s.shading = object == core::ObjectKind::Pisanka && i % 2 == 1 ? core::Shading::Vertex : core::Shading::Fragment;
        checkPixels(s, 60, random, false, tally, "egg scene " + std::to_string(i) + ": " + describe(s));
        if (HasFatalFailure()) return;
    }
    expectMostKept(tally, 12 * 50);
    EXPECT_GT(tally.highlighted, 50);
    EXPECT_GT(tally.positional, 200);
}

TEST_F(LightModelProbe, BackgroundShowsWhereNothingIsDrawn) {
    core::SceneState s;
    s.axes = false;
    s.background = {0.2f, 0.4f, 0.8f};
    const core::Image image = draw(s);
    for (std::array<int, 2> p :
         {std::array<int, 2>{0, 0}, {WIDTH - 1, 0}, {0, HEIGHT - 1}, {WIDTH - 1, HEIGHT - 1}, {10, 300}})
        EXPECT_TRUE(pixelNear(image, p, s.background)) << p[0] << "," << p[1];
    EXPECT_EQ(image.at(0, 0)[0], 51);  // round(0.2 * 255): the clear colour exactly
    EXPECT_EQ(image.at(0, 0)[1], 102);
    EXPECT_EQ(image.at(0, 0)[2], 204);
    // The object still covers the centre.
    EXPECT_FALSE(pixelNear(image, {WIDTH / 2, HEIGHT / 2}, s.background));
}

TEST_F(LightModelProbe, TheEyeMovesTheCamera) {
    core::SceneState s;
    s.axes = false;
    const core::Image from555 = draw(s);
    const core::Mesh mesh = core::makeObjectMesh(core::meshParams(s));
    std::mt19937 random(20261217);
    Tally tally;
    // Along the axes (on the Y axis the up vector is (0, 0, -1)), far and near, and off to a side.
    for (glm::vec3 eye :
         {glm::vec3(0, 6, 0), glm::vec3(0, -6, 0), glm::vec3(7, 0, 0), glm::vec3(-2, 3, -9), glm::vec3(3.5f, 0.5f, 2)}) {
        s.eye = eye;
        const core::Image image = draw(s);
        EXPECT_NE(image.pixels, from555.pixels);
        checkPixels(s, 40, random, true, tally, "eye " + describe(s));
        if (HasFatalFailure()) return;
    }
    // Straight down the Y axis the cube shows its top face only: a square about the centre.
    s.eye = {0, 6, 0};
    const core::Image top = draw(s);
    EXPECT_TRUE(pixelNear(top, {WIDTH / 2, HEIGHT / 2}, {0, 1, 0}));  // lit straight down: 0.5 + 1
    expectMostKept(tally, 5 * 35);
}

// The GLSL's light array is as long as the CPU's limit (lighting.glsl and core/LightModel.h).
TEST(LightingGlsl, MaxLightsMatchesTheCpp) {
    const char* source = render::embeddedShader("lighting.glsl");
    ASSERT_NE(source, nullptr);
    const std::string define = "#define MAX_LIGHTS " + std::to_string(core::MAX_LIGHTS) + "\n";
    EXPECT_NE(std::string(source).find(define), std::string::npos);
}
