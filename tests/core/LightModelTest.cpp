// The CPU reference of LIGHTING.md's whole model against values worked out by hand (each in the
// comment beside it), and against core::shade() where the two models meet.
#include "core/LightModel.h"

#include "core/Lighting.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <limits>
#include <random>
#include <vector>

using namespace lightlab::core;

namespace {

constexpr double EPS = 1e-12;

void expectVec(glm::dvec3 got, glm::dvec3 want, double eps = EPS) {
    EXPECT_NEAR(got.x, want.x, eps);
    EXPECT_NEAR(got.y, want.y, eps);
    EXPECT_NEAR(got.z, want.z, eps);
}

LightSource directional(glm::vec3 direction, glm::vec3 color = glm::vec3(1.0f), float ambient = 0.0f) {
    LightSource l;
    l.kind = LightKind::Directional;
    l.direction = direction;
    l.color = color;
    l.ambient = ambient;
    return l;
}

LightSource point(glm::vec3 position, glm::vec3 attenuation, glm::vec3 color = glm::vec3(1.0f), float ambient = 0.0f) {
    LightSource l;
    l.kind = LightKind::Point;
    l.position = position;
    l.attenuation = attenuation;
    l.color = color;
    l.ambient = ambient;
    return l;
}

LightSource spot(glm::vec3 position, glm::vec3 axis, float inner, float outer, float ambient = 0.0f) {
    LightSource l = point(position, {1, 0, 0}, glm::vec3(1.0f), ambient);  // a point light with a cone
    l.kind = LightKind::Spot;
    l.direction = axis;
    l.innerDegrees = inner;
    l.outerDegrees = outer;
    return l;
}

// A point at the origin of the floor y = 0, facing up.
SurfaceInput floorPoint(glm::dvec3 eye = {0, 5, 0}) {
    SurfaceInput s;
    s.position = {0, 0, 0};
    s.normal = {0, 1, 0};
    s.eye = eye;
    s.materialColor = {1, 1, 1};
    return s;
}

LightingResult one(const SurfaceInput& s, const LightSource& light) {
    const LightSource lights[] = {light};
    return evaluateLighting(s, lights);
}

}  // namespace

// Directions are given as whole numbers, exact in float, such as (-3, -4, 0) for (-0.6, -0.8, 0)
// and (-24, -7, 0) for (-0.96, -0.28, 0): the model normalises them in double.

// ---- each kind of light ---------------------------------------------------------------------

TEST(LightModel, DirectionalLight) {
    // L = (-3, -4, 0) normalised = (-0.6, -0.8, 0), so l = (0.6, 0.8, 0); n = (0, 1, 0):
    // d = dot(n, l) = 0.8, att = spot = 1. C_m = (0.5, 1, 0.2), C = (1, 0.5, 1), A = 0.1:
    // share = C * C_m * (0.1 + 0.8) = (0.5 * 0.9, 0.5 * 0.9, 0.2 * 0.9) = (0.45, 0.45, 0.18).
    SurfaceInput s = floorPoint();
    s.materialColor = {0.5, 1, 0.2};
    const LightingResult r = one(s, directional({-3, -4, 0}, {1, 0.5f, 1}, 0.1f));
    ASSERT_EQ(r.lights.size(), 1u);
    const LightTerm& t = r.lights[0];
    expectVec(t.l, {0.6, 0.8, 0}, 1e-7);  // float input: (-3, -4, 0) is exact, its normalisation in double
    EXPECT_NEAR(t.dotNL, 0.8, 1e-7);
    EXPECT_NEAR(t.diffuse, 0.8, 1e-7);
    EXPECT_EQ(t.attenuation, 1.0);
    EXPECT_EQ(t.spot, 1.0);
    EXPECT_EQ(t.distance, 0.0);
    EXPECT_FALSE(t.flipped);
    expectVec(t.share, {0.45, 0.45, 0.18}, 1e-7);
    expectVec(r.sum, {0.45, 0.45, 0.18}, 1e-7);
    expectVec(r.color, {0.45, 0.45, 0.18}, 1e-7);
}

TEST(LightModel, DirectionalLightWithPhongHighlightInTheMirrorDirection) {
    // l = (0.6, 0.8, 0), n = (0, 1, 0): r = 2 * 0.8 * n - l = (-0.6, 0.8, 0). The eye at
    // (-3, 4, 0) from p = 0: v = (-0.6, 0.8, 0) = r, s = 1^32 = 1. C_m = 0.5, A = 0.1, k_s = 0.5:
    // C_f = 0.5 * (0.1 + 0.8) + 0.5 * 1 = 0.95.
    SurfaceInput s = floorPoint({-3, 4, 0});
    s.materialColor = glm::dvec3(0.5);
    s.specular = 0.5;
    const LightingResult r = one(s, directional({-3, -4, 0}, glm::vec3(1.0f), 0.1f));
    expectVec(r.v, {-0.6, 0.8, 0});
    expectVec(r.lights[0].reflected, {-0.6, 0.8, 0}, 1e-7);
    EXPECT_NEAR(r.lights[0].specular, 1.0, 1e-6);
    expectVec(r.color, glm::dvec3(0.95), 1e-6);
}

