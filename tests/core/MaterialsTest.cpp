// The 24 named materials against the Red Book's numbers (the table as shipped, read here on its own
// with the C library), MATERIALS.md's equation with its colours per term, and the parameters that
// set them.
#include "core/LightModel.h"
#include "core/Materials.h"
#include "core/Parameters.h"
#include "core/SceneBuild.h"
#include "core/Shapes.h"
#include "core/Texture.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

using namespace lightlab::core;

namespace {

std::vector<std::vector<std::string>> csvRows() {
    std::ifstream in(std::string(LIGHTLAB_DATA_DIR) + "/materials/teapots-materials.csv");
    std::vector<std::vector<std::string>> rows;
    std::string line;
    std::getline(in, line);  // the header
    while (std::getline(in, line)) {
        std::vector<std::string> fields;
        std::stringstream fieldsOf(line);
        for (std::string f; std::getline(fieldsOf, f, ',');) fields.push_back(f);
        rows.push_back(fields);
    }
    return rows;
}

SceneState built(std::vector<std::pair<std::string, std::string>> given) {
    SceneInput input;
    for (auto& [name, text] : given) {
        const Parameter* p = findParameter(name);
        input.add({p, parseParameter(*p, text), "--" + name, text});
    }
    return buildScene(input, [](const std::string&, const std::string&) -> PatternChoice { return {}; });
}

}  // namespace

TEST(Materials, TheTableIsTheRedBooksNumbers) {
    const auto rows = csvRows();
    ASSERT_EQ(rows.size(), 24u);
    ASSERT_EQ(namedMaterials().size(), 24u);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const NamedMaterial& m = namedMaterials()[i];
        const auto& f = rows[i];
        ASSERT_EQ(f.size(), 13u);
        EXPECT_EQ(m.name, f[0]);
        EXPECT_EQ(MATERIAL_NAMES[i], f[0]);
        EXPECT_EQ(m.kind, f[1]);
        for (int c = 0; c < 3; ++c) {
            EXPECT_FLOAT_EQ(m.ambient[c], std::strtof(f[2 + std::size_t(c)].c_str(), nullptr)) << m.name;
            EXPECT_FLOAT_EQ(m.diffuse[c], std::strtof(f[5 + std::size_t(c)].c_str(), nullptr)) << m.name;
            EXPECT_FLOAT_EQ(m.specular[c], std::strtof(f[8 + std::size_t(c)].c_str(), nullptr)) << m.name;
        }
        EXPECT_FLOAT_EQ(m.shininessFraction, std::strtof(f[11].c_str(), nullptr));
        EXPECT_NEAR(m.shininess, 128.0f * m.shininessFraction, 1e-3f) << m.name << ": the exponent is 128 * fraction";
    }
    // A few of the program's own numbers, written out (what every course copies).
    const NamedMaterial& gold = namedMaterial(materialIndex("gold"));
    EXPECT_FLOAT_EQ(gold.ambient.r, 0.24725f);
    EXPECT_FLOAT_EQ(gold.diffuse.g, 0.60648f);
    EXPECT_FLOAT_EQ(gold.specular.b, 0.366065f);
    EXPECT_FLOAT_EQ(gold.shininess, 51.2f);
    EXPECT_EQ(materialIndex("red-rubber"), 21);
    EXPECT_EQ(materialIndex("gilt"), -1);
}

