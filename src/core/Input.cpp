#include "core/Input.h"

#include "core/EggPresets.h"
#include "core/Translate.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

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
        case Key::F7: return Action::ToggleSamples;
        case Key::Digit1: return Action::StageAmbient;
        case Key::Digit2: return Action::StageDiffuse;
        case Key::Digit3: return Action::StageEllipsoid;
        case Key::Digit4: return Action::StagePisanka;
        case Key::Digit5: return Action::StageSpecular;
        case Key::Digit6: return Action::StagePoint;
        case Key::Digit7: return Action::StageSpot;
        case Key::Digit8: return Action::StageLights;
        case Key::Digit9: return Action::StageMaterial;
        case Key::Digit0: return Action::StageTexture;
        case Key::N: return Action::ToggleNormals;
        case Key::O: return Action::NextObject;
        case Key::E: return Action::NextEggPreset;
        case Key::P: return Action::NextPattern;
        case Key::M: return Action::ToggleSpecularModel;
        case Key::V: return Action::ToggleShading;
        case Key::G: return Action::ToggleGamma;
        case Key::Home: return Action::ResetView;
        case Key::Plus: return Action::ZoomIn;
        case Key::Minus: return Action::ZoomOut;
        case Key::T: return Action::ToggleTwoSided;
        case Key::A: return Action::ToggleAxes;
        case Key::F11: return Action::ToggleFullScreen;
        case Key::F9: return Action::TogglePresentation;
        case Key::BracketLeft: return Action::InterfaceSmaller;
        case Key::BracketRight: return Action::InterfaceLarger;
        case Key::CtrlS: return Action::SaveScene;
        case Key::Tab: return Action::TogglePanel;
        case Key::K: return Action::ToggleNormalLines;
        case Key::L: return Action::ToggleLightGizmos;
        case Key::H: return Action::ToggleKeyHelp;
        case Key::ShiftF12: return Action::ScreenshotWindow;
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
        case Action::StageMaterial: return setStage(s, Stage::Material);
        case Action::StageTexture: return setStage(s, Stage::Texture);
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
        case Action::ToggleSamples: s.samples = s.samples == 1 ? SAMPLES_KEY_VALUE : 1; return true;
        case Action::ResetView: {
            const SceneState start;
            s.eye = start.eye;
            s.rotateX = start.rotateX;
            s.rotateY = start.rotateY;
            s.zoom = start.zoom;
            return s.eye != before.eye || s.rotateX != before.rotateX || s.rotateY != before.rotateY ||
                   s.zoom != before.zoom;
        }
        case Action::ZoomIn: s.zoom = std::min(s.zoom * ZOOM_KEY_FACTOR, MAX_ZOOM); return s.zoom != before.zoom;
        case Action::ZoomOut: s.zoom = std::max(s.zoom / ZOOM_KEY_FACTOR, MIN_ZOOM); return s.zoom != before.zoom;
        case Action::ToggleTwoSided: s.twoSided = !s.twoSided; return true;
        case Action::ToggleAxes: s.axes = !s.axes; return true;
        case Action::ToggleNormalLines: s.showNormals = !s.showNormals; return true;
        case Action::NextPattern:
        case Action::ToggleFullScreen:
        case Action::TogglePresentation:
        case Action::InterfaceSmaller:
        case Action::InterfaceLarger:
        case Action::SaveScene:
        case Action::TogglePanel:
        case Action::ToggleLightGizmos:
        case Action::ToggleKeyHelp:
        case Action::ScreenshotWindow:
        case Action::Screenshot:
        case Action::Quit: return false;
    }
    return s.rotateX != before.rotateX || s.rotateY != before.rotateY || s.lights[0].ambient != before.lights[0].ambient ||
           s.specular != before.specular || s.shininess != before.shininess;
}

namespace {

constexpr double DEGREES = 3.14159265358979323846 / 180.0;

// v (not zero) moved around the origin: its azimuth about Y by `right` degrees, towards the
// screen's right for a viewer at v, and its elevation by `up` degrees, kept within the poles'
// MAX_ELEVATION_DEGREES. Its length stays.
glm::dvec3 orbited(glm::dvec3 v, double right, double up) {
    const double r = glm::length(v);
    const double azimuth = std::atan2(v.x, v.z) + right * DEGREES;
    const double limit = MAX_ELEVATION_DEGREES * DEGREES;
    const double elevation = std::clamp(std::asin(std::clamp(v.y / r, -1.0, 1.0)) + up * DEGREES, -limit, limit);
    return r * glm::dvec3(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                          std::cos(elevation) * std::cos(azimuth));
}

// v turned by `degrees` about the unit axis, right-handed (Rodrigues' formula).
glm::dvec3 rotated(glm::dvec3 v, glm::dvec3 axis, double degrees) {
    const double c = std::cos(degrees * DEGREES), sn = std::sin(degrees * DEGREES);
    return v * c + glm::cross(axis, v) * sn + axis * glm::dot(axis, v) * (1.0 - c);
}

// A rotation kept within --rotate-x's range: past it, the same angle within one turn.
float turned(float degrees, double by) {
    const double next = double(degrees) + by;
    return float(std::abs(next) > 36000.0 ? std::fmod(next, 360.0) : next);
}

}  // namespace

