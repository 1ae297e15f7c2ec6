// The lit cube against the CPU reference of the equations, at probe points found by projecting
// points of its faces with the program's own matrices.
#include "support/GlFixture.h"

#include <algorithm>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <random>

using namespace lightlab;
using lightlab::test::pixelNear;

namespace {

struct FaceProbe {
    glm::vec3 worldNormal;
    std::vector<std::array<int, 2>> pixels;
};

// The cube's faces that face the camera squarely enough to hold probes, each with the pixels of
// a 5 x 5 grid of points inside it (0.35 from its edges, so no probe sits on an edge pixel).
std::vector<FaceProbe> visibleFaces(const core::SceneState& s) {
    const glm::mat4 model = core::modelMatrix(s);
    const glm::mat3 normalMatrix = core::normalMatrix(model);
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    std::vector<FaceProbe> faces;
    for (int k = 0; k < 3; ++k)
        for (float sign : {1.0f, -1.0f}) {
            const glm::vec3 n = sign * axes[k], u = axes[(k + 1) % 3], v = axes[(k + 2) % 3];
            const glm::vec3 centre = glm::vec3(model * glm::vec4(n, 1));
            const glm::vec3 worldNormal = glm::normalize(normalMatrix * n);
            // Grazing faces cover few pixels; keep those seen at more than ~17 degrees.
            if (glm::dot(worldNormal, glm::normalize(glm::vec3(5, 5, 5) - centre)) < 0.3f) continue;
            FaceProbe face{worldNormal, {}};
            for (float a : {-0.65f, -0.3f, 0.0f, 0.3f, 0.65f})
                for (float b : {-0.65f, -0.3f, 0.0f, 0.3f, 0.65f})
                    if (auto p = test::GlTest::project(glm::vec3(model * glm::vec4(n + a * u + b * v, 1))))
                        face.pixels.push_back(*p);
            faces.push_back(face);
        }
    return faces;
}

class CubeProbe : public test::GlTest {};

}  // namespace

TEST_F(CubeProbe, RandomStatesMatchTheReference) {
    std::mt19937 random(20261213);  // fixed: a failure names its state and reproduces
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), angle(-180.0f, 180.0f), coord(-1.0f, 1.0f);
    int probes = 0;
    for (int i = 0; i < 60; ++i) {
        core::SceneState s;
        s.stage = i % 6 == 0 ? core::Stage::Ambient : core::Stage::Diffuse;
        s.twoSided = i % 5 == 0;
        s.axes = false;  // the axes pierce the face centres
        s.lights[0].ambient = unit(random);
        s.lights[0].color = {unit(random), unit(random), unit(random)};
        glm::vec3 d;
        do d = {coord(random), coord(random), coord(random)};
        while (glm::length(d) < 0.1f);
        s.lights[0].direction = glm::normalize(d);
        s.objectColor = glm::vec3(unit(random), unit(random), unit(random));
        s.rotateX = angle(random);
        s.rotateY = angle(random);
        const core::Image image = draw(s);
        const auto faces = visibleFaces(s);
        ASSERT_FALSE(faces.empty());
        for (const FaceProbe& f : faces) {
            const glm::vec3 expected = core::shade(s.lightingModel(), s.light(), *s.objectColor, f.worldNormal);
            for (const auto& p : f.pixels) {
                ASSERT_TRUE(pixelNear(image, p, expected))
                    << "state " << i << ": ambient " << s.lights[0].ambient << ", rotate " << s.rotateX << ", " << s.rotateY
                    << ", light dir " << s.lights[0].direction.x << "," << s.lights[0].direction.y << "," << s.lights[0].direction.z
                    << ", face normal " << f.worldNormal.x << "," << f.worldNormal.y << "," << f.worldNormal.z;
                ++probes;
            }
        }
    }
    EXPECT_GT(probes, 60 * 25);  // at least one face's full grid per state
}

// What a student's program reaches without a clamp: an ambient above 1 or below 0 (F2 or F1
// pressed on), a light brighter than 1. The sum is drawn clamped, as a GPU writes it.
TEST_F(CubeProbe, AmbientAndLightColourBeyondOneAreDrawnClamped) {
    std::mt19937 random(20261222);
    std::uniform_real_distribution<float> ambient(-0.6f, 1.8f), colour(0.0f, 1.6f), unit(0.0f, 1.0f),
        angle(-180.0f, 180.0f);
    int probes = 0, clamped = 0;
    for (int i = 0; i < 20; ++i) {
        core::SceneState s;
        s.axes = false;
        s.lights[0].ambient = i == 0 ? 1.1f : ambient(random);
        s.lights[0].color = {colour(random), colour(random), colour(random)};
        s.objectColor = glm::vec3(unit(random), unit(random), unit(random));
        s.rotateX = angle(random);
        s.rotateY = angle(random);
        const core::Image image = draw(s);
        for (const FaceProbe& f : visibleFaces(s)) {
            const glm::vec3 expected = core::shade(s.lightingModel(), s.light(), *s.objectColor, f.worldNormal);
            const glm::vec3 sum = *s.objectColor * s.lights[0].color *
                                  (s.lights[0].ambient + std::max(0.0f, glm::dot(f.worldNormal, -s.lights[0].direction)));
            clamped += glm::any(glm::greaterThan(sum, glm::vec3(1.0f))) || glm::any(glm::lessThan(sum, glm::vec3(0.0f)));
            for (const auto& p : f.pixels) {
                ASSERT_TRUE(pixelNear(image, p, expected)) << "state " << i << ": ambient " << s.lights[0].ambient;
                ++probes;
            }
        }
    }
    EXPECT_GT(probes, 20 * 25);
    EXPECT_GT(clamped, 10);  // the states do reach beyond [0, 1]
}