TEST(LightModel, PointLight) {
    // P = (3, 4, 0), p = 0: P - p = (3, 4, 0), d = 5, l = (0.6, 0.8, 0), d_i = 0.8.
    // att = 1 / (1 + 0.1 * 5 + 0.02 * 25) = 1 / (1 + 0.5 + 0.5) = 0.5.
    // C_m = (0.5, 1, 0.2), A = 0.2: share = 0.5 * C_m * (0.2 + 0.8) = (0.25, 0.5, 0.1).
    // The eye at (-3, 4, 0): v = r = (-0.6, 0.8, 0), s = 1; with k_s = 0.4 the share is
    // 0.5 * (C_m * 1 + 0.4) = (0.45, 0.7, 0.3).
    SurfaceInput s = floorPoint({-3, 4, 0});
    s.materialColor = {0.5, 1, 0.2};
    const LightSource light = point({3, 4, 0}, {1, 0.1f, 0.02f}, glm::vec3(1.0f), 0.2f);
    LightingResult r = one(s, light);
    const LightTerm& t = r.lights[0];
    expectVec(t.l, {0.6, 0.8, 0});
    EXPECT_DOUBLE_EQ(t.distance, 5.0);
    EXPECT_NEAR(t.diffuse, 0.8, EPS);
    EXPECT_NEAR(t.attenuation, 0.5, 1e-7);  // 0.1 and 0.02 are floats
    EXPECT_EQ(t.spot, 1.0);
    expectVec(r.color, {0.25, 0.5, 0.1}, 1e-7);

    s.specular = 0.4;
    r = one(s, light);
    EXPECT_NEAR(r.lights[0].specular, 1.0, EPS);
    expectVec(r.color, {0.45, 0.7, 0.3}, 1e-7);

    // Unlike a directional light, l depends on p: at p = (3, 0, 0), P - p = (0, 4, 0), l = (0, 1, 0),
    // d = 4, att = 1 / (1 + 0.4 + 0.32) = 1 / 1.72.
    s.position = {3, 0, 0};
    r = one(s, light);
    expectVec(r.lights[0].l, {0, 1, 0});
    EXPECT_NEAR(r.lights[0].attenuation, 1.0 / 1.72, 1e-7);
}

TEST(LightModel, SpotLightInsideTheInnerCone) {
    // P = (0, 4, 0) pointing down S = (0, -1, 0), p = 0: -l = (0, -1, 0), dot(-l, S) = 1 >= cos 20:
    // spot = 1 (clamp of (1 - cos 30) / (cos 20 - cos 30) > 1). d = 4, att = 1, d_i = 1: C_f = 1 * C_m.
    SurfaceInput s = floorPoint();
    s.materialColor = {0.3, 0.6, 0.9};
    const LightingResult r = one(s, spot({0, 4, 0}, {0, -1, 0}, 20, 30));
    EXPECT_EQ(r.lights[0].spot, 1.0);
    EXPECT_DOUBLE_EQ(r.lights[0].distance, 4.0);
    expectVec(r.color, {0.3, 0.6, 0.9});
}

TEST(LightModel, SpotLightOutsideTheOuterCone) {
    // p = (8, 0, 0): P - p = (-8, 4, 0), -l = (8, -4, 0) / sqrt 80, dot(-l, S) = 4 / sqrt 80 = 0.4472
    // (63.4 degrees off the axis) < cos 30 = 0.8660: spot = clamp(negative) = 0, and the light's
    // ambient goes with it: C_f = 0 although A = 0.5.
    SurfaceInput s = floorPoint();
    s.position = {8, 0, 0};
    const LightingResult r = one(s, spot({0, 4, 0}, {0, -1, 0}, 20, 30, 0.5f));
    EXPECT_EQ(r.lights[0].spot, 0.0);
    EXPECT_GT(r.lights[0].diffuse, 0.0);  // the surface faces the light; only the cone cuts it off
    expectVec(r.color, {0, 0, 0});
}

TEST(LightModel, SpotLightSoftEdge) {
    // p = (3, 0, 0): P - p = (-3, 4, 0), d = 5, l = (-0.6, 0.8, 0), dot(-l, S) = 0.8 (36.87 degrees).
    // inner 30, outer 45: cos 30 = sqrt 3 / 2 = 0.8660254038, cos 45 = sqrt 2 / 2 = 0.7071067812,
    // spot = (0.8 - 0.7071067812) / (0.8660254038 - 0.7071067812) = 0.0928932188 / 0.1589186226
    //      = 0.5845332491.
    // d_i = dot(n, l) = 0.8, att = 1, C_m = 1, A = 0.2: C_f = 0.5845332491 * (0.2 + 0.8) = 0.5845332491.
    SurfaceInput s = floorPoint();
    s.position = {3, 0, 0};
    const LightingResult r = one(s, spot({0, 4, 0}, {0, -1, 0}, 30, 45, 0.2f));
    EXPECT_NEAR(r.lights[0].spot, 0.5845332491, 1e-9);
    EXPECT_NEAR(r.lights[0].diffuse, 0.8, EPS);
    expectVec(r.color, glm::dvec3(0.5845332491), 1e-7);
}

TEST(LightModel, SpotLightAxisIsNormalised) {
    // The same point with the axis given as (0, -7, 0): the same factor.
    SurfaceInput s = floorPoint();
    s.position = {3, 0, 0};
    EXPECT_NEAR(one(s, spot({0, 4, 0}, {0, -7, 0}, 30, 45)).lights[0].spot, 0.5845332491, 1e-9);
}