// Marked for translation (N_), shown translated (tr): the keys' names where they are words
// ("arrows", "wheel"), each action's text.
std::span<const KeyHelp> keyHelp() {
    static constexpr KeyHelp HELP[] = {
        {N_("arrows"), N_("rotate the object (rot_x, rot_y) by 5 degrees")},
        {"F1 / F2", N_("ambient - / + 0.1")},
        {"1 2 3 4", N_("stages ambient, diffuse, ellipsoid, pisanka")},
        {"5 6 7 8", N_("stages specular, point, spot, lights")},
        {"9 0", N_("stages material (gold), texture (the grid)")},
        {"N", N_("normals flat / smooth")},
        {"O / E / P", N_("next object / egg preset / pattern")},
        {"M", N_("specular model Phong / Blinn-Phong")},
        {"V", N_("shading per fragment / per vertex")},
        {"G", N_("gamma 1 / 2.2")},
        {"F3 / F4", "k_s - / + 0.1"},
        {"F5 / F6", N_("shininess / 2, * 2")},
        {"F7", N_("smooth edges: 4 samples a pixel / 1 (exact pixels)")},
        {"T", N_("one-sided / two-sided light")},
        {"A", N_("axes")},
        {"K", N_("normals drawn as lines")},
        {"L", N_("lights drawn over the picture")},
        {"+ / -", N_("zoom in / out")},
        {"Home", N_("reset the view")},
        {"Tab", N_("the parameter panel")},
        {"H", N_("this list")},
        {"F11", N_("full screen")},
        {"F9", N_("presentation mode: large panel text, thick lines, labelled vectors")},
        {"[ / ]", N_("interface smaller / larger")},
        {"F12", N_("screenshot (what render draws)")},
        {"Shift+F12", N_("screenshot of the window, panel included")},
        {"Ctrl+S", N_("save the scene")},
        {"Esc", N_("quit")},
        {N_("left drag"), N_("orbit the eye")},
        {N_("wheel"), N_("eye nearer / further")},
        {N_("right drag"), N_("turn the object")},
        {N_("Shift+drag"), N_("move light 0")},
        {N_("Ctrl+click"), N_("probe a point (on the background: none)")},
    };
    return HELP;
}

bool applyDrag(SceneState& s, Drag drag, double dx, double dy, int viewportHeight) {
    if (dx == 0.0 && dy == 0.0) return false;
    const SceneState before = s;
    switch (drag) {
        case Drag::Orbit:
            // Within --eye's range (a far eye near a pole could leave it).
            s.eye = glm::vec3(glm::clamp(orbited(glm::dvec3(s.eye), dx * ORBIT_DEGREES_PER_PIXEL, -dy * ORBIT_DEGREES_PER_PIXEL),
                                         -MAX_EYE_DISTANCE, MAX_EYE_DISTANCE));
            break;
        case Drag::Turn:
            s.rotateY = turned(s.rotateY, dx * TURN_DEGREES_PER_PIXEL);
            s.rotateX = turned(s.rotateX, -dy * TURN_DEGREES_PER_PIXEL);
            break;
        case Drag::MoveLight: {
            // In the viewer's frame: right and up as the screen shows them.
            const glm::dvec3 eye(s.eye);
            const glm::dvec3 forward = glm::normalize(-eye);
            const glm::dvec3 up0 = std::abs(forward.y) > 0.999 ? glm::dvec3(0, 0, -1) : glm::dvec3(0, 1, 0);
            const glm::dvec3 right = glm::normalize(glm::cross(forward, up0));
            const glm::dvec3 up = glm::cross(right, forward);
            LightSource& light = s.lights[0];
            if (light.kind == LightKind::Directional) {
                // Where the light comes from turns about the screen's vertical, then its horizontal.
                const glm::dvec3 toLight = -glm::dvec3(light.direction);
                const glm::dvec3 turned = rotated(rotated(toLight, up, dx * ORBIT_DEGREES_PER_PIXEL), right,
                                                  -dy * ORBIT_DEGREES_PER_PIXEL);
                light.direction = glm::vec3(-turned);
                break;
            }
            // In the plane through the light facing the eye, as far as the cursor moves there.
            const glm::dvec3 position(light.position);
            const double depth = std::max(glm::dot(position - eye, forward), 0.1);
            const double perPixel = 2.0 * depth * std::tan(22.5 * DEGREES) / double(s.zoom) / std::max(viewportHeight, 1);
            const glm::dvec3 moved = position + perPixel * (dx * right - dy * up);
            light.position = glm::vec3(glm::clamp(moved, -1000.0, 1000.0));
            break;
        }
    }
    return !(s == before);
}

bool applyWheel(SceneState& s, double steps) {
    const double r = glm::length(glm::dvec3(s.eye));
    const double next = std::clamp(r * std::pow(WHEEL_FACTOR, steps), MIN_EYE_DISTANCE, MAX_EYE_DISTANCE);
    if (next == r || r == 0.0) return false;
    const glm::vec3 before = s.eye;
    s.eye = glm::vec3(glm::dvec3(s.eye) * (next / r));
    return s.eye != before;
}

}  // namespace lightlab::core
