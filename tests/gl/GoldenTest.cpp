// Golden images of the pattern and egg presets: no formula gives these whole pictures (the
// probes check the equations; these catch a motif that moved, vanished or changed shape).
// Named by their parameters; stored in tests/golden with the GL_RENDERER and GL_VERSION they
// were made with (llvmpipe is deterministic within one Mesa build, not across builds).
// LIGHTLAB_UPDATE_GOLDEN=1 writes them anew. A failure writes actual, expected and diff images.
#include "core/EggPresets.h"
#include "io/PatternFile.h"
#include "io/Png.h"
#include "support/GlFixture.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stb/stb_image.h>

using namespace lightlab;
namespace fs = std::filesystem;

namespace {

constexpr int W = 320, H = 240;
// Thresholds, in 8-bit steps: on the Mesa build that made the goldens the pictures are equal
// byte for byte. Another build may round a few edge pixels differently (an ornament edge or a
// silhouette pixel flips), so up to 0.5% of pixels may differ by more than the probes' 3/255,
// and the mean difference must stay under 0.5/255: a moved or missing motif breaks both.
constexpr int PIXEL_TOLERANCE = 3;
constexpr double MAX_DIFFERING_FRACTION = 0.005;
constexpr double MAX_MEAN_DIFFERENCE = 0.5;

struct Golden {
    std::string name;
    core::SceneState state;
};

std::vector<Golden> goldens() {
    std::vector<Golden> list;
    core::SceneState base;
    base.axes = false;
    base.zoom = 2.2f;
    base.rotateX = 10;
    base.rotateY = 25;
    for (const std::string& pattern : io::patternPresetNames()) {
        core::SceneState s = base;
        s.stage = core::Stage::Pisanka;
        s.pattern = io::loadPattern(pattern).ornament;
        list.push_back({"pisanka-pattern-" + pattern + "-rx10-ry25-zoom2.2", s});
    }
    for (const core::EggPreset& preset : core::eggPresets()) {
        core::SceneState s = base;
        s.object = core::ObjectKind::UniversalEgg;
        s.egg = core::scaledEgg(preset, s.egg.length);
        s.lights[0].direction = glm::normalize(glm::vec3(-0.3f, -1, -0.5f));
        list.push_back({"egg-preset-" + std::string(preset.name) + "-rx10-ry25-zoom2.2", s});
    }
    return list;
}

class GoldenImage : public test::GlTest, public ::testing::WithParamInterface<Golden> {};

void PrintTo(const Golden& g, std::ostream* os) { *os << g.name; }

}  // namespace

TEST_P(GoldenImage, MatchesItsGolden) {
    const fs::path dir = LIGHTLAB_GOLDEN_DIR;
    const fs::path expectedPath = dir / (GetParam().name + ".png");
    const core::Image actual = draw(GetParam().state, W, H);
    if (std::getenv("LIGHTLAB_UPDATE_GOLDEN")) {
        io::writePng(expectedPath, actual);
        std::ofstream(dir / "RENDERER.txt") << render::Renderer::contextDescription() << "\n";
        std::printf("wrote %s\n", expectedPath.c_str());
        return;
    }
    int w = 0, h = 0, n = 0;
    unsigned char* expected = stbi_load(expectedPath.c_str(), &w, &h, &n, 4);
    ASSERT_NE(expected, nullptr) << "no golden " << expectedPath << " (make it with LIGHTLAB_UPDATE_GOLDEN=1)";
    ASSERT_EQ(w, W);
    ASSERT_EQ(h, H);
    core::Image diff(W, H);
    long differing = 0;
    double total = 0;
    for (std::size_t i = 0; i < actual.pixels.size(); i += 4) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            const int d = std::abs(int(actual.pixels[i + c]) - int(expected[i + c]));
            worst = std::max(worst, d);
            total += d;
        }
        differing += worst > PIXEL_TOLERANCE;
        for (int c = 0; c < 3; ++c) diff.pixels[i + c] = std::uint8_t(std::min(255, worst * 16));
        diff.pixels[i + 3] = 255;
    }
    stbi_image_free(expected);
    const double fraction = double(differing) / (W * H), mean = total / (3.0 * W * H);
    std::string recorded;
    std::getline(std::ifstream(dir / "RENDERER.txt"), recorded);
    if (fraction > MAX_DIFFERING_FRACTION || mean > MAX_MEAN_DIFFERENCE) {
        const fs::path out = fs::current_path() / "golden-failures";
        fs::create_directories(out);
        io::writePng(out / (GetParam().name + "-actual.png"), actual);
        fs::copy_file(expectedPath, out / (GetParam().name + "-expected.png"), fs::copy_options::overwrite_existing);
        io::writePng(out / (GetParam().name + "-diff.png"), diff);
        ADD_FAILURE() << GetParam().name << ": " << differing << " pixels (" << 100 * fraction << "%) differ by more than "
                      << PIXEL_TOLERANCE << "/255, mean difference " << mean << "/255; images in " << out
                      << "\n  goldens made on: " << recorded << "\n  this run on:     "
                      << render::Renderer::contextDescription();
    }
}

INSTANTIATE_TEST_SUITE_P(Presets, GoldenImage, ::testing::ValuesIn(goldens()), [](const auto& info) {
    std::string name = info.param.name;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
});
