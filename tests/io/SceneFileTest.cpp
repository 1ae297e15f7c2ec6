// Scene files: the issue's example reads as written; every kind of bad file is named with its
// line and column and what was expected; a state written and read back is the same state.
#include "core/EggPresets.h"
#include "io/PatternFile.h"
#include "io/SceneFile.h"
#include "support/RandomState.h"
#include "core/SceneBuild.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>

namespace {

using namespace lightlab;
namespace fs = std::filesystem;

core::PatternLoader patterns() {
    return [](const std::string& text, const std::string&) {
        try {
            io::Pattern p = io::loadPattern(text);
            const bool file = text.ends_with(".toml");
            return core::PatternChoice{p.ornament, p.name, file ? text : std::string()};
        } catch (const io::PatternError& e) {
            throw core::ParameterError(e.what());
        }
    };
}

core::SceneState read(const std::string& text, const fs::path& folder = ".") {
    return core::buildScene(io::parseScene(text, "scene.toml", folder), patterns());
}

// The message a bad scene gives (parsing and building), or "" when it is accepted.
std::string problem(const std::string& text) {
    try {
        read(text);
    } catch (const io::SceneError& e) {
        return e.what();
    } catch (const core::ParameterError& e) {
        return e.what();
    }
    return "";
}

TEST(SceneFile, TheIssuesExampleReads) {
    const core::SceneState s = read(R"(
stage = "specular"
rotate-x = 30
eye = [6, 4, 5]
object-color = [0, 1, 0]
two-sided = true
width = 1280
terms = ["diffuse", "specular"]

[[light]]
type = "spot"            # directional | point | spot
color = [1, 0.9, 0.8]
ambient = 0.1
position = [0, 4, 0]     # point and spot
direction = [0, -1, 0]   # directional: where the light travels; spot: its axis
attenuation = [1, 0.1, 0.02]
angles = [15, 25]        # spot: inner and outer half-angles in degrees

[[light]]
type = "directional"
direction = [1, -1, 0]
)");
    EXPECT_EQ(s.stage, core::Stage::Specular);
    EXPECT_EQ(s.rotateX, 30.0f);
    EXPECT_EQ(s.eye, glm::vec3(6, 4, 5));
    EXPECT_EQ(s.objectColor, glm::vec3(0, 1, 0));
    EXPECT_TRUE(s.twoSided);
    EXPECT_EQ(s.width, 1280);
    EXPECT_EQ(s.terms, (core::Terms{false, true, true, false}));
    EXPECT_EQ(s.specular, 0.8f);  // the specular stage's, not given in the file
    ASSERT_EQ(s.lights.size(), 2u);
    const core::LightSource& spot = s.lights[0];
    EXPECT_EQ(spot.kind, core::LightKind::Spot);
    EXPECT_EQ(spot.color, glm::vec3(1, 0.9f, 0.8f));
    EXPECT_EQ(spot.ambient, 0.1f);
    EXPECT_EQ(spot.position, glm::vec3(0, 4, 0));
    EXPECT_EQ(spot.direction, glm::vec3(0, -1, 0));
    EXPECT_EQ(spot.attenuation, glm::vec3(1, 0.1f, 0.02f));
    EXPECT_EQ(spot.innerDegrees, 15.0f);
    EXPECT_EQ(spot.outerDegrees, 25.0f);
    EXPECT_EQ(s.lights[1].kind, core::LightKind::Directional);
    EXPECT_NEAR(s.lights[1].direction.x, 0.70710678f, 1e-6f);
    EXPECT_EQ(s.lights[1].ambient, 0.0f);  // lights after the first have no ambient unless given
}

TEST(SceneFile, TheFirstLightKeepsTheSheetsAmbient) {
    const core::SceneState s = read("[[light]]\ntype = \"point\"\nposition = [0, 3, 0]\n");
    EXPECT_EQ(s.lights[0].ambient, 0.5f);
    // Keys of light 0 apply to the file's first light.
    const core::SceneState t = read("ambient = 0.25\n[[light]]\ntype = \"point\"\nposition = [0, 3, 0]\n");
    EXPECT_EQ(t.lights[0].ambient, 0.25f);
}

TEST(SceneFile, EveryBadFileIsNamedWithItsLineAndColumn) {
    const std::pair<std::string, std::string> cases[] = {
        {"stage = \"specular\n", "scene.toml:1:"},  // a syntax error (toml++'s words)
        {"width = 800\nwidht = 640\n", "scene.toml:2:1: unknown key 'widht' (did you mean 'width'?)"},
        {"rotate-x = \"30\"\n", "scene.toml:1:12: rotate-x must be a number in [-36000, 36000], got the string '30'"},
        {"stacks = 2\n", "scene.toml:1:10: stacks must be an integer in [3, 4096], got 2"},
        {"gamma = 5\n", "scene.toml:1:9: gamma must be a number in [1, 3], got 5"},
        {"eye = [1, 2]\n", "scene.toml:1:7: eye must be an array of three numbers in [-50, 50], not all zero, got [1, 2]"},
        {"object-color = [0, 2, 0]\n", "scene.toml:1:16: object-color must be [r, g, b] with each a number in [0, 1]"},
        {"two-sided = 1\n", "scene.toml:1:13: two-sided must be true or false, got 1"},
        {"terms = [\"ambient\", \"glow\"]\n", "scene.toml:1:9: terms must be an array of strings, each one of ambient"},
        {"stage = \"phong\"\n", "scene.toml:1:9: stage must be one of ambient, diffuse"},
        {"[[light]]\ntype = \"point\"\n", "scene.toml:1:1: light 0 (point): 'position' is missing"},
        {"[[light]]\ntype = \"spot\"\nposition = [0, 3, 0]\n", "scene.toml:1:1: light 0 (spot): 'direction' is missing"},
        {"[[light]]\ntype = \"area\"\n", "scene.toml:2:8: light 0: 'type' must be one of directional, point, spot, got the string 'area'"},
        {"[[light]]\ndirection = [0, -1, 0]\n", "scene.toml:1:1: light 0: 'type' is missing"},
        {"[[light]]\ntype = \"directional\"\ndirection = [0, -1, 0]\ncolour = [1, 0, 0]\n",
         "scene.toml:4:1: light 0: unknown key 'colour' (did you mean 'color'?)"},
        {"[[light]]\ntype = \"spot\"\nposition = [0, 3, 0]\ndirection = [0, -1, 0]\nangles = [30, 20]\n",
         "scene.toml:5:10: light 0 (spot): 'angles': inner must be <= outer, got [30, 20]"},
        {"[[light]]\ntype = \"spot\"\nposition = [0, 3, 0]\ndirection = [0, -1, 0]\nangles = [10, 90]\n",
         "scene.toml:5:10: light 0 (spot): 'angles' must be an array of two numbers in [0, 90), the first <= the second, got [10, 90]"},
        {"[[light]]\ntype = \"point\"\nposition = [0, 3, 0]\nattenuation = [0, 0, 0]\n",
         "scene.toml:4:15: light 0 (point): 'attenuation' must be an array of three numbers in [0, 1000], not all zero"},
        {"[[light]]\ntype = \"directional\"\ndirection = [0, -1, 0]\nangles = [10, 20]\n",
         "scene.toml:4:10: light 0 (directional): 'angles' means nothing to a directional light"},
        {"[light]\ntype = \"directional\"\n", "scene.toml:1:1: '[light]' is a single table: write [[light]]"},
        {"light = []\n", "scene.toml:1:9: 'light' must be [[light]] tables, 1 to 8 of them"},
        {"spot-dir = [0, -1, 0]\n", "scene.toml:1:1: spot-dir needs a position for light 0"},
        {"egg-shift = 1.4\n", "scene.toml:1:1: egg-shift must be a number in [0, L/2) = [0, 1.3), got 1.4"},
        {"pattern = \"missing.toml\"\n", "scene.toml:1:1: pattern cannot read 'missing.toml'"},
        {"pattern = \"hutsu\"\n", "scene.toml:1:1: pattern must be a preset"},
        {"name = \"caf\xc3\xa9\"\n", "scene.toml:1:1: unknown key 'name'"},
        {"x\xff = 1\n", "scene.toml:1:2: a byte that is not UTF-8"},
    };
    for (const auto& [text, expected] : cases) {
        const std::string message = problem(text);
        EXPECT_EQ(message.rfind(expected, 0), 0u) << "file:\n" << text << "\nmessage: " << message << "\nexpected: " << expected;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
    std::string nine;
    for (int i = 0; i < 9; ++i) nine += "[[light]]\ntype = \"directional\"\ndirection = [0, -1, 0]\n";
    EXPECT_EQ(problem(nine).rfind("scene.toml:25:1: too many lights: a scene has at most 8", 0), 0u) << problem(nine);
}

TEST(SceneFile, APatternFileIsFoundBesideTheScene) {
    const fs::path dir = fs::temp_directory_path() / "lightlab-scene-test";
    fs::create_directories(dir / "sub");
    {
        std::ofstream(dir / "sub" / "mine.toml") << "name = \"mine\"\nbackground = \"#102030\"\n"
                                                   "[[layer]]\ncolor = \"#ffffff\"\nmotifs = [ { kind = \"band\", s = 0.5, width = 0.05 } ]\n";
    }
    const core::SceneState s = read("stage = \"pisanka\"\npattern = \"mine.toml\"\n", dir / "sub");
    EXPECT_EQ(s.patternName, "mine");
    EXPECT_EQ(fs::path(s.patternFile), (dir / "sub" / "mine.toml").lexically_normal());
    // Written from another folder, the pattern is named relative to the scene file's folder.
    const std::string text = io::writeScene(s, dir);
    EXPECT_NE(text.find("pattern = \"sub/mine.toml\""), std::string::npos) << text;
    EXPECT_EQ(read(text, dir), s);
    fs::remove_all(dir);
}

TEST(SceneFile, AStateWrittenAndReadBackIsTheSameState) {
    std::mt19937 random(7);
    for (int i = 0; i < 200; ++i) {
        const core::SceneState s = test::randomState(random);
        const std::string text = io::writeScene(s, ".");
        const core::SceneState back = read(text);
        EXPECT_EQ(back, s) << "state " << i << ":\n" << text << "\nread back:\n" << io::writeScene(back, ".");
        if (back != s) break;
    }
    // The default state, too: only what decides the picture is written, and all of it.
    const core::SceneState s;
    EXPECT_EQ(read(io::writeScene(s, ".")), s);
}

}  // namespace
