#include "core/Input.h"

#include "core/EggPresets.h"

#include <algorithm>
#include <cmath>

namespace lightlab::core {
namespace {

// Steps land on exact multiples of the step, so three F2 presses from 0.5 give the same float
// as --ambient 0.8 (and the same pixels), not 0.5 + 0.1 + 0.1 + 0.1.
float stepped(float value, float step, int direction) {
    const double units = std::round(double(value) / step) + direction;
    return float(units * double(step));
}

// A value in [0, 1] moved by 1 / steps: 8 / 10.0 rounds to the same float as "0.8" parses to.
float steppedUnit(float value, int steps, int direction) {
    const double units = std::clamp(std::round(double(value) * steps) + direction, 0.0, double(steps));
    return float(units / steps);
}

// Shininess doubles or halves within [1, 1024]: from the default 32 every value is a power of
// two, exact in a float, so it equals what --shininess 64 parses to.
float scaledShininess(float value, int direction) {
    const double next = direction > 0 ? double(value) * 2.0 : double(value) / 2.0;
    return float(std::clamp(next, double(SHININESS_KEY_MIN), double(SHININESS_KEY_MAX)));
}

bool setStage(SceneState& s, Stage stage) {
    applyStage(s, stage);
    return true;  // a stage key always redraws (it may bring back the stage's own lights)
}

}  // namespace

std::optional<Action> actionForKey(Key key) {
    switch (key) {
        case Key::Up: return Action::RotateXUp;
        case Key::Down: return Action::RotateXDown;
        case Key::Left: return Action::RotateYDown;
        case Key::Right: return Action::RotateYUp;
        case Key::F1: return Action::AmbientDown;
        case Key::F2: return Action::AmbientUp;
        case Key::F3: return Action::SpecularDown;
        case Key::F4: return Action::SpecularUp;
        case Key::F5: return Action::ShininessDown;
        case Key::F6: return Action::ShininessUp;
        case Key::Digit1: return Action::StageAmbient;
        case Key::Digit2: return Action::StageDiffuse;
        case Key::Digit3: return Action::StageEllipsoid;
        case Key::Digit4: return Action::StagePisanka;
        case Key::Digit5: return Action::StageSpecular;
        case Key::Digit6: return Action::StagePoint;
        case Key::Digit7: return Action::StageSpot;
        case Key::Digit8: return Action::StageLights;
        case Key::N: return Action::ToggleNormals;
        case Key::O: return Action::NextObject;
        case Key::E: return Action::NextEggPreset;
        case Key::P: return Action::NextPattern;
        case Key::M: return Action::ToggleSpecularModel;
        case Key::V: return Action::ToggleShading;
        case Key::G: return Action::ToggleGamma;
        case Key::F12: return Action::Screenshot;
        case Key::Escape: return Action::Quit;
    }
    return std::nullopt;
}

bool applyAction(SceneState& s, Action action) {
    const SceneState before = s;
    switch (action) {
        case Action::RotateXUp: s.rotateX = stepped(s.rotateX, ROTATION_STEP_DEGREES, +1); break;
        case Action::RotateXDown: s.rotateX = stepped(s.rotateX, ROTATION_STEP_DEGREES, -1); break;
        case Action::RotateYDown: s.rotateY = stepped(s.rotateY, ROTATION_STEP_DEGREES, -1); break;
        case Action::RotateYUp: s.rotateY = stepped(s.rotateY, ROTATION_STEP_DEGREES, +1); break;
        case Action::AmbientDown: s.lights[0].ambient = steppedUnit(s.lights[0].ambient, AMBIENT_STEPS, -1); break;
        case Action::AmbientUp: s.lights[0].ambient = steppedUnit(s.lights[0].ambient, AMBIENT_STEPS, +1); break;
        case Action::StageAmbient: return setStage(s, Stage::Ambient);
        case Action::StageDiffuse: return setStage(s, Stage::Diffuse);
        case Action::StageEllipsoid: return setStage(s, Stage::Ellipsoid);
        case Action::StagePisanka: return setStage(s, Stage::Pisanka);
        case Action::StageSpecular: return setStage(s, Stage::Specular);
        case Action::StagePoint: return setStage(s, Stage::Point);
        case Action::StageSpot: return setStage(s, Stage::Spot);
        case Action::StageLights: return setStage(s, Stage::Lights);
        case Action::ToggleNormals:
            if (s.effectiveObject() == ObjectKind::Cube) return false;  // always flat
            s.normals = s.effectiveNormals() == NormalMode::Flat ? NormalMode::Smooth : NormalMode::Flat;
            return true;
        case Action::NextObject:
            s.object = ObjectKind((int(s.effectiveObject()) + 1) % OBJECT_KINDS);
            s.normals.reset();
            s.objectColor.reset();
            return true;
        case Action::NextEggPreset: {
            const auto presets = eggPresets();
            std::size_t next = 0;
            for (std::size_t i = 0; i < presets.size(); ++i)
                if (presets[i].name == s.eggPreset) next = (i + 1) % presets.size();
            s.egg = scaledEgg(presets[next], s.egg.length);
            s.eggPreset = presets[next].name;
            if (!s.isEgg()) s.object = ObjectKind::UniversalEgg;
            return true;
        }
        case Action::ToggleSpecularModel:
            s.specularModel = s.specularModel == SpecularModel::Phong ? SpecularModel::BlinnPhong : SpecularModel::Phong;
            return true;
        case Action::ToggleShading:
            s.shading = s.shading == Shading::Fragment ? Shading::Vertex : Shading::Fragment;
            return true;
        case Action::ToggleGamma: s.gamma = s.gamma == 1.0f ? GAMMA_KEY_VALUE : 1.0f; return true;
        case Action::SpecularDown: s.specular = steppedUnit(s.specular, SPECULAR_KEY_STEPS, -1); break;
        case Action::SpecularUp: s.specular = steppedUnit(s.specular, SPECULAR_KEY_STEPS, +1); break;
        case Action::ShininessDown: s.shininess = scaledShininess(s.shininess, -1); break;
        case Action::ShininessUp: s.shininess = scaledShininess(s.shininess, +1); break;
        case Action::NextPattern:
        case Action::Screenshot:
        case Action::Quit: return false;
    }
    return s.rotateX != before.rotateX || s.rotateY != before.rotateY || s.lights[0].ambient != before.lights[0].ambient ||
           s.specular != before.specular || s.shininess != before.shininess;
}

}  // namespace lightlab::core
