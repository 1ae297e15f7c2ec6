// Figures: the pisanka's smooth ornament edges and multisampling, held to the CPU reference. Away
// from a motif's edge a smooth pixel is the reference's colour; at an edge it lies between the
// colours of the two sides; a line a tenth of a pixel wide covers about a tenth of each pixel on
// its path (it fades, it does not break into dashes); with 4 samples a pixel the cube's edges get
// intermediate colours while its faces keep the reference's.
#include "core/Ornament.h"
#include "core/RayCast.h"
#include "io/PatternFile.h"
#include "support/GlFixture.h"

#include <algorithm>
#include <glm/geometric.hpp>
#include <random>
#include <set>

using namespace lightlab;
using lightlab::test::pixelNear;

namespace {

class Figure : public test::GlTest {
protected:
    // The state drawn at 800 x 600 with its samples (a framebuffer of their own), resolved.
    static core::Image drawSampled(core::SceneState s) {
        s.width = WIDTH;
        s.height = HEIGHT;
        render::Framebuffer framebuffer(WIDTH, HEIGHT, s.samples);
        framebuffer.bind();
        sRenderer->render(s, WIDTH, HEIGHT);
        framebuffer.resolve(sRenderer->drawnRegion());
        return render::readPixels(WIDTH, HEIGHT);
    }

    // The surface coordinates (s, t, rho) the rays through pixel (x, y) and its 8 neighbours
    // meet, row by row; nothing where one of them misses the egg.
    struct Neighbourhood {
        glm::vec3 at[3][3];
        // (s, t, rho) at an offset in pixels within [-1, 1]^2, interpolated bilinearly.
        glm::vec3 operator()(float dx, float dy) const {
            const int i = dx < 0 ? 0 : 1, j = dy < 0 ? 0 : 1;
            const float fx = dx - float(i - 1), fy = dy - float(j - 1);
            const glm::vec3 top = glm::mix(at[j][i], at[j][i + 1], fx), bottom = glm::mix(at[j + 1][i], at[j + 1][i + 1], fx);
            return glm::mix(top, bottom, fy);
        }
    };
    static std::optional<Neighbourhood> neighbourhood(const core::Mesh& mesh, const core::SceneState& s, int x, int y) {
        Neighbourhood n;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const auto hit = core::castPixel(mesh, s, x + dx, y + dy);
                if (!hit) return std::nullopt;
                const glm::vec3 p = hit->objectPosition;
                n.at[dy + 1][dx + 1] = {hit->surface.x, hit->surface.y, std::sqrt(p.y * p.y + p.z * p.z)};
            }
        // Across the seam (t from 1 to 0) the neighbours' t is taken on the centre's side.
        for (auto& row : n.at)
            for (glm::vec3& v : row) v.y += std::round(n.at[1][1].y - v.y);
        return n;
    }
    // The layers (-1: the last dye) within a pixel of pixel (x, y)'s centre: what a smooth pixel
    // may mix (a filtered edge or a faded line reaches at most one pixel from the motif).
    static std::set<int> layersNear(const core::SceneState& s, const Neighbourhood& n) {
        std::set<int> layers;
        const float length = float(s.objectLength());
        for (int j = -8; j <= 8; ++j)
            for (int i = -8; i <= 8; ++i) {
                glm::vec3 p = n(float(i) / 8.0f, float(j) / 8.0f);
                layers.insert(core::coveringLayer(s.pattern, p.x, p.y - std::floor(p.y), p.z, length));
            }
        return layers;
    }
    // The lit colour of material colour `c` at the hit: the reference is C_m times a factor per
    // channel (the sheet's model, no highlight), clamped.
    static glm::vec3 litAs(const core::PixelExplanation& e, glm::vec3 c) {
        glm::vec3 out;
        for (int k = 0; k < 3; ++k) out[k] = std::clamp(c[k] * e.unclamped[k] / e.materialColor[k], 0.0f, 1.0f);
        return out;
    }
    static glm::vec3 layerColor(const core::SceneState& s, int layer) {
        return layer < 0 ? s.effectiveObjectColor() : s.pattern.layers[std::size_t(layer)].color;
    }
};