TEST(LightModel, SpotLightHardEdgeWhereInnerEqualsOuter) {
    // inner = outer = 40 degrees, cos 40 = 0.7660444431.
    // p = (3, 0, 0): dot(-l, S) = 0.8 >= 0.7660 (36.87 degrees, inside): spot = 1.
    // p = (4, 0, 0): -l = (4, -4, 0) / sqrt 32, dot(-l, S) = 0.7071 < 0.7660 (45 degrees, outside): 0.
    // Both sides close to the edge, where a soft edge of any width would give a fraction.
    SurfaceInput s = floorPoint();
    const LightSource light = spot({0, 4, 0}, {0, -1, 0}, 40, 40, 0.25f);
    s.position = {3, 0, 0};
    LightingResult r = one(s, light);
    EXPECT_EQ(r.lights[0].spot, 1.0);
    expectVec(r.sum, glm::dvec3(1.05), 1e-7);  // C_m (A + d_i) = 0.25 + 0.8
    expectVec(r.color, glm::dvec3(1.0));        // clamped
    s.position = {4, 0, 0};
    r = one(s, light);
    EXPECT_EQ(r.lights[0].spot, 0.0);
    expectVec(r.color, {0, 0, 0});
    // Just inside and just outside 40 degrees: tan 39.9 = 0.8361, tan 40.1 = 0.8421 (times 4).
    s.position = {4 * 0.8361, 0, 0};
    EXPECT_EQ(one(s, light).lights[0].spot, 1.0);
    s.position = {4 * 0.8421, 0, 0};
    EXPECT_EQ(one(s, light).lights[0].spot, 0.0);
    // Exactly on the edge, where the comparison decides: inner = outer = 0, p straight under the
    // light, dot(-l, S) = 1 = cos 0 exactly: inside (>=), spot = 1; a step aside, outside.
    const LightSource beam = spot({0, 4, 0}, {0, -1, 0}, 0, 0);
    s.position = {0, 0, 0};
    EXPECT_EQ(one(s, beam).lights[0].spot, 1.0);
    s.position = {0.01, 0, 0};
    EXPECT_EQ(one(s, beam).lights[0].spot, 0.0);
}

// ---- attenuation ---------------------------------------------------------------------------

TEST(LightModel, AttenuationAtTwoDistances) {
    // P = (0, 3, 0), (k_c, k_l, k_q) = (1, 0.5, 0.25), straight above p (d_i = 1), C_m = 1, A = 0.
    // p = (0, 0, 0): d = 3, att = 1 / (1 + 1.5 + 2.25) = 1 / 4.75 = 0.2105263158.
    // p = (0, 2, 0): d = 1, att = 1 / (1 + 0.5 + 0.25) = 1 / 1.75 = 0.5714285714.
    const LightSource light = point({0, 3, 0}, {1, 0.5f, 0.25f});
    SurfaceInput s = floorPoint({0, 10, 0});
    LightingResult r = one(s, light);
    EXPECT_DOUBLE_EQ(r.lights[0].distance, 3.0);
    EXPECT_NEAR(r.lights[0].attenuation, 0.2105263158, 1e-10);
    expectVec(r.color, glm::dvec3(0.2105263158), 1e-10);
    s.position = {0, 2, 0};
    r = one(s, light);
    EXPECT_DOUBLE_EQ(r.lights[0].distance, 1.0);
    EXPECT_NEAR(r.lights[0].attenuation, 0.5714285714, 1e-10);
    expectVec(r.color, glm::dvec3(0.5714285714), 1e-10);
}

TEST(LightModel, InverseSquareAttenuation) {
    // (0, 0, 1): att = 1 / d^2; P = (3, 4, 0), d = 5: 1 / 25 = 0.04; d_i = 0.8: C_f = 0.032.
    const LightingResult r = one(floorPoint(), point({3, 4, 0}, {0, 0, 1}));
    EXPECT_NEAR(r.lights[0].attenuation, 0.04, EPS);
    expectVec(r.color, glm::dvec3(0.032));
}

TEST(LightModel, AmbientIsScaledByAttenuationAndSpot) {
    // A point light under the floor (n faces away, d_i = 0, s_i = 0): only C_m * A, times att.
    // P = (0, -1, 0), d = 1, k = (1, 1, 2): att = 1 / 4. A = 0.4, C = (1, 0.5, 1),
    // C_m = (1, 1, 0.5): share = 0.25 * C * C_m * 0.4 = (0.1, 0.05, 0.05).
    SurfaceInput s = floorPoint();
    s.materialColor = {1, 1, 0.5};
    s.specular = 1;
    LightingResult r = one(s, point({0, -1, 0}, {1, 1, 2}, {1, 0.5f, 1}, 0.4f));
    EXPECT_EQ(r.lights[0].diffuse, 0.0);
    EXPECT_EQ(r.lights[0].specular, 0.0);
    expectVec(r.color, {0.1, 0.05, 0.05}, 1e-7);  // A = 0.4f

    // A spot light under the floor at (3, -4, 0) pointing up: dot(-l, S) = 0.8 in the soft edge
    // between 30 and 45 degrees (spot = 0.5845332491, as in SpotLightSoftEdge); d = 5, k = (1, 0, 0):
    // att = 1. A = 0.5, C_m = (1, 1, 0.5): share = 0.5845332491 * 0.5 * C_m = (0.2922666246, same, 0.1461333123).
    s.position = {0, 0, 0};
    r = one(s, spot({3, -4, 0}, {0, 1, 0}, 30, 45, 0.5f));
    EXPECT_EQ(r.lights[0].diffuse, 0.0);
    expectVec(r.color, {0.2922666246, 0.2922666246, 0.1461333123}, 1e-9);
}

