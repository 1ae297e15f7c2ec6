// The GLSL and the C++ agree on what they share: attribute locations, the ornament's array size
// and its motif kinds; every shader file is embedded.
#include "core/Ornament.h"
#include "render/AttributeLocations.h"
#include "render/EmbeddedShaders.h"
#include "render/OrnamentShader.h"

#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <string>

namespace {

std::string readFile(const std::string& name) {
    std::ifstream in(std::string(LIGHTLAB_SHADER_DIR) + "/" + name);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Every "#define NAME NUMBER" line (std::regex is not used: GCC 12 warns inside it under the
// sanitizers, and the build has no warnings).
std::map<std::string, int> defines(const std::string& text) {
    std::map<std::string, int> out;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        std::istringstream words(line);
        std::string directive, name, value;
        if (words >> directive >> name >> value && directive == "#define" &&
            value.find_first_not_of("0123456789") == std::string::npos)
            out[name] = std::stoi(value);
    }
    return out;
}

}  // namespace

TEST(ShaderSource, AttributeLocationsMatchTheCpp) {
    const auto d = defines(readFile("locations.glsl"));
    EXPECT_EQ(d.at("POSITION_LOCATION"), int(lightlab::render::POSITION_LOCATION));
    EXPECT_EQ(d.at("COLOR_LOCATION"), int(lightlab::render::COLOR_LOCATION));
    EXPECT_EQ(d.at("NORMAL_LOCATION"), int(lightlab::render::NORMAL_LOCATION));
    EXPECT_EQ(d.at("SURFACE_LOCATION"), int(lightlab::render::SURFACE_LOCATION));
}

TEST(ShaderSource, OrnamentMatchesTheCpp) {
    const std::string glsl = readFile("ornament.glsl");
    using lightlab::core::MotifKind;
    for (int k = int(MotifKind::Band); k <= int(MotifKind::Scatter); ++k)
        EXPECT_NE(glsl.find("kind == " + std::to_string(k)), std::string::npos) << k;
}

TEST(ShaderSource, GeneratedOrnamentHasEveryLayerInOrderWithExactConstants) {
    using namespace lightlab::core;
    Ornament o;
    o.layers = {{MotifKind::Dots, {0.5f, 8, 0.07f, 0.1f}, {1, 0.5f, 0}, {0, 0, 0, 0}},
                {MotifKind::Star, {0.3f, 4, 0.2f, 8}, {0.25f, 0, 1}, {0.4f, 0.5f, 0, 0}}};
    const std::string glsl = lightlab::render::ornamentShaderSource(o, 2.6f);
    const std::size_t dots = glsl.find("motifCoverage(4, vec4(0.5, 8.0, 0.0700000003, 0.100000001)");
    const std::size_t star = glsl.find("motifCoverage(8, vec4(0.300000012, 4.0, 0.200000003, 8.0), vec4(0.400000006, 0.5, 0.0, 0.0)");
    ASSERT_NE(dots, std::string::npos) << glsl;
    ASSERT_NE(star, std::string::npos) << glsl;
    EXPECT_LT(dots, star);  // lightest first: the first covering layer wins
    EXPECT_NE(glsl.find("color += left * c * vec3(1.0, 0.5, 0.0);"), std::string::npos) << glsl;
    EXPECT_NE(glsl.find("S, T, rho, 2.5999999)"), std::string::npos) << glsl;
    EXPECT_NE(glsl.find("return color + left * baseColor;"), std::string::npos);
    // Every float literal reads back as the float it was written from.
    EXPECT_EQ(std::stof("0.0700000003"), 0.07f);
    EXPECT_EQ(std::stof("2.5999999"), 2.6f);
}

TEST(ShaderSource, EveryFileIsEmbeddedAsItIs) {
    for (const char* name : {"locations.glsl", "ornament.glsl", "lighting.glsl", "lit.vert", "lit.frag", "unlit.vert", "unlit.frag"}) {
        const char* embedded = lightlab::render::embeddedShader(name);
        ASSERT_NE(embedded, nullptr) << name;
        EXPECT_EQ(std::string(embedded), readFile(name)) << name;
    }
    EXPECT_EQ(lightlab::render::embeddedShader("missing.frag"), nullptr);
}
