// Keys -> actions -> state, without a window.
#include "core/Input.h"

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
    EXPECT_NEAR(s.egg.breadth / s.egg.length, 0.8, 1e-12);
    press(s, Key::E);
    EXPECT_EQ(s.eggPreset, "guillemot");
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