// ---- Phong against Blinn-Phong ---------------------------------------------------------------

TEST(LightModel, PhongAgainstBlinnPhongWithTheEyeStraightAbove) {
    // n = (0, 1, 0), l = (0.6, 0.8, 0), v = (0, 1, 0) (eye at (0, 5, 0)).
    // Phong: r = (-0.6, 0.8, 0), dot(r, v) = 0.8; alpha 2: s = 0.64; alpha 32: 0.8^32 = 0.0007922816.
    // Blinn: l + v = (0.6, 1.8, 0), |l + v| = sqrt 3.6, h = (0.6, 1.8, 0) / sqrt 3.6,
    //   dot(n, h) = 1.8 / sqrt 3.6 = sqrt(0.9); alpha 2: s = 0.9; alpha 32: 0.9^16 = 0.1853020189.
    SurfaceInput s = floorPoint({0, 5, 0});
    const LightSource light = directional({-3, -4, 0});
    s.shininess = 2;
    s.model = SpecularModel::Phong;
    EXPECT_NEAR(one(s, light).lights[0].specular, 0.64, 1e-7);
    expectVec(one(s, light).lights[0].reflected, {-0.6, 0.8, 0}, 1e-7);
    s.model = SpecularModel::BlinnPhong;
    EXPECT_NEAR(one(s, light).lights[0].specular, 0.9, 1e-7);
    expectVec(one(s, light).lights[0].reflected, glm::dvec3(0.6, 1.8, 0) / std::sqrt(3.6), 1e-7);
    s.shininess = 32;
    s.model = SpecularModel::Phong;
    EXPECT_NEAR(one(s, light).lights[0].specular, 0.0007922816, 1e-9);
    s.model = SpecularModel::BlinnPhong;
    EXPECT_NEAR(one(s, light).lights[0].specular, 0.1853020189, 1e-7);
}

TEST(LightModel, PhongAgainstBlinnPhongAtAGrazingLight) {
    // l = (0.96, 0.28, 0) (16.3 degrees above the surface), alpha 4, n = (0, 1, 0).
    // v = (0, 1, 0): Phong r = 2 * 0.28 * n - l = (-0.96, 0.28, 0), dot(r, v) = 0.28, s = 0.28^4 = 0.00614656;
    //   Blinn l + v = (0.96, 1.28, 0), length sqrt(0.9216 + 1.6384) = 1.6, h = (0.6, 0.8, 0),
    //   s = 0.8^4 = 0.4096: 67 times Phong's.
    // v = l (eye and light on the same grazing side): Phong dot(r, v) = -0.9216 + 0.0784 < 0: s = 0;
    //   Blinn h = l, s = 0.28^4 = 0.00614656.
    SurfaceInput s = floorPoint({0, 5, 0});
    s.shininess = 4;
    s.specular = 1;
    const LightSource light = directional({-24, -7, 0});
    s.model = SpecularModel::Phong;
    EXPECT_NEAR(one(s, light).lights[0].specular, 0.00614656, 1e-7);
    s.model = SpecularModel::BlinnPhong;
    EXPECT_NEAR(one(s, light).lights[0].specular, 0.4096, 1e-7);
    // With C_m = 0 only the highlight shows: C_f = k_s * s.
    s.materialColor = glm::dvec3(0.0);
    expectVec(one(s, light).color, glm::dvec3(0.4096), 1e-7);

    s.eye = {9.6, 2.8, 0};
    s.model = SpecularModel::Phong;
    EXPECT_EQ(one(s, light).lights[0].specular, 0.0);
    s.model = SpecularModel::BlinnPhong;
    EXPECT_NEAR(one(s, light).lights[0].specular, 0.00614656, 1e-7);
}

TEST(LightModel, NoHighlightOnAFaceTurnedAwayFromTheLight) {
    // l = (0.96, -0.28, 0): below the floor, dot(n, l) = -0.28 < 0.
    // Phong, v = (-0.8, 0.6, 0): r = 2 * (-0.28) * n - l = (-0.96, -0.28, 0), dot(r, v) = 0.768 - 0.168
    //   = 0.6 > 0, which would give 0.6^2 = 0.36; the rule gives 0.
    // Blinn, v = (0, 1, 0): l + v = (0.96, 0.72, 0) / 1.2 = (0.8, 0.6, 0), dot(n, h) = 0.6 > 0; again 0.
    // d_i = 0 too: C_f = C_m * A = 0.1.
    SurfaceInput s = floorPoint({-4, 3, 0});
    s.shininess = 2;
    s.specular = 1;
    const LightSource light = directional({-24, 7, 0}, glm::vec3(1.0f), 0.1f);
    s.model = SpecularModel::Phong;
    LightingResult r = one(s, light);
    EXPECT_NEAR(glm::dot(r.lights[0].reflected, r.v), 0.6, 1e-7);
    EXPECT_EQ(r.lights[0].specular, 0.0);
    EXPECT_EQ(r.lights[0].diffuse, 0.0);
    expectVec(r.color, glm::dvec3(0.1), 1e-7);
    s.eye = {0, 5, 0};
    s.model = SpecularModel::BlinnPhong;
    r = one(s, light);
    EXPECT_NEAR(glm::dot(s.normal, r.lights[0].reflected), 0.6, 1e-7);
    EXPECT_EQ(r.lights[0].specular, 0.0);
    expectVec(r.color, glm::dvec3(0.1), 1e-7);
}