core::SceneState pisanka(const std::string& pattern, int i) {
    core::SceneState s;
    s.axes = false;
    s.stage = core::Stage::Pisanka;
    s.pattern = io::loadPattern(pattern).ornament;
    s.rotateX = 25.0f * float(i);
    s.rotateY = -40.0f + 15.0f * float(i);
    s.zoom = 2.0f + 0.3f * float(i % 3);
    s.lights[0].direction = glm::normalize(glm::vec3(0.3f, -1, -0.5f));
    return s;
}

}  // namespace

TEST_F(Figure, SmoothOrnamentIsTheReferenceAwayFromEdgesAndBetweenTheSidesAtThem) {
    std::mt19937 random(5);
    std::uniform_int_distribution<int> px(1, WIDTH - 2), py(1, HEIGHT - 2);
    int interior = 0, edges = 0, between = 0;
    const auto patterns = io::patternPresetNames();
    for (std::size_t i = 0; i < patterns.size(); ++i) {
        const core::SceneState s = pisanka(patterns[i], int(i));
        ASSERT_EQ(s.ornamentEdges, core::OrnamentEdges::Smooth);  // the default
        const core::Image image = draw(s);
        const core::Mesh mesh = core::makeObjectMesh(core::meshParams(s));
        for (int k = 0; k < 400; ++k) {
            const int x = px(random), y = py(random);
            const auto hit = core::castPixel(mesh, s, x, y);
            const auto n = hit ? neighbourhood(mesh, s, x, y) : std::nullopt;
            if (!n) continue;
            // One triangle's facet shading is not an ornament edge: the neighbours' faces may differ.
            const core::PixelExplanation e = core::explainHit(s, *hit);
            const std::set<int> layers = layersNear(s, *n);
            if (layers.size() == 1) {
                EXPECT_TRUE(pixelNear(image, {x, y}, e.color)) << "interior pixel " << x << "," << y << " of " << patterns[i];
                ++interior;
            } else if (layers.size() == 2) {
                // Between the two sides' lit colours, channel by channel.
                const glm::vec3 a = litAs(e, layerColor(s, *layers.begin())), b = litAs(e, layerColor(s, *layers.rbegin()));
                const auto got = image.at(x, y);
                bool inside = true;
                for (int c = 0; c < 3; ++c) {
                    const int lo = core::toUnorm8(std::min(a[c], b[c])), hi = core::toUnorm8(std::max(a[c], b[c]));
                    inside = inside && got[c] >= lo - test::TOLERANCE && got[c] <= hi + test::TOLERANCE;
                }
                EXPECT_TRUE(inside) << "edge pixel " << x << "," << y << " of " << patterns[i] << ": (" << int(got[0]) << ", "
                                    << int(got[1]) << ", " << int(got[2]) << ") is not between the layers "
                                    << *layers.begin() << " and " << *layers.rbegin();
                // Strictly between somewhere: a filtered edge, not one side or the other.
                for (int c = 0; c < 3; ++c)
                    if (std::abs(core::toUnorm8(a[c]) - core::toUnorm8(b[c])) > 40 &&
                        got[c] > std::min(core::toUnorm8(a[c]), core::toUnorm8(b[c])) + 8 &&
                        got[c] < std::max(core::toUnorm8(a[c]), core::toUnorm8(b[c])) - 8) {
                        ++between;
                        break;
                    }
                ++edges;
            }
        }
    }
    EXPECT_GT(interior, 400);
    EXPECT_GT(edges, 60);
    EXPECT_GT(between, edges / 4) << "of " << edges << " edge pixels, " << between << " lie strictly between the sides";
}

TEST_F(Figure, SharpOrnamentEdgesAreOneSideOrTheOther) {
    core::SceneState s = pisanka("classic", 1);
    s.ornamentEdges = core::OrnamentEdges::Sharp;
    const core::Image image = draw(s);
    const core::Mesh mesh = core::makeObjectMesh(core::meshParams(s));
    int checked = 0;
    for (int y = 100; y < HEIGHT - 100; y += 11)
        for (int x = 100; x < WIDTH - 100; x += 11) {
            const auto hit = core::castPixel(mesh, s, x, y);
            if (!hit) continue;
            // Every pixel is its centre's layer's colour, edges included (but the facets' own edges).
            const auto n = neighbourhood(mesh, s, x, y);
            if (!n || core::castPixel(mesh, s, x + 1, y)->triangle != hit->triangle) continue;
            EXPECT_TRUE(pixelNear(image, {x, y}, core::explainHit(s, *hit).color)) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 500);
}