TEST(Materials, TheSumHasAColourPerTerm) {
    SurfaceInput in;
    in.position = {0, 0, 0};
    in.normal = {0, 1, 0};
    in.eye = {0, 5, 0};
    in.materialColor = {1, 1, 1};
    in.ambientColor = glm::dvec3(0.1, 0.2, 0.3);
    in.diffuseColor = glm::dvec3(0.4, 0.5, 0.6);
    in.specularColor = glm::dvec3(0.2, 0.1, 0.0);
    in.emission = {0.05, 0.0, 0.1};
    in.shininess = 8;
    LightSource light;  // straight down, white
    light.ambient = 0.5f;
    const LightSource lights[] = {light};
    const LightingResult r = evaluateLighting(in, lights);
    // k_e + k_a * A + k_d * 1 + k_s * 1 (the highlight straight back at the eye).
    const glm::dvec3 expected = in.emission + *in.ambientColor * 0.5 + *in.diffuseColor + *in.specularColor;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.sum[c], expected[c], 1e-12);
    in.terms.emission = false;
    EXPECT_NEAR(evaluateLighting(in, lights).sum.b, expected.b - 0.1, 1e-12);
    // Without the colours: LIGHTING.md's sum exactly.
    SurfaceInput plain;
    plain.materialColor = {0.3, 0.6, 0.9};
    plain.specular = 0.5;
    SurfaceInput same = plain;
    same.ambientColor = plain.materialColor;
    same.diffuseColor = plain.materialColor;
    same.specularColor = glm::dvec3(0.5);
    EXPECT_EQ(evaluateLighting(plain, lights).sum, evaluateLighting(same, lights).sum);
}

TEST(Materials, ParametersSetThem) {
    SceneState s = built({{"material", "gold"}});
    EXPECT_EQ(s.material, materialIndex("gold"));
    EXPECT_FLOAT_EQ(s.shininess, 51.2f);
    EXPECT_EQ(*s.effectiveDiffuseColor(), namedMaterial(materialIndex("gold")).diffuse);
    EXPECT_TRUE(s.hasMaterial());
    EXPECT_TRUE(s.hasSpecular());
    // A colour given with it replaces the material's, whatever the order; --shininess replaces its alpha.
    s = built({{"diffuse-color", "1,0,0"}, {"material", "jade"}, {"shininess", "7"}});
    EXPECT_EQ(*s.effectiveDiffuseColor(), glm::vec3(1, 0, 0));
    EXPECT_EQ(*s.effectiveAmbientColor(), namedMaterial(materialIndex("jade")).ambient);
    EXPECT_FLOAT_EQ(s.shininess, 7.0f);
    s = built({{"emission", "0.2,0.1,0"}});
    EXPECT_TRUE(s.hasMaterial());
    EXPECT_FALSE(s.hasSpecular());
    EXPECT_FALSE(built({}).hasMaterial());
    // A misspelt name: the nearest said.
    try {
        (void)parseParameter(*findParameter("material"), "golld");
        FAIL() << "golld accepted";
    } catch (const ParameterError& e) {
        EXPECT_NE(e.hint.find("'gold'"), std::string::npos) << e.hint;
    }
    // The material stage: gold on the egg under the Red Book's light; another stage takes it away.
    s = built({{"stage", "material"}});
    EXPECT_EQ(s.material, materialIndex("gold"));
    EXPECT_EQ(s.effectiveObject(), ObjectKind::Hugelschaffer);
    applyStage(s, Stage::Diffuse);
    EXPECT_FALSE(s.hasMaterial());
}

TEST(Textures, AMipLevelIsTheBoxFilteredOneBefore) {
    Image image(6, 4);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = std::uint8_t((i * 37) % 256);
    for (Image level = image; level.width > 1 || level.height > 1;) {
        const Image next = nextMipLevel(level);
        EXPECT_EQ(next.pixels, shrunk(level, std::max(1, level.width / 2), std::max(1, level.height / 2)).pixels)
            << level.width << " x " << level.height;
        level = next;
    }
}