TEST_F(CubeProbe, AmbientStageIgnoresTheLightDirection) {
    core::SceneState s;
    s.stage = core::Stage::Ambient;
    s.lights[0].ambient = 0.7f;
    s.axes = false;
    s.lights[0].direction = {0, -1, 0};
    const core::Image down = draw(s);
    s.lights[0].direction = glm::normalize(glm::vec3(1, 2, -3));
    const core::Image other = draw(s);
    EXPECT_EQ(down.pixels, other.pixels);
    // And it is eq. 1: (0, 1, 0) * 1 * 0.7 on every face.
    for (const auto& f : visibleFaces(s))
        for (const auto& p : f.pixels) ASSERT_TRUE(pixelNear(down, p, {0, 0.7f, 0}));
}

TEST_F(CubeProbe, DiffuseStageFollowsTheLightDirection) {
    core::SceneState s;
    s.axes = false;
    const core::Image down = draw(s);
    s.lights[0].direction = glm::normalize(glm::vec3(-1, 0, 0));
    const core::Image side = draw(s);
    EXPECT_NE(down.pixels, side.pixels);
    // Unrotated, light straight down: the top face gets 0.5 + 1, the +X and +Z faces 0.5.
    s.lights[0].direction = {0, -1, 0};
    const auto top = project({0, 1, 0}), front = project({0, 0, 1}), right = project({1, 0, 0});
    ASSERT_TRUE(top && front && right);
    EXPECT_TRUE(pixelNear(down, *top, {0, 1, 0}));
    EXPECT_TRUE(pixelNear(down, *front, {0, 0.5f, 0}));
    EXPECT_TRUE(pixelNear(down, *right, {0, 0.5f, 0}));
}

TEST_F(CubeProbe, RotatedCubeShadingFollowsItsFaces) {
    // Turned 90 degrees about X, the cube's -Z face looks up and its +Y face towards +Z. With the
    // normal matrix the face now on top is fully lit; without it, the shading would stay where
    // the unrotated normals say.
    core::SceneState s;
    s.axes = false;
    s.rotateX = 90;
    const core::Image image = draw(s);
    const glm::mat4 model = core::modelMatrix(s);
    const glm::vec3 topCentre = glm::vec3(model * glm::vec4(0, 0, -1, 1));  // the object's -Z face
    ASSERT_NEAR(topCentre.y, 1.0f, 1e-5f);
    const auto top = project(topCentre);
    ASSERT_TRUE(top);
    EXPECT_TRUE(pixelNear(image, *top, {0, 1, 0}));  // lit: world normal (0, 1, 0)
    // Unrotated, that face's normal (0, 0, -1) would get no diffuse light: 0.5.
    EXPECT_FALSE(pixelNear(image, *top, {0, 0.5f, 0}));
    // The face on the camera's +Z side is the object's +Y face now; it gets 0.5.
    const auto front = project(glm::vec3(model * glm::vec4(0, 1, 0, 1)));
    ASSERT_TRUE(front);
    EXPECT_TRUE(pixelNear(image, *front, {0, 0.5f, 0}));
}

TEST_F(CubeProbe, GreenCubeUnderBlueLightIsBlack) {
    core::SceneState s;
    s.axes = false;
    s.lights[0].color = {0, 0, 1};
    const core::Image image = draw(s);
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) ASSERT_EQ(image.pixels[i + 1], 0);  // no green anywhere
    EXPECT_TRUE(pixelNear(image, *project({0, 1, 0}), {0, 0, 0}));
}

TEST_F(CubeProbe, AxesAreUnlit) {
    // The axes keep their pure colours whatever the light: they never go through lighting.
    core::SceneState s;
    s.lights[0].ambient = 0.0f;
    s.lights[0].color = {0.2f, 0.2f, 0.2f};
    const core::Image image = draw(s);
    const glm::vec3 colors[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int k = 0; k < 3; ++k) {
        const glm::vec3 tip = colors[k] * 2.2f;  // outside the cube, inside the picture
        const auto p = project(tip);
        ASSERT_TRUE(p);
        bool found = false;  // a line is one pixel wide: look in the 3 x 3 block around the point
        for (int dy = -1; dy <= 1 && !found; ++dy)
            for (int dx = -1; dx <= 1 && !found; ++dx) {
                const auto c = image.at((*p)[0] + dx, (*p)[1] + dy);
                found = c[0] == 255 * int(colors[k].r) && c[1] == 255 * int(colors[k].g) && c[2] == 255 * int(colors[k].b);
            }
        EXPECT_TRUE(found) << "axis " << k;
    }
}

TEST_F(CubeProbe, BackgroundIsBlackAndNoPixelIsTranslucent) {
    const core::Image image = draw(core::SceneState{});
    EXPECT_EQ(image.at(0, 0)[0] + image.at(0, 0)[1] + image.at(0, 0)[2], 0);
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) ASSERT_EQ(image.pixels[i], 255);
}