TEST(LightModel, NoHighlightWhereTheLightGrazesTheSurfaceExactly) {
    // dot(n, l) = 0 (l = (1, 0, 0)): not > 0, so s = 0 even where dot(r, v) = dot(-l, v) = 1.
    SurfaceInput s = floorPoint({-5, 0, 0});
    s.specular = 1;
    EXPECT_EQ(one(s, directional({-1, 0, 0})).lights[0].specular, 0.0);
}

// ---- two-sided -------------------------------------------------------------------------------

TEST(LightModel, TwoSidedFlipsTheNormalForDiffuseAndPhongSpecular) {
    // The geometry of NoHighlightOnAFaceTurnedAwayFromTheLight (Phong): l = (0.96, -0.28, 0),
    // v = (-0.8, 0.6, 0), alpha 2, C = 1, A = 0.1, k_s = 0.5, C_m = (1, 0.5, 0).
    // One-sided: d = s = 0, C_f = C_m * 0.1 = (0.1, 0.05, 0).
    // Two-sided: n -> (0, -1, 0), dot(n, l) = 0.28: d = 0.28; r = 2 * 0.28 * (0, -1, 0) - l
    //   = (-0.96, -0.28, 0) (r does not change with the flip), dot(r, v) = 0.6, s = 0.36;
    //   C_f = C_m * (0.1 + 0.28) + 0.5 * 0.36 = (0.38 + 0.18, 0.19 + 0.18, 0.18) = (0.56, 0.37, 0.18).
    SurfaceInput s = floorPoint({-4, 3, 0});
    s.materialColor = {1, 0.5, 0};
    s.specular = 0.5;
    s.shininess = 2;
    const LightSource light = directional({-24, 7, 0}, glm::vec3(1.0f), 0.1f);
    LightingResult r = one(s, light);
    EXPECT_FALSE(r.lights[0].flipped);
    expectVec(r.color, {0.1, 0.05, 0}, 1e-7);
    s.twoSided = true;
    r = one(s, light);
    EXPECT_TRUE(r.lights[0].flipped);
    EXPECT_NEAR(r.lights[0].dotNL, -0.28, 1e-7);  // before the flip
    EXPECT_NEAR(r.lights[0].diffuse, 0.28, 1e-7);
    EXPECT_NEAR(r.lights[0].specular, 0.36, 1e-7);
    expectVec(r.color, {0.56, 0.37, 0.18}, 1e-7);
}

TEST(LightModel, TwoSidedFlipsTheNormalForBlinnPhongSpecular) {
    // Lit and seen from below: l = (0.96, -0.28, 0), the eye at (0, -5, 0), v = (0, -1, 0), alpha 2.
    // One-sided: dot(n, l) < 0: d = s = 0.
    // Two-sided: n -> (0, -1, 0): d = 0.28; l + v = (0.96, -1.28, 0) / 1.6 = h = (0.6, -0.8, 0),
    //   dot(n, h) = 0.8, s = 0.64. C_m = 0, k_s = 1: C_f = 0.64.
    // Phong there: r = (-0.96, -0.28, 0), dot(r, v) = 0.28, s = 0.0784.
    SurfaceInput s = floorPoint({0, -5, 0});
    s.materialColor = glm::dvec3(0.0);
    s.specular = 1;
    s.shininess = 2;
    s.model = SpecularModel::BlinnPhong;
    const LightSource light = directional({-24, 7, 0});
    EXPECT_EQ(one(s, light).lights[0].specular, 0.0);
    s.twoSided = true;
    LightingResult r = one(s, light);
    EXPECT_NEAR(r.lights[0].diffuse, 0.28, 1e-7);
    EXPECT_NEAR(r.lights[0].specular, 0.64, 1e-7);
    expectVec(r.color, glm::dvec3(0.64), 1e-7);
    s.model = SpecularModel::Phong;
    EXPECT_NEAR(one(s, light).lights[0].specular, 0.0784, 1e-7);
}

TEST(LightModel, TwoSidedLeavesAFaceTurnedTowardsTheLightAlone) {
    SurfaceInput s = floorPoint();
    s.twoSided = true;
    const LightingResult r = one(s, directional({-3, -4, 0}));
    EXPECT_FALSE(r.lights[0].flipped);
    EXPECT_NEAR(r.lights[0].diffuse, 0.8, 1e-7);
}