TEST(Textures, WrapsAndFiltersAsGlDoes) {
    // GL 4.6, 8.14.2: repeat i mod W, clamp to the edge texels, mirrored repeat.
    EXPECT_EQ(wrapTexel(-1, 4, TextureWrap::Repeat), 3);
    EXPECT_EQ(wrapTexel(5, 4, TextureWrap::Repeat), 1);
    EXPECT_EQ(wrapTexel(-3, 4, TextureWrap::Clamp), 0);
    EXPECT_EQ(wrapTexel(9, 4, TextureWrap::Clamp), 3);
    EXPECT_EQ(wrapTexel(4, 4, TextureWrap::Mirror), 3);
    EXPECT_EQ(wrapTexel(5, 4, TextureWrap::Mirror), 2);
    EXPECT_EQ(wrapTexel(-1, 4, TextureWrap::Mirror), 0);
    EXPECT_EQ(wrapTexel(-2, 4, TextureWrap::Mirror), 1);
    Image two(2, 1);
    two.pixels = {0, 0, 0, 255, 255, 255, 255, 255};
    // Nearest: the texel whose square holds u; linear: between the centres 0.25 and 0.75.
    EXPECT_EQ(sampleTexture(two, {0.49, 0.5}, TextureFilter::Nearest, TextureWrap::Clamp, 1.0).value.r, 0.0);
    EXPECT_EQ(sampleTexture(two, {0.51, 0.5}, TextureFilter::Nearest, TextureWrap::Clamp, 1.0).value.r, 1.0);
    EXPECT_NEAR(sampleTexture(two, {0.5, 0.5}, TextureFilter::Linear, TextureWrap::Clamp, 1.0).value.r, 0.5, 1e-12);
    EXPECT_NEAR(sampleTexture(two, {0.0, 0.5}, TextureFilter::Linear, TextureWrap::Repeat, 1.0).value.r, 0.5, 1e-12);
    EXPECT_NEAR(sampleTexture(two, {0.0, 0.5}, TextureFilter::Linear, TextureWrap::Clamp, 1.0).value.r, 0.0, 1e-12);
    // Gamma: the texels linearised before filtering.
    EXPECT_NEAR(sampleTexture(two, {0.5, 0.5}, TextureFilter::Linear, TextureWrap::Clamp, 2.2).value.r, 0.5, 1e-12);
    EXPECT_NEAR(footprintMean(*builtinTexture("checker"), {0, 0}, {1, 0}, {0, 1}, TextureWrap::Repeat, 1.0).r, 0.5, 1e-9);
}

TEST(Textures, TheCubesFacesShowTheWholeImageUpright) {
    // MATERIALS.md's table: seen from outside, u to the viewer's right, v down.
    EXPECT_EQ(cubeTextureCoordinates({-1, 1, 1}, {0, 0, 1}), glm::vec2(0, 0));   // +Z: top left
    EXPECT_EQ(cubeTextureCoordinates({1, -1, 1}, {0, 0, 1}), glm::vec2(1, 1));
    EXPECT_EQ(cubeTextureCoordinates({1, 1, 1}, {1, 0, 0}), glm::vec2(0, 0));    // +X: top left at z = 1
    EXPECT_EQ(cubeTextureCoordinates({-1, 1, -1}, {-1, 0, 0}), glm::vec2(0, 0)); // -X
    EXPECT_EQ(cubeTextureCoordinates({-1, 1, -1}, {0, 1, 0}), glm::vec2(0, 0));  // +Y, seen with up -Z
    EXPECT_EQ(cubeTextureCoordinates({-1, -1, 1}, {0, -1, 0}), glm::vec2(0, 0)); // -Y, seen with up +Z
    // Every vertex of the cube carries its face's coordinates as (t, s).
    for (const Vertex& v : makeCube({1, 1, 1}).vertices)
        EXPECT_EQ(textureCoordinates(v), cubeTextureCoordinates(v.position, v.normal));
    // The built-in images.
    ASSERT_NE(builtinTexture("grid"), nullptr);
    EXPECT_EQ(builtinTexture("grid")->width, 512);
    EXPECT_EQ(builtinTexture("checker")->at(0, 0)[0], 255);
    EXPECT_EQ(builtinTexture("checker")->at(32, 0)[0], 0);
    EXPECT_EQ(builtinTexture("photo.png"), nullptr);
}