// One white band a tenth of a pixel wide on a dark egg: each pixel its centre line crosses holds
// about a tenth of the band's colour, none all of it and none nothing.
TEST_F(Figure, ALineATenthOfAPixelWideCoversATenthOfEachPixelOnItsPath) {
    core::SceneState s;
    s.axes = false;
    s.stage = core::Stage::Pisanka;
    s.objectColor = glm::vec3(0.1f);
    s.zoom = 1.5f;
    s.rotateY = 30.0f;
    const core::Mesh mesh = core::makeObjectMesh(core::meshParams(s));
    // The band's pixel footprint in s (|ds/dx| + |ds/dy|, as fwidth) along s = 0.5.
    struct OnPath {
        int x, y;
        float u;          // the centre's distance from the band's centre line, in pixels
        float footprint;  // in s
        core::PixelExplanation e;
    };
    std::vector<OnPath> path;
    // Rays every 4th pixel find where the band runs; every pixel is cast only around there.
    std::set<std::pair<int, int>> near;
    for (int y = 6; y < HEIGHT - 6; y += 6)
        for (int x = 6; x < WIDTH - 6; x += 6)
            if (const auto hit = core::castPixel(mesh, s, x, y); hit && std::abs(hit->surface.x - 0.5f) < 0.03f)
                for (int dy = -6; dy < 6; ++dy)
                    for (int dx = -6; dx < 6; ++dx) near.insert({x + dx, y + dy});
    for (const auto& [x, y] : near) {
        const auto hit = core::castPixel(mesh, s, x, y);
        if (!hit || std::abs(hit->surface.x - 0.5f) > 0.01f) continue;
        const auto right = core::castPixel(mesh, s, x + 1, y), below = core::castPixel(mesh, s, x, y + 1);
        if (!right || !below) continue;
        const float footprint = std::abs(right->surface.x - hit->surface.x) + std::abs(below->surface.x - hit->surface.x);
        const float u = std::abs(hit->surface.x - 0.5f) / footprint;
        if (u < 0.25f) path.push_back({x, y, u, footprint, core::explainHit(s, *hit)});
    }
    ASSERT_GT(path.size(), 100u);
    std::vector<float> footprints;
    for (const OnPath& p : path) footprints.push_back(p.footprint);
    std::nth_element(footprints.begin(), footprints.begin() + long(footprints.size() / 2), footprints.end());
    const float typical = footprints[footprints.size() / 2];
    const glm::vec3 lineColor(0.6f);
    s.pattern.layers = {{core::MotifKind::Band, {0.5f, 0.05f * typical, 0, 0}, lineColor}};  // 0.1 pixel wide
    const core::Image image = draw(s);
    int checked = 0;
    for (const OnPath& p : path) {
        if (std::abs(p.footprint / typical - 1.0f) > 0.2f || p.e.diffuse < 0.3f) continue;
        // The pixel's share of the line's colour, from the reference's lit colours of both sides.
        const glm::vec3 dye = litAs(p.e, glm::vec3(0.1f)), line = litAs(p.e, lineColor);
        const float share = (float(image.at(p.x, p.y)[1]) / 255.0f - dye.g) / (line.g - dye.g);
        const float width = 0.1f * typical / p.footprint;  // here, in pixels
        EXPECT_GT(share, 0.5f * width * (1.0f - p.u)) << "pixel " << p.x << "," << p.y << ": the line breaks up";
        EXPECT_LT(share, 1.6f * width + 0.03f) << "pixel " << p.x << "," << p.y << ": more than the line covers";
        ++checked;
    }
    EXPECT_GT(checked, 50);
    // Nowhere does the band show at full strength (0.9 where the light is strongest, over a dye of
    // at most 0.15).
    for (int y = 0; y < HEIGHT; ++y)
        for (int x = 0; x < WIDTH; ++x) ASSERT_LT(image.at(x, y)[1], core::toUnorm8(0.6f)) << x << "," << y;
}

