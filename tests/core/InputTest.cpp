// Keys -> actions -> state, without a window.
#include "core/EggPresets.h"
#include "core/Input.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

using namespace lightlab::core;

namespace {
void press(SceneState& s, Key k, int times = 1) {
    for (int i = 0; i < times; ++i) applyAction(s, *actionForKey(k));
}
}  // namespace

TEST(Input, F2ThreeTimesGivesExactlyTheAmbientTyped) {
    SceneState s;
    press(s, Key::F2, 3);
    EXPECT_EQ(s.lights[0].ambient, 0.8f);  // the same float as --ambient 0.8, so the same pixels
    press(s, Key::F1, 5);
    EXPECT_EQ(s.lights[0].ambient, 0.3f);
}

TEST(Input, AmbientStaysInZeroToOne) {
    SceneState s;
    press(s, Key::F1, 20);
    EXPECT_EQ(s.lights[0].ambient, 0.0f);
    EXPECT_FALSE(applyAction(s, Action::AmbientDown));  // nothing changed
    press(s, Key::F2, 20);
    EXPECT_EQ(s.lights[0].ambient, 1.0f);
}

TEST(Input, ArrowsRotateFiveDegreesAPress) {
    SceneState s;
    press(s, Key::Up, 2);
    press(s, Key::Right, 3);
    EXPECT_EQ(s.rotateX, 10.0f);
    EXPECT_EQ(s.rotateY, 15.0f);
    press(s, Key::Down, 4);
    press(s, Key::Left, 1);
    EXPECT_EQ(s.rotateX, -10.0f);
    EXPECT_EQ(s.rotateY, 10.0f);
}

TEST(Input, DigitsChooseTheStages) {
    SceneState s;
    press(s, Key::Digit1);
    EXPECT_EQ(s.stage, Stage::Ambient);
    EXPECT_EQ(s.lightingModel(), LightingModel::Ambient);
    EXPECT_EQ(s.effectiveObject(), ObjectKind::Cube);
    press(s, Key::Digit3);
    EXPECT_EQ(s.effectiveObject(), ObjectKind::Ellipsoid);
    EXPECT_EQ(s.effectiveStacks(), 50);
    EXPECT_EQ(s.effectiveSlices(), 10);
    press(s, Key::Digit4);
    EXPECT_EQ(s.effectiveObject(), ObjectKind::Pisanka);
    EXPECT_NE(s.ornament(), nullptr);
    press(s, Key::Digit2);
    EXPECT_EQ(s.stage, Stage::Diffuse);
    EXPECT_EQ(s.lightingModel(), LightingModel::Diffuse);
    EXPECT_EQ(s.ornament(), nullptr);
}

TEST(Input, NTogglesNormals) {
    SceneState s;
    s.stage = Stage::Ellipsoid;
    EXPECT_EQ(s.effectiveNormals(), NormalMode::Flat);
    press(s, Key::N);
    EXPECT_EQ(s.effectiveNormals(), NormalMode::Smooth);
    press(s, Key::N);
    EXPECT_EQ(s.effectiveNormals(), NormalMode::Flat);
}

TEST(Input, TheCubeStaysFlat) {
    SceneState s;  // the diffuse stage's cube
    EXPECT_FALSE(applyAction(s, Action::ToggleNormals));
    s.normals = NormalMode::Smooth;  // as --normals smooth would ask
    EXPECT_EQ(s.effectiveNormals(), NormalMode::Flat);
}

TEST(Input, OCyclesTheObjectsAndEThePresets) {
    SceneState s;
    const ObjectKind order[] = {ObjectKind::Ellipsoid, ObjectKind::Hugelschaffer, ObjectKind::UniversalEgg,
                                ObjectKind::Pisanka, ObjectKind::Cube};
    for (ObjectKind next : order) {
        press(s, Key::O);
        EXPECT_EQ(s.effectiveObject(), next);
    }
    press(s, Key::E);  // from the cube: the universal egg with the first preset
    EXPECT_EQ(s.effectiveObject(), ObjectKind::UniversalEgg);
    EXPECT_EQ(s.eggPreset, "hen");
    EXPECT_EQ(s.egg.species, "Gallus gallus");  // measured: the hen's average egg
    EXPECT_EQ(s.egg, scaledEgg(*findEggPreset("hen"), s.egg.length));
    press(s, Key::E);
    EXPECT_EQ(s.eggPreset, "guillemot");
    EXPECT_EQ(s.egg.species, "Uria aalge");
    for (std::size_t i = 2; i < eggPresets().size(); ++i) press(s, Key::E);
    EXPECT_EQ(s.eggPreset, "pear");  // the last, illustrative: the universal egg's formula
    EXPECT_TRUE(s.egg.species.empty());
    press(s, Key::E);
    EXPECT_EQ(s.eggPreset, "hen");  // round again
    EXPECT_EQ(actionForKey(Key::P), Action::NextPattern);
    EXPECT_FALSE(applyAction(s, Action::NextPattern));  // the app's: it loads the pattern
}

