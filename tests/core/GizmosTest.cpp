// The lines that show the equations' vectors and the lights: where they start, which way they
// point, in which colours, and which lights each kind mask draws.
#include "core/Gizmos.h"
#include "core/Shapes.h"

#include <glm/geometric.hpp>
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
    // n, one l per light, v, r: each a shaft and two strokes of a head.
    ASSERT_EQ(arrows.indices.size(), 2 * 3 * (3 + s.lights.size()));
    const SurfacePoint p = surfacePoint(s, hit);
    for (std::size_t arrow = 0; arrow < 3 + s.lights.size(); ++arrow)
        EXPECT_LT(glm::length(start(arrows, 3 * arrow) - p.position), 1e-6f) << "arrow " << arrow;
    EXPECT_GT(glm::dot(direction(arrows, 0), p.normal), 0.9999f);  // n, turned with the object
    EXPECT_EQ(colour(arrows, 0), NORMAL_ARROW);
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        const LightSource& light = s.lights[i];
        const glm::vec3 l = light.kind == LightKind::Directional ? glm::normalize(-light.direction)
                                                                 : glm::normalize(light.position - p.position);
        EXPECT_GT(glm::dot(direction(arrows, 3 * (1 + i)), l), 0.9999f) << "light " << i;
        EXPECT_EQ(colour(arrows, 3 * (1 + i)), light.color) << "light " << i;
    }
    const std::size_t v = 3 * (1 + s.lights.size());
    EXPECT_GT(glm::dot(direction(arrows, v), glm::normalize(s.eye - p.position)), 0.9999f);
    EXPECT_EQ(colour(arrows, v), VIEW_ARROW);
    EXPECT_EQ(colour(arrows, v + 3), MIRROR_ARROW);
    const glm::vec3 l0 = glm::normalize(-s.lights[0].direction);
    EXPECT_GT(glm::dot(direction(arrows, v + 3), glm::reflect(-l0, p.normal)), 0.9999f);  // r = 2 (n.l) n - l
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