TEST_F(Figure, FourSamplesSmoothTheCubesEdgesAndKeepItsFaces) {
    core::SceneState s;
    s.axes = false;
    s.rotateX = 20.0f;
    s.rotateY = 35.0f;
    const core::Image one = drawSampled(s);
    s.samples = 4;
    const core::Image four = drawSampled(s);
    const core::Mesh mesh = core::makeObjectMesh(core::meshParams(s));
    // The face each pixel's ray meets (-1: none), cast once a pixel.
    std::vector<long> face(std::size_t(WIDTH) * HEIGHT);
    for (int y = 0; y < HEIGHT; ++y)
        for (int x = 0; x < WIDTH; ++x) {
            const auto hit = core::castPixel(mesh, s, x, y);
            face[std::size_t(y) * WIDTH + std::size_t(x)] = hit ? long(hit->triangle / 2) : -1;
        }
    int faces = 0, edges = 0, intermediate = 0;
    for (int y = 1; y < HEIGHT - 1; ++y)
        for (int x = 1; x < WIDTH - 1; ++x) {
            // A face's interior: the rays through the pixel and its 8 neighbours meet one face.
            std::set<long> met;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) met.insert(face[std::size_t(y + dy) * WIDTH + std::size_t(x + dx)]);
            if (met.size() == 1) {
                if (const long f = face[std::size_t(y) * WIDTH + std::size_t(x)]; f >= 0) {
                    const auto hit = core::castPixel(mesh, s, x, y);
                    EXPECT_TRUE(pixelNear(four, {x, y}, core::explainHit(s, *hit).color)) << x << "," << y;
                    ++faces;
                }
                continue;
            }
            ++edges;
            // Neither side's colour: the two sides mixed over the pixel.
            std::set<std::array<std::uint8_t, 3>> sides;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const auto c = one.at(x + dx, y + dy);
                    sides.insert({c[0], c[1], c[2]});
                }
            const auto c = four.at(x, y);
            if (!sides.contains({c[0], c[1], c[2]})) ++intermediate;
        }
    EXPECT_GT(faces, 30000);
    EXPECT_GT(edges, 1000);
    // An edge pixel here is one whose neighbours meet another face: the edge crosses it or a
    // neighbour (then all its samples may lie on one side).
    EXPECT_GT(intermediate, edges / 4) << intermediate << " of " << edges << " edge pixels are mixed";
}

TEST_F(Figure, TheDriverSaysHowManySamplesItHas) {
    const int most = render::maxSamples();
    EXPECT_GE(most, 4) << "llvmpipe offers 4 or more";
    render::Framebuffer eight(64, 64, 8);
    EXPECT_EQ(eight.samples(), std::min(8, most));
    render::Framebuffer one(64, 64, 1);
    EXPECT_EQ(one.samples(), 1);
}

// Multisampled, only the rectangle the scene covers is cleared, drawn and resolved: the picture
// is the one of the whole screen multisampled (a point behind the eye makes the region the
// whole screen), pixel for pixel.
TEST_F(Figure, TheMultisampledRegionIsThePictureOfTheWholeScreen) {
    for (core::Stage stage : {core::Stage::Diffuse, core::Stage::Pisanka, core::Stage::Spot}) {
        core::SceneState s;
        s.stage = stage;
        core::applyStage(s, stage);
        s.samples = 4;
        s.rotateX = 10.0f;
        s.rotateY = -25.0f;
        s.showNormals = stage == core::Stage::Diffuse;
        render::Framebuffer framebuffer(WIDTH, HEIGHT, 4);
        framebuffer.bind();
        sRenderer->render(s, WIDTH, HEIGHT);
        ASSERT_TRUE(sRenderer->drawnRegion());
        const render::DrawnRegion region = *sRenderer->drawnRegion();
        EXPECT_LT(region.width * region.height, WIDTH * HEIGHT) << "the scene leaves some of the screen";
        framebuffer.resolve(sRenderer->drawnRegion());
        const core::Image part = render::readPixels(WIDTH, HEIGHT);
        const glm::vec3 behind = s.eye * 2.0f;
        framebuffer.bind();
        sRenderer->render(s, WIDTH, HEIGHT, std::span<const glm::vec3>(&behind, 1));
        EXPECT_EQ(sRenderer->drawnRegion()->width * sRenderer->drawnRegion()->height, WIDTH * HEIGHT);
        framebuffer.resolve(sRenderer->drawnRegion());
        const core::Image whole = render::readPixels(WIDTH, HEIGHT);
        EXPECT_TRUE(part.pixels == whole.pixels) << core::stageName(stage);
    }
}