TEST(LightModel, TwoSidedIsPerLight) {
    // One light above (d = 1) and one below (d = |-1| = 1 after the flip), each C = 0.25 and A = 0:
    // the flip of the second does not touch the first; C_f = 0.25 + 0.25 = 0.5.
    SurfaceInput s = floorPoint();
    s.twoSided = true;
    const LightSource lights[] = {directional({0, -1, 0}, glm::vec3(0.25f)), directional({0, 1, 0}, glm::vec3(0.25f))};
    const LightingResult r = evaluateLighting(s, lights);
    EXPECT_FALSE(r.lights[0].flipped);
    EXPECT_TRUE(r.lights[1].flipped);
    expectVec(r.color, glm::dvec3(0.5));
}

// ---- --terms ---------------------------------------------------------------------------------

TEST(LightModel, TermsKeepOnlyTheChosenParts) {
    // l = (0.6, 0.8, 0), v = (0, 1, 0), Phong alpha 2: d = 0.8, s = 0.64 (as in
    // PhongAgainstBlinnPhongWithTheEyeStraightAbove). C = (1, 1, 0.5), C_m = (0.5, 0.25, 1),
    // A = 0.2, k_s = 0.5:
    //   ambient  C * C_m * 0.2  = (0.1, 0.05, 0.1)
    //   diffuse  C * C_m * 0.8  = (0.4, 0.2, 0.4)
    //   specular C * 0.5 * 0.64 = (0.32, 0.32, 0.16)
    SurfaceInput s = floorPoint({0, 5, 0});
    s.materialColor = {0.5, 0.25, 1};
    s.specular = 0.5;
    s.shininess = 2;
    const LightSource light = directional({-3, -4, 0}, {1, 1, 0.5f}, 0.2f);
    const glm::dvec3 a{0.1, 0.05, 0.1}, d{0.4, 0.2, 0.4}, sp{0.32, 0.32, 0.16};
    struct Case {
        Terms terms;
        glm::dvec3 want;
    };
    const Case cases[] = {
        {{true, true, true}, a + d + sp},  // (0.82, 0.57, 0.66)
        {{true, false, false}, a},
        {{false, true, false}, d},
        {{false, false, true}, sp},
        {{true, true, false}, a + d},      // (0.5, 0.25, 0.5)
        {{true, false, true}, a + sp},     // (0.42, 0.37, 0.26)
        {{false, true, true}, d + sp},     // (0.72, 0.52, 0.56)
        {{false, false, false}, glm::dvec3(0.0)},
    };
    for (const Case& c : cases) {
        s.terms = c.terms;
        const LightingResult r = one(s, light);
        SCOPED_TRACE(testing::Message() << "ambient " << c.terms.ambient << " diffuse " << c.terms.diffuse
                                        << " specular " << c.terms.specular);
        expectVec(r.lights[0].share, c.want, 1e-7);
        expectVec(r.color, c.want, 1e-7);
        // d_i and s_i are explained whatever the terms.
        EXPECT_NEAR(r.lights[0].diffuse, 0.8, 1e-7);
        EXPECT_NEAR(r.lights[0].specular, 0.64, 1e-7);
    }
}

TEST(LightModel, TermsAreStillScaledByAttenuationAndSpot) {
    // A spot light in its soft edge (spot = 0.5845332491, att = 1 / (1 + 0 + 0.04 * 25) = 0.5 at d = 5,
    // d_i = 0.8, C_m = 1, A = 0.2): diffuse alone 0.5845332491 * 0.5 * 0.8 = 0.2338132996,
    // ambient alone 0.5845332491 * 0.5 * 0.2 = 0.0584533249.
    SurfaceInput s = floorPoint();
    s.position = {3, 0, 0};
    LightSource light = spot({0, 4, 0}, {0, -1, 0}, 30, 45, 0.2f);
    light.attenuation = {1, 0, 0.04f};
    s.terms = {false, true, false};
    expectVec(one(s, light).color, glm::dvec3(0.2338132996), 1e-8);
    s.terms = {true, false, false};
    expectVec(one(s, light).color, glm::dvec3(0.0584533249), 1e-8);
}

// ---- several lights, the clamp ---------------------------------------------------------------

TEST(LightModel, SeveralLightsSumAndTheSumIsClamped) {
    // C_m = 1, n = (0, 1, 0), k_s = 0:
    //   directional down, C = (1, 0, 0), A = 0.5: d = 1, share (1.5, 0, 0)
    //   point at (0, 2, 0), k = (0, 0, 1): att = 1 / 4, C = (0, 1, 1): share (0, 0.25, 0.25)
    //   spot at (3, 4, 0) pointing at p (axis (-3, -4, 0)): spot = 1, d = 5, att = 1, d_i = 0.8,
    //     C = (0, 0, 0.5): share (0, 0, 0.4)
    // sum (1.5, 0.25, 0.65), clamped (1, 0.25, 0.65).
    const SurfaceInput s = floorPoint();
    LightSource third = spot({3, 4, 0}, {-3, -4, 0}, 20, 30);
    third.color = {0, 0, 0.5f};
    const LightSource lights[] = {directional({0, -1, 0}, {1, 0, 0}, 0.5f), point({0, 2, 0}, {0, 0, 1}, {0, 1, 1}), third};
    const LightingResult r = evaluateLighting(s, lights);
    ASSERT_EQ(r.lights.size(), 3u);
    expectVec(r.lights[0].share, {1.5, 0, 0});
    expectVec(r.lights[1].share, {0, 0.25, 0.25});
    EXPECT_NEAR(r.lights[2].spot, 1.0, EPS);
    expectVec(r.lights[2].share, {0, 0, 0.4}, 1e-7);
    expectVec(r.sum, {1.5, 0.25, 0.65}, 1e-7);
    expectVec(r.color, {1, 0.25, 0.65}, 1e-7);
}

