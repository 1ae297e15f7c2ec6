#include "core/SceneState.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

using namespace lightlab::core;

namespace {
void expectNear(const glm::mat3& a, const glm::mat3& b) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(a[c][r], b[c][r], 1e-6f) << c << "," << r;
}
}  // namespace

TEST(SceneState, DefaultsAreTheConventions) {
    const SceneState s;
    EXPECT_EQ(s.lights[0].ambient, 0.5f);
    EXPECT_EQ(s.lights[0].direction, glm::vec3(0, -1, 0));
    EXPECT_EQ(s.lights[0].color, glm::vec3(1));
    EXPECT_EQ(s.effectiveObject(), ObjectKind::Cube);
    EXPECT_EQ(s.effectiveObjectColor(), glm::vec3(0, 1, 0));
    EXPECT_EQ(s.eye, glm::vec3(5, 5, 5));
}

TEST(SceneState, ModelIsIdentityWithoutRotation) {
    // The sheet's glm::mat4(4) would scale by 4 (its error 1); the model must be the identity.
    EXPECT_EQ(modelMatrix(SceneState{}), glm::mat4(1.0f));
}

TEST(SceneState, ModelRotatesAboutXThenY) {
    SceneState s;
    s.rotateX = 30;
    s.rotateY = 40;
    const glm::mat4 expected = glm::rotate(glm::mat4(1), glm::radians(30.0f), glm::vec3(1, 0, 0)) *
                               glm::rotate(glm::mat4(1), glm::radians(40.0f), glm::vec3(0, 1, 0));
    EXPECT_EQ(modelMatrix(s), expected);
}

TEST(SceneState, NormalMatrixOfARotationIsTheRotation) {
    SceneState s;
    s.rotateX = 25;
    s.rotateY = -70;
    const glm::mat4 m = modelMatrix(s);
    expectNear(normalMatrix(m), glm::mat3(m));
}

TEST(SceneState, NormalMatrixUndoesNonUniformScale) {
    // A plane x = y scaled by (2, 1, 1): its normal (1, -1, 0) must become (1, -2, 0) / |.|, not
    // the model applied to it (2, -1, 0), which is no longer perpendicular (eq. 5).
    const glm::mat4 m = glm::scale(glm::mat4(1), glm::vec3(2, 1, 1));
    const glm::vec3 n = glm::normalize(normalMatrix(m) * glm::vec3(1, -1, 0));
    const glm::vec3 tangent = glm::vec3(m * glm::vec4(1, 1, 0, 0));
    EXPECT_NEAR(glm::dot(n, tangent), 0.0f, 1e-6f);
    EXPECT_NEAR(n.x / n.y, -0.5f, 1e-6f);
}

TEST(SceneState, ProjectionIsFortyFiveDegreesWithTheAspect) {
    const glm::mat4 p = projectionMatrix(800, 600);
    EXPECT_NEAR(p[1][1], 1.0f / std::tan(glm::radians(22.5f)), 1e-5f);
    EXPECT_NEAR(p[0][0], p[1][1] * 600.0f / 800.0f, 1e-5f);
}

TEST(SceneState, StagesChooseObjectsAndModels) {
    SceneState s;
    s.stage = Stage::Ambient;
    EXPECT_EQ(s.lightingModel(), LightingModel::Ambient);
    s.stage = Stage::Diffuse;
    s.twoSided = true;
    EXPECT_EQ(s.lightingModel(), LightingModel::DiffuseTwoSided);
    s.stage = Stage::Ellipsoid;
    EXPECT_EQ(makeObjectMesh(meshParams(s)).triangleCount(), 2u * 10 * 49);
    s.object = ObjectKind::Cube;
    EXPECT_EQ(makeObjectMesh(meshParams(s)).triangleCount(), 12u);
}

TEST(SceneState, MeshParamsChangeOnlyWithTheMesh) {
    SceneState a, b;
    b.lights[0].ambient = 0.9f;
    b.rotateX = 45;
    EXPECT_EQ(meshParams(a), meshParams(b));
    b.objectColor = glm::vec3(1, 0, 0);
    EXPECT_NE(meshParams(a), meshParams(b));
}

TEST(SceneState, NamesRoundTrip) {
    for (Stage v : {Stage::Ambient, Stage::Diffuse, Stage::Ellipsoid, Stage::Pisanka}) EXPECT_EQ(parseStage(stageName(v)), v);
    for (ObjectKind v : {ObjectKind::Cube, ObjectKind::Ellipsoid, ObjectKind::Pisanka}) EXPECT_EQ(parseObject(objectName(v)), v);
    for (NormalMode v : {NormalMode::Flat, NormalMode::Smooth}) EXPECT_EQ(parseNormals(normalsName(v)), v);
    EXPECT_FALSE(parseStage("Ambient"));
}