TEST(Input, ScreenshotAndQuitLeaveTheStateAlone) {
    SceneState s;
    EXPECT_EQ(actionForKey(Key::F12), Action::Screenshot);
    EXPECT_EQ(actionForKey(Key::Escape), Action::Quit);
    EXPECT_FALSE(applyAction(s, Action::Screenshot));
    EXPECT_FALSE(applyAction(s, Action::Quit));
    EXPECT_EQ(s.lights[0].ambient, 0.5f);
}

TEST(Input, DigitsFiveToEightChooseTheStagesPastTheSheet) {
    SceneState s;
    press(s, Key::Digit5);
    EXPECT_EQ(s.stage, Stage::Specular);
    EXPECT_GT(s.specular, 0.0f);
    press(s, Key::Digit6);
    EXPECT_EQ(s.stage, Stage::Point);
    EXPECT_EQ(s.lights[0].kind, LightKind::Point);
    press(s, Key::Digit7);
    EXPECT_EQ(s.stage, Stage::Spot);
    EXPECT_EQ(s.lights[0].kind, LightKind::Spot);
    press(s, Key::Digit8);
    EXPECT_EQ(s.stage, Stage::Lights);
    EXPECT_GT(s.lights.size(), 1u);
    press(s, Key::Digit2);  // back to the sheet: one directional light, no highlight
    EXPECT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.specular, 0.0f);
}

TEST(Input, MTogglesTheSpecularModel) {
    SceneState s;
    EXPECT_EQ(actionForKey(Key::M), Action::ToggleSpecularModel);
    EXPECT_TRUE(applyAction(s, Action::ToggleSpecularModel));
    EXPECT_EQ(s.specularModel, SpecularModel::BlinnPhong);
    press(s, Key::M);
    EXPECT_EQ(s.specularModel, SpecularModel::Phong);
}

TEST(Input, VTogglesGouraudShading) {
    SceneState s;
    EXPECT_EQ(actionForKey(Key::V), Action::ToggleShading);
    EXPECT_TRUE(applyAction(s, Action::ToggleShading));
    EXPECT_EQ(s.shading, Shading::Vertex);
    press(s, Key::V);
    EXPECT_EQ(s.shading, Shading::Fragment);
}

TEST(Input, GTogglesGammaOneAndTwoPointTwo) {
    SceneState s;
    EXPECT_EQ(actionForKey(Key::G), Action::ToggleGamma);
    press(s, Key::G);
    EXPECT_EQ(s.gamma, float(2.2));  // the float --gamma 2.2 parses to (a double, rounded)
    EXPECT_EQ(s.gamma, GAMMA_KEY_VALUE);
    press(s, Key::G);
    EXPECT_EQ(s.gamma, 1.0f);
    s.gamma = 1.8f;  // --gamma 1.8: G goes back to the sheet's 1
    press(s, Key::G);
    EXPECT_EQ(s.gamma, 1.0f);
}

TEST(Input, F3AndF4StepTheSpecularStrengthOntoWhatTheOptionParses) {
    SceneState s;  // k_s 0 on the sheet's stages
    EXPECT_EQ(actionForKey(Key::F3), Action::SpecularDown);
    EXPECT_EQ(actionForKey(Key::F4), Action::SpecularUp);
    EXPECT_FALSE(applyAction(s, Action::SpecularDown));  // already 0: nothing changes
    EXPECT_EQ(s.specular, 0.0f);
    press(s, Key::F4, 3);
    EXPECT_EQ(s.specular, float(0.3));  // what --specular 0.3 parses to, not 0.1f + 0.1f + 0.1f
    for (int k = 4; k <= 10; ++k) {
        press(s, Key::F4);
        EXPECT_EQ(s.specular, float(double(k) / 10.0)) << k;
    }
    EXPECT_EQ(s.specular, 1.0f);
    EXPECT_FALSE(applyAction(s, Action::SpecularUp));  // kept in [0, 1]
    press(s, Key::F3, 3);
    EXPECT_EQ(s.specular, float(0.7));
    press(s, Key::F3, 20);
    EXPECT_EQ(s.specular, 0.0f);
    press(s, Key::Digit5);  // the specular stage's k_s 0.8, one up is 0.9
    press(s, Key::F4);
    EXPECT_EQ(s.specular, float(0.9));
    s.specular = 0.25f;  // --specular 0.25 is not on a step: F4 lands on the next one past its rounding
    press(s, Key::F4);
    EXPECT_EQ(s.specular, float(0.4));
}