TEST(LightModel, EightLightsSum) {
    // Eight directional lights straight down, each C = 0.1, A = 0: 8 * 0.1 * d(=1) = 0.8.
    const std::vector<LightSource> lights(MAX_LIGHTS, directional({0, -1, 0}, glm::vec3(0.1f)));
    expectVec(evaluateLighting(floorPoint(), lights).color, glm::dvec3(0.8), 1e-7);
}

TEST(LightModel, ClampAtZero) {
    // The model itself takes any colour; a negative one (C = -1, A = 0.5, d = 1: -1.5) clamps to 0.
    const LightingResult r = one(floorPoint(), directional({0, -1, 0}, glm::vec3(-1.0f), 0.5f));
    expectVec(r.sum, glm::dvec3(-1.5));
    expectVec(r.color, glm::dvec3(0.0));
}

TEST(LightModel, NoLightsIsBlack) {
    const LightingResult r = evaluateLighting(floorPoint(), {});
    EXPECT_TRUE(r.lights.empty());
    expectVec(r.color, glm::dvec3(0.0));
}

// ---- degenerate vectors ----------------------------------------------------------------------

TEST(LightModel, LightAtThePointGivesNoDirectionInsteadOfNaN) {
    // A point light at p: l = 0, so d_i = s_i = 0; att = 1 / k_c = 0.5; A = 0.4: C_f = 0.2 C_m.
    SurfaceInput s = floorPoint();
    s.specular = 1;
    LightingResult r = one(s, point({0, 0, 0}, {2, 1, 1}, glm::vec3(1.0f), 0.4f));
    expectVec(r.lights[0].l, {0, 0, 0});
    EXPECT_EQ(r.lights[0].distance, 0.0);
    EXPECT_EQ(r.lights[0].specular, 0.0);
    expectVec(r.color, glm::dvec3(0.2), 1e-7);  // A = 0.4f
    // A spot there: no direction, outside every cone.
    r = one(s, spot({0, 0, 0}, {0, -1, 0}, 20, 30, 1.0f));
    EXPECT_EQ(r.lights[0].spot, 0.0);
    expectVec(r.color, glm::dvec3(0.0));
}

// ---- gamma -----------------------------------------------------------------------------------

TEST(LightModel, Gamma) {
    // 0.5^(1 / 2.2) = exp(-ln 2 / 2.2) = exp(-0.3150660) = 0.7297400528;
    // 0.25^(1 / 2.2) = 0.7297400528^2 = 0.5325205447; 0 and 1 stay.
    expectVec(applyGamma({0.5, 0.25, 1.0}, 2.2), {0.7297400528, 0.5325205447, 1.0}, 1e-10);
    expectVec(applyGamma({0.0, 1.0, 0.0}, 2.2), {0.0, 1.0, 0.0});
    // 0.5^2.2 = 0.2176376408 comes back as 0.5; gamma 1 changes nothing, to the bit.
    EXPECT_NEAR(applyGamma(glm::dvec3(0.2176376408), 2.2).x, 0.5, 1e-9);
    const glm::dvec3 c{0.1234567, 0.5, 0.987654321};
    EXPECT_EQ(applyGamma(c, 1.0), c);
}

// ---- the sheet's model, core::shade() --------------------------------------------------------

TEST(LightModel, EqualsTheSheetsShadeForOneDirectionalLightWithoutSpecular) {
    std::mt19937 rng(20240607);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    auto randomUnit = [&] {
        for (;;) {
            const glm::vec3 x{gauss(rng), gauss(rng), gauss(rng)};
            if (glm::length(x) > 1e-3f) return glm::normalize(x);
        }
    };
    auto randomColor = [&] { return glm::vec3(unit(rng), unit(rng), unit(rng)); };
    int lit = 0, turnedAway = 0;
    for (int i = 0; i < 2000; ++i) {
        const Light sheet{randomColor(), randomUnit(), unit(rng)};
        const glm::vec3 n = randomUnit(), cm = randomColor() * 1.5f;  // some channels clamp
        SurfaceInput s;
        s.position = glm::dvec3(randomUnit()) * 2.0;
        s.normal = n;
        s.eye = {5, 5, 5};
        s.materialColor = cm;
        s.specular = 0;  // whatever the specular model and shininess
        s.shininess = 1 + 1023 * unit(rng);
        s.model = i % 2 ? SpecularModel::Phong : SpecularModel::BlinnPhong;
        const LightSource lights[] = {directional(sheet.direction, sheet.color, sheet.ambient)};
        (glm::dot(n, -sheet.direction) > 0 ? lit : turnedAway)++;

        SCOPED_TRACE(testing::Message() << "case " << i);
        s.twoSided = false;
        expectVec(evaluateLighting(s, lights).color, shade(LightingModel::Diffuse, sheet, cm, n), 1e-6);
        s.twoSided = true;
        expectVec(evaluateLighting(s, lights).color, shade(LightingModel::DiffuseTwoSided, sheet, cm, n), 1e-6);
        s.twoSided = i % 3 == 0;  // ambient alone does not care
        s.terms = {true, false, false};
        expectVec(evaluateLighting(s, lights).color, shade(LightingModel::Ambient, sheet, cm, n), 1e-6);
        s.terms = {};
    }
    EXPECT_GT(lit, 500);
    EXPECT_GT(turnedAway, 500);
}

