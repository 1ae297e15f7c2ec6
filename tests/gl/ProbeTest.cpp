// Rendered pixels against an independent CPU path: a ray through each pixel's centre, cast
// against the same mesh (core/RayCast.h, perspective-correct), then the equations. Pixels on an
// edge (where rasterisation rules and the ray may pick different faces or ornament colours) are
// left out: a pixel counts when its 8 neighbours meet the same face and colour.
#include "core/EggPresets.h"
#include "core/Species.h"
#include "core/RayCast.h"
#include "io/PatternFile.h"
#include "support/GlFixture.h"

#include <glm/geometric.hpp>
#include <random>

using namespace lightlab;
using lightlab::test::pixelNear;

namespace {

class RayProbe : public test::GlTest {
protected:
    // Checks `samples` random pixels of the state's picture; returns how many were interior.
    static int checkPixels(core::SceneState s, int samples, std::mt19937& random, bool sameFace) {
        s.width = WIDTH;
        s.height = HEIGHT;
        const core::Image image = draw(s);
        const core::Mesh mesh = core::makeObjectMesh(core::meshParams(s));
        std::uniform_int_distribution<int> px(1, WIDTH - 2), py(1, HEIGHT - 2);
        int checked = 0;
        for (int i = 0; i < samples; ++i) {
            const int x = px(random), y = py(random);
            const auto hit = core::castPixel(mesh, s, x, y);
            if (!hit) {
                EXPECT_EQ(image.at(x, y)[0] + image.at(x, y)[1] + image.at(x, y)[2], 0) << x << "," << y;
                continue;
            }
            const core::PixelExplanation e = core::explainHit(s, *hit);
            bool interior = true;
            for (int dy = -1; dy <= 1 && interior; ++dy)
                for (int dx = -1; dx <= 1 && interior; ++dx) {
                    const auto n = core::castPixel(mesh, s, x + dx, y + dy);
                    interior = n && (!sameFace || n->triangle / 2 == hit->triangle / 2) &&
                               core::explainHit(s, *n).ornamentLayer == e.ornamentLayer;
                }
            if (!interior) continue;
            EXPECT_TRUE(pixelNear(image, {x, y}, e.color))
                << "pixel " << x << "," << y << " of " << core::objectName(s.effectiveObject()) << ", layer "
                << e.ornamentLayer << ", rotate " << s.rotateX << "," << s.rotateY;
            ++checked;
        }
        return checked;
    }
};

}  // namespace

TEST_F(RayProbe, CubePixelsMatchTheRayCastReference) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0, 1), angle(-180, 180), coord(-1, 1);
    int checked = 0;
    for (int i = 0; i < 20; ++i) {
        core::SceneState s;
        s.axes = false;
        s.stage = i % 4 == 0 ? core::Stage::Ambient : core::Stage::Diffuse;
        s.twoSided = i % 3 == 0;
        s.lights[0].ambient = unit(random);
        s.lights[0].color = {unit(random), unit(random), unit(random)};
        s.lights[0].direction = glm::normalize(glm::vec3(coord(random), coord(random), coord(random)) + glm::vec3(0, -0.01f, 0));
        s.objectColor = glm::vec3(unit(random), unit(random), unit(random));
        s.rotateX = angle(random);
        s.rotateY = angle(random);
        s.zoom = 2.0f;
        checked += checkPixels(s, 40, random, true);  // a cube face is two triangles: 2k and 2k + 1
    }
    EXPECT_GT(checked, 300);
}

TEST_F(RayProbe, EggPixelsMatchTheRayCastReference) {
    std::mt19937 random(11);
    int checked = 0;
    const auto patterns = io::patternPresetNames();
    for (std::size_t i = 0; i < patterns.size(); ++i) {
        core::SceneState s;
        s.axes = false;
        s.stage = core::Stage::Pisanka;
        s.pattern = io::loadPattern(patterns[i]).ornament;
        s.twoSided = i % 2 == 1;
        s.rotateX = 20.0f * float(i);
        s.rotateY = -35.0f + 10.0f * float(i);
        s.zoom = 2.5f;
        s.lights[0].direction = glm::normalize(glm::vec3(0.3f, -1, -0.5f));
        checked += checkPixels(s, 150, random, false);
    }
    EXPECT_GT(checked, 200);
}

// The pisanka on measured eggs: the most pointed species of the table (the largest asymmetry)
// and the roundest (the smallest ellipticity), Baker's profile under the ornament.
TEST_F(RayProbe, MeasuredEggPixelsMatchTheRayCastReference) {
    const auto table = core::speciesTable();
    const core::Species* pointed = &table.front();
    const core::Species* round = &table.front();
    for (const core::Species& sp : table) {
        if (sp.asymmetry > pointed->asymmetry) pointed = &sp;
        if (sp.ellipticity < round->ellipticity) round = &sp;
    }
    std::mt19937 random(12);
    int checked = 0;
    for (const core::Species* sp : {pointed, round}) {
        for (const char* pattern : {"classic", "hutsul"}) {
            core::SceneState s;
            s.axes = false;
            s.stage = core::Stage::Pisanka;
            s.egg = core::speciesEgg(*sp, s.egg.length);
            s.pattern = io::loadPattern(pattern).ornament;
            // Every pixel its centre's colour (the smooth default mixes a pixel's neighbourhood:
            // FigureTest holds it to the reference a pixel away from every edge).
            s.ornamentEdges = core::OrnamentEdges::Sharp;
            s.rotateX = 15.0f;
            s.rotateY = sp == pointed ? 30.0f : -40.0f;
            s.zoom = 2.5f;
            s.lights[0].direction = glm::normalize(glm::vec3(0.3f, -1, -0.5f));
            const int n = checkPixels(s, 400, random, false);
            EXPECT_GT(n, 60) << sp->key << " " << pattern;
            checked += n;
        }
    }
    EXPECT_GT(checked, 300);
}