TEST(Input, F5AndF6HalveAndDoubleTheShininessWithinOneTo1024) {
    SceneState s;
    EXPECT_EQ(s.shininess, 32.0f);
    EXPECT_EQ(actionForKey(Key::F5), Action::ShininessDown);
    EXPECT_EQ(actionForKey(Key::F6), Action::ShininessUp);
    press(s, Key::F6);
    EXPECT_EQ(s.shininess, 64.0f);
    press(s, Key::F6, 10);
    EXPECT_EQ(s.shininess, 1024.0f);
    EXPECT_FALSE(applyAction(s, Action::ShininessUp));
    press(s, Key::F5, 3);
    EXPECT_EQ(s.shininess, 128.0f);
    press(s, Key::F5, 20);
    EXPECT_EQ(s.shininess, 1.0f);
    EXPECT_FALSE(applyAction(s, Action::ShininessDown));
    s.shininess = 50.0f;  // --shininess 50
    press(s, Key::F6, 5);
    EXPECT_EQ(s.shininess, 1024.0f);  // 1600 clamped
}

TEST(Input, TheNewKeysLeaveTheRestAlone) {
    SceneState s;
    for (Key k : {Key::M, Key::V, Key::G, Key::F3, Key::F4, Key::F5, Key::F6}) press(s, k);
    EXPECT_EQ(s.stage, Stage::Diffuse);
    EXPECT_EQ(s.lights[0].ambient, 0.5f);
    EXPECT_EQ(s.rotateX, 0.0f);
    EXPECT_EQ(s.lights.size(), 1u);
}

// The mouse: each drag moves its part of the state the way the mouse went, and only that part.
TEST(Mouse, LeftDragOrbitsTheEyeTheWayTheMouseGoes) {
    SceneState s;
    const glm::vec3 start = s.eye;
    ASSERT_TRUE(applyDrag(s, Drag::Orbit, 50, 0, 600));  // to the right
    const glm::vec3 forward = glm::normalize(-start), right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
    EXPECT_GT(glm::dot(s.eye - start, right), 0.5f);                      // the eye went right
    EXPECT_NEAR(glm::length(s.eye), glm::length(start), 1e-4f);           // around the origin
    EXPECT_NEAR(s.eye.y, start.y, 1e-5f);                                 // at the same height
    const glm::vec3 side = s.eye;
    ASSERT_TRUE(applyDrag(s, Drag::Orbit, 0, -50, 600));  // up
    EXPECT_GT(s.eye.y, side.y + 0.5f);
    EXPECT_EQ(s.rotateX, 0.0f);
    EXPECT_EQ(s.rotateY, 0.0f);
    EXPECT_EQ(s.lights, SceneState{}.lights);
}

TEST(Mouse, OrbitStopsShortOfThePolesAndStaysInTheEyesRange) {
    SceneState s;
    applyDrag(s, Drag::Orbit, 0, -100000, 600);  // far past the top
    const double elevation = std::asin(double(s.eye.y) / glm::length(glm::dvec3(s.eye))) * 180.0 / 3.14159265358979;
    EXPECT_NEAR(elevation, MAX_ELEVATION_DEGREES, 1e-3);
    EXPECT_TRUE(s.eye.x != 0.0f || s.eye.z != 0.0f);
    s.eye = {50, 50, 50};
    applyDrag(s, Drag::Orbit, 0, -400, 600);
    for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(s.eye[i]), 50.0f);
}

TEST(Mouse, RightDragTurnsTheObjectAsTheArrowsDo) {
    SceneState s;
    ASSERT_TRUE(applyDrag(s, Drag::Turn, 20, -10, 600));  // right and up: Right and Up arrows
    EXPECT_FLOAT_EQ(s.rotateY, float(20 * TURN_DEGREES_PER_PIXEL));
    EXPECT_FLOAT_EQ(s.rotateX, float(10 * TURN_DEGREES_PER_PIXEL));
    EXPECT_EQ(s.eye, SceneState{}.eye);
    s.rotateY = 35999.0f;
    applyDrag(s, Drag::Turn, 100, 0, 600);
    EXPECT_LE(std::abs(s.rotateY), 36000.0f);  // within --rotate-y's range
}