// ---- validation ------------------------------------------------------------------------------

TEST(LightModel, DefaultLightsOfEveryKindAreValid) {
    for (LightKind kind : {LightKind::Directional, LightKind::Point, LightKind::Spot}) {
        LightSource l;
        l.kind = kind;
        EXPECT_EQ(validateLight(l), std::nullopt);
    }
    // inner == outer and inner = 0 are allowed; 89.9 too.
    EXPECT_EQ(validateLight(spot({0, 1, 0}, {0, -1, 0}, 0, 0)), std::nullopt);
    EXPECT_EQ(validateLight(spot({0, 1, 0}, {0, -1, 0}, 40, 40)), std::nullopt);
    EXPECT_EQ(validateLight(spot({0, 1, 0}, {0, -1, 0}, 10, 89.9f)), std::nullopt);
    // Only the fields of the kind are read: a directional light's attenuation and angles, a point
    // light's direction do not matter.
    LightSource d = directional({0, -1, 0});
    d.attenuation = {0, 0, 0};
    d.innerDegrees = 50;
    d.outerDegrees = 10;
    d.position = glm::vec3(std::numeric_limits<float>::quiet_NaN());
    EXPECT_EQ(validateLight(d), std::nullopt);
    LightSource p = point({0, 1, 0}, {0, 0, 1});
    p.direction = {0, 0, 0};
    p.outerDegrees = 95;
    EXPECT_EQ(validateLight(p), std::nullopt);
}

TEST(LightModel, ValidationNamesTheBadField) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    auto message = [](const LightSource& l) { return validateLight(l).value_or("(valid)"); };

    LightSource l = spot({0, 4, 0}, {0, -1, 0}, 40, 30);
    EXPECT_EQ(message(l), "angles: inner must be <= outer, not 40 > 30");
    l = spot({0, 4, 0}, {0, -1, 0}, 20, 90);
    EXPECT_EQ(message(l), "angles: outer must be < 90 degrees, not 90");
    l = spot({0, 4, 0}, {0, -1, 0}, -5, 30);
    EXPECT_EQ(message(l), "angles: inner must be >= 0 degrees, not -5");
    l = spot({0, 4, 0}, {0, -1, 0}, nan, 30);
    EXPECT_EQ(message(l), "angles must be two finite numbers (inner, outer)");

    const char* const attenuation = "attenuation must be three numbers >= 0, not all 0";
    EXPECT_EQ(message(point({0, 4, 0}, {1, -0.1f, 0})), attenuation);
    EXPECT_EQ(message(point({0, 4, 0}, {0, 0, 0})), attenuation);
    l = spot({0, 4, 0}, {0, -1, 0}, 20, 30);
    l.attenuation = {-1, 0, 1};
    EXPECT_EQ(message(l), attenuation);
    EXPECT_EQ(message(point({0, 4, 0}, {1, inf, 0})), "attenuation must be three finite numbers");

    EXPECT_EQ(message(directional({0, 0, 0})), "direction must not be (0, 0, 0)");
    EXPECT_EQ(message(spot({0, 4, 0}, {0, 0, 0}, 20, 30)), "direction must not be (0, 0, 0)");
    EXPECT_EQ(message(directional({0, nan, 0})), "direction must be three finite numbers");
    EXPECT_EQ(message(point({inf, 4, 0}, {1, 0, 0})), "position must be three finite numbers");
    EXPECT_EQ(message(spot({0, nan, 0}, {0, -1, 0}, 20, 30)), "position must be three finite numbers");
    EXPECT_EQ(message(directional({0, -1, 0}, {1, nan, 1})), "color must be three finite numbers");
    EXPECT_EQ(message(point({0, 4, 0}, {1, 0, 0}, glm::vec3(1.0f), inf)), "ambient must be a finite number");
}

TEST(LightModel, ValidationOfTheCount) {
    EXPECT_EQ(validateLights({}).value_or("(valid)"), "a scene has 1 to 8 lights, not 0");
    const std::vector<LightSource> nine(9, directional({0, -1, 0}));
    EXPECT_EQ(validateLights(nine).value_or("(valid)"), "a scene has 1 to 8 lights, not 9");
    const std::vector<LightSource> eight(8, directional({0, -1, 0}));
    EXPECT_EQ(validateLights(eight), std::nullopt);
    const LightSource single[] = {point({0, 1, 0}, {1, 0, 0})};
    EXPECT_EQ(validateLights(single), std::nullopt);
    // The first bad light, counted from 0 as LIGHTING.md counts.
    const LightSource mixed[] = {directional({0, -1, 0}), point({0, 1, 0}, {1, 0, 0}), spot({0, 1, 0}, {0, -1, 0}, 40, 30),
                                 directional({0, 0, 0})};
    EXPECT_EQ(validateLights(mixed).value_or("(valid)"), "light 2: angles: inner must be <= outer, not 40 > 30");
}
