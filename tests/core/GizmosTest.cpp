// The lines that show the equations' vectors and the lights: where they start, which way they
// point, in which colours, and which lights each kind mask draws.
#include "core/Gizmos.h"
#include "core/Shapes.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

using namespace lightlab::core;

namespace {
// The first vertex of line `i` and its direction (unit).
glm::vec3 start(const Mesh& m, std::size_t line) { return m.vertices[m.indices[2 * line]].position; }
glm::vec3 direction(const Mesh& m, std::size_t line) {
    return glm::normalize(m.vertices[m.indices[2 * line + 1]].position - start(m, line));
}
glm::vec3 colour(const Mesh& m, std::size_t line) { return m.vertices[m.indices[2 * line]].color; }
}  // namespace

TEST(Gizmos, ProbeArrowsStartAtTheSurfaceAndPointAlongTheEquationsVectors) {
    SceneState s;
    applyStage(s, Stage::Lights);  // three lights of three kinds
    s.rotateY = 30;
    RayHit hit;
    hit.objectPosition = {0.2f, 0.9f, 0.1f};
    hit.objectNormal = glm::normalize(glm::vec3(0.1f, 1.0f, 0.0f));
    const Mesh arrows = probeArrows(s, hit);
    ASSERT_EQ(arrows.primitive, Primitive::Lines);
    // n, one l per light, v, r: each a shaft and two strokes of a head, or, seen end-on (v always:
    // it points at the eye), a shaft, a ring of 16 strokes about the tip and a dot of two.
    const std::vector<ProbeVector> vectors = probeVectors(s, hit);
    ASSERT_EQ(vectors.size(), 3 + s.lights.size());
    const SurfacePoint p = surfacePoint(s, hit);
    std::size_t line = 0;
    for (const ProbeVector& v : vectors) {
        const glm::vec3 toEye = glm::normalize(s.eye - v.tip());
        const bool endOn = std::abs(glm::dot(v.direction, toEye)) >= std::cos(glm::radians(END_ON_DEGREES));
        EXPECT_LT(glm::length(start(arrows, line) - p.position), 1e-6f) << v.name;
        EXPECT_GT(glm::dot(direction(arrows, line), v.direction), 0.9999f) << v.name;
        EXPECT_EQ(colour(arrows, line), v.color) << v.name;
        if (v.name == "v") {
            EXPECT_TRUE(endOn);
        }
        if (endOn)  // the ring's strokes end at the ring's radius from the tip, across the line of sight
            for (std::size_t k = 1; k <= 16; ++k) {
                const glm::vec3 a = start(arrows, line + k);
                EXPECT_NEAR(glm::length(a - v.tip()), v.length * 0.14f, 1e-4f) << v.name;
                EXPECT_NEAR(glm::dot(a - v.tip(), toEye), 0.0f, 1e-4f) << v.name;
            }
        line += endOn ? 19 : 3;
    }
    EXPECT_EQ(arrows.indices.size(), 2 * line);
    EXPECT_GT(glm::dot(vectors[0].direction, p.normal), 0.9999f);  // n, turned with the object
    EXPECT_EQ(vectors[0].color, NORMAL_ARROW);
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        const LightSource& light = s.lights[i];
        const glm::vec3 l = light.kind == LightKind::Directional ? glm::normalize(-light.direction)
                                                                 : glm::normalize(light.position - p.position);
        EXPECT_GT(glm::dot(vectors[1 + i].direction, l), 0.9999f) << "light " << i;
        EXPECT_EQ(vectors[1 + i].color, light.color) << "light " << i;
    }
    const ProbeVector& v = vectors[1 + s.lights.size()];
    EXPECT_GT(glm::dot(v.direction, glm::normalize(s.eye - p.position)), 0.9999f);
    EXPECT_EQ(v.color, VIEW_ARROW);
    EXPECT_EQ(vectors.back().color, MIRROR_ARROW);
    const glm::vec3 l0 = glm::normalize(-s.lights[0].direction);
    EXPECT_GT(glm::dot(vectors.back().direction, glm::reflect(-l0, p.normal)), 0.9999f);  // r = 2 (n.l) n - l
    // --vector-length: every arrow that long.
    s.vectorLength = 1.5f;
    for (const ProbeVector& w : probeVectors(s, hit)) EXPECT_NEAR(glm::length(w.tip() - w.from), 1.5f, 1e-5f) << w.name;
}

TEST(Gizmos, EachKindOfLightHasItsGizmoAndTheMaskChoosesThem) {
    SceneState s;
    applyStage(s, Stage::Lights);  // directional, point, spot
    const std::size_t all = lightGizmos(s).indices.size();
    const std::size_t directional = lightGizmos(s, 1).indices.size(), point = lightGizmos(s, 2).indices.size(),
                      spot = lightGizmos(s, 4).indices.size();
    EXPECT_EQ(directional, 2u * 3);      // an arrow: shaft and head
    EXPECT_EQ(point, 2u * 3 * 16);       // three circles
    EXPECT_EQ(spot, 2u * 2 * (24 + 4));  // two cones: a circle and four sides each
    EXPECT_EQ(all, directional + point + spot);
    EXPECT_TRUE(lightGizmos(s, 0).indices.empty());
    // The point light's sphere is around its position, in its colour.
    const Mesh sphere = lightGizmos(s, 2);
    for (const Vertex& v : sphere.vertices) {
        EXPECT_NEAR(glm::length(v.position - s.lights[1].position), 0.08f, 1e-5f);
        EXPECT_EQ(v.color, s.lights[1].color);
    }
}

// A directional light along an axis (the sheet's, straight down) would hide that axis's line:
// its arrow runs beside it, still along L; an arrow off the axes still ends towards the origin.
TEST(Gizmos, ADirectionalLightsArrowNeverLiesOnAnAxis) {
    SceneState s;
    for (glm::vec3 dir : {glm::vec3(0, -1, 0), glm::vec3(0, 1, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 0, -1),
                          glm::vec3(0.02f, -1, 0.01f)}) {
        s.lights[0].direction = dir;
        const Mesh arrow = lightGizmos(s, 1);
        const glm::vec3 d = glm::normalize(dir);
        EXPECT_NEAR(glm::dot(direction(arrow, 0), d), 1.0f, 1e-5f);
        for (const Vertex& v : arrow.vertices)  // off the axis's line by a third of a unit at least
            EXPECT_GT(glm::length(v.position - glm::dot(v.position, d) * d), 0.3f) << dir.x << "," << dir.y << "," << dir.z;
    }
    s.lights[0].direction = glm::vec3(1, -1, -1);
    const Mesh arrow = lightGizmos(s, 1);
    const glm::vec3 from = start(arrow, 0);
    EXPECT_NEAR(glm::length(glm::cross(from, direction(arrow, 0))), 0.0f, 1e-4f);  // on the line through the origin
}

TEST(Gizmos, NormalLinesFollowEveryVertexsNormal) {
    const Mesh cube = makeObjectMesh(meshParams(SceneState{}));
    const Mesh lines = normalLines(cube, 0.15f);
    ASSERT_EQ(lines.indices.size(), 2 * cube.vertices.size());
    for (std::size_t i = 0; i < cube.vertices.size(); ++i) {
        EXPECT_EQ(start(lines, i), cube.vertices[i].position);
        EXPECT_GT(glm::dot(direction(lines, i), cube.vertices[i].normal), 0.9999f);
        EXPECT_EQ(colour(lines, i), NORMAL_LINE);
    }
    Mesh both = lines;
    append(both, lines);
    EXPECT_EQ(both.indices.back(), std::uint32_t(2 * lines.vertices.size() - 1));
}