TEST(Mouse, ShiftDragMovesLightZero) {
    SceneState s;  // the sheet's light, straight down
    ASSERT_TRUE(applyDrag(s, Drag::MoveLight, 40, 0, 600));
    const glm::vec3 forward = glm::normalize(-s.eye), right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
    EXPECT_GT(glm::dot(-s.lights[0].direction, right), 0.1f);  // it comes from the right now
    EXPECT_NEAR(glm::length(s.lights[0].direction), 1.0f, 1e-5f);
    EXPECT_EQ(s.eye, SceneState{}.eye);

    applyStage(s, Stage::Point);
    const glm::vec3 at = s.lights[0].position;
    ASSERT_TRUE(applyDrag(s, Drag::MoveLight, 0, -30, 600));  // up the screen
    const glm::vec3 up = glm::cross(right, forward);
    EXPECT_GT(glm::dot(s.lights[0].position - at, up), 0.05f);
    EXPECT_NEAR(glm::dot(s.lights[0].position - at, right), 0.0f, 1e-4f);
    EXPECT_EQ(s.lights[0].kind, LightKind::Point);
}

TEST(Mouse, TheWheelMovesTheEyeNearerOrFurtherWithinItsRange) {
    SceneState s;
    const glm::vec3 start = s.eye;
    ASSERT_TRUE(applyWheel(s, 1));
    EXPECT_NEAR(glm::length(s.eye), glm::length(start) * WHEEL_FACTOR, 1e-4);
    EXPECT_NEAR(glm::dot(glm::normalize(s.eye), glm::normalize(start)), 1.0f, 1e-6f);  // along its line
    applyWheel(s, 1000);
    EXPECT_NEAR(glm::length(s.eye), MIN_EYE_DISTANCE, 1e-5);
    EXPECT_FALSE(applyWheel(s, 1));
    applyWheel(s, -1000);
    EXPECT_NEAR(glm::length(s.eye), MAX_EYE_DISTANCE, 1e-3);
    EXPECT_FALSE(applyDrag(s, Drag::Orbit, 0, 0, 600));
}

TEST(Input, PresentersKeys) {
    SceneState s;
    ASSERT_TRUE(applyAction(s, *actionForKey(Key::Plus)));
    EXPECT_FLOAT_EQ(s.zoom, ZOOM_KEY_FACTOR);
    for (int i = 0; i < 50; ++i) applyAction(s, Action::ZoomIn);
    EXPECT_EQ(s.zoom, MAX_ZOOM);
    for (int i = 0; i < 50; ++i) applyAction(s, *actionForKey(Key::Minus));
    EXPECT_EQ(s.zoom, MIN_ZOOM);
    EXPECT_FALSE(applyAction(s, Action::ZoomOut));
    ASSERT_TRUE(applyAction(s, *actionForKey(Key::T)));
    EXPECT_TRUE(s.twoSided);
    ASSERT_TRUE(applyAction(s, *actionForKey(Key::A)));
    EXPECT_FALSE(s.axes);
    ASSERT_TRUE(applyAction(s, *actionForKey(Key::K)));
    EXPECT_TRUE(s.showNormals);
    applyDrag(s, Drag::Orbit, 30, 20, 600);
    applyDrag(s, Drag::Turn, 30, 20, 600);
    applyAction(s, Action::ZoomIn);
    ASSERT_TRUE(applyAction(s, *actionForKey(Key::Home)));
    EXPECT_EQ(s.eye, SceneState{}.eye);
    EXPECT_EQ(s.rotateX, 0.0f);
    EXPECT_EQ(s.rotateY, 0.0f);
    EXPECT_EQ(s.zoom, 1.0f);
    EXPECT_TRUE(s.twoSided);  // the view only
    EXPECT_FALSE(applyAction(s, Action::ResetView));
    for (Key k : {Key::F11, Key::CtrlS, Key::Tab, Key::L, Key::ShiftF12, Key::F9, Key::BracketLeft, Key::BracketRight}) {
        const SceneState before = s;
        EXPECT_FALSE(applyAction(s, *actionForKey(k)));
        EXPECT_EQ(s, before);
    }
    // The presenter's keys are the app's: F9 presentation mode, [ and ] the interface's size.
    EXPECT_EQ(actionForKey(Key::F9), Action::TogglePresentation);
    EXPECT_EQ(actionForKey(Key::BracketLeft), Action::InterfaceSmaller);
    EXPECT_EQ(actionForKey(Key::BracketRight), Action::InterfaceLarger);
    bool listed = false;
    for (const KeyHelp& k : keyHelp()) listed = listed || std::string_view(k.keys) == "F9";
    EXPECT_TRUE(listed) << "H's list names F9";
}
