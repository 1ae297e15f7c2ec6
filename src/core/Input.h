#pragma once
// The input model: keys -> actions -> scene state, in core so that a test can press F2 without a
// window. The platform layer only translates its key codes into Key.
#include "core/SceneState.h"

#include <optional>
#include <span>

namespace lightlab::core {

// What the keys step through, within LIGHTING.md's ranges.
constexpr int SPECULAR_KEY_STEPS = 10;                           // F3 / F4: k_s -/+ 1/10, in [0, 1]
constexpr float SHININESS_KEY_MIN = 1.0f, SHININESS_KEY_MAX = 1024.0f;  // F5 / F6 halve / double alpha
constexpr float GAMMA_KEY_VALUE = float(2.2);
constexpr int SAMPLES_KEY_VALUE = 4;  // F7: 1 sample <-> this many (smooth edges)  // G: gamma 1 <-> this, the float --gamma 2.2 parses to

enum class Key {
    Up, Down, Left, Right, F1, F2, F3, F4, F5, F6, F7,
    Digit1, Digit2, Digit3, Digit4, Digit5, Digit6, Digit7, Digit8, Digit9, Digit0,
    N, O, E, P, M, V, G, F12, Escape,
    Home, Plus, Minus, T, A, F11, Tab, L, K, H, F9, BracketLeft, BracketRight,
    CtrlS,    // S with Control held
    ShiftF12  // F12 with Shift held
};

enum class Action {
    RotateXUp,      // Up: rot_x + 5 degrees
    RotateXDown,    // Down: rot_x - 5
    RotateYDown,    // Left: rot_y - 5
    RotateYUp,      // Right: rot_y + 5
    AmbientDown,    // F1: ambient - 0.1, kept in [0, 1]
    AmbientUp,      // F2: ambient + 0.1
    StageAmbient,   // 1
    StageDiffuse,   // 2
    StageEllipsoid, // 3
    StagePisanka,   // 4
    StageSpecular,  // 5
    StagePoint,     // 6
    StageSpot,      // 7
    StageLights,    // 8
    StageMaterial,  // 9
    StageTexture,   // 0
    ToggleNormals,  // N: flat <-> smooth
    NextObject,     // O: cube, ellipsoid, hugelschaffer, universal-egg, pisanka, cube, ...
    NextEggPreset,  // E: the next egg preset (on an egg; from another object, the universal egg)
    NextPattern,    // P: the next pattern preset (the app loads it; it shows on the pisanka)
    ToggleSpecularModel,  // M: Phong <-> Blinn-Phong
    ToggleShading,        // V: per fragment <-> per vertex (Gouraud)
    ToggleGamma,          // G: gamma 1 <-> 2.2 (any other gamma goes to 1)
    SpecularDown,         // F3: k_s - 0.1, kept in [0, 1]
    SpecularUp,           // F4: k_s + 0.1
    ShininessDown,        // F5: alpha halved, kept in [1, 1024]
    ShininessUp,          // F6: alpha doubled
    ToggleSamples,        // F7: multisampling off (1 sample, the exact pixels) <-> SAMPLES_KEY_VALUE samples
    ResetView,            // Home: the eye, the rotation and the zoom as they start
    ZoomIn,               // +: zoom * 1.25, kept in [MIN_ZOOM, MAX_ZOOM]
    ZoomOut,              // -: zoom / 1.25
    ToggleTwoSided,       // T: one-sided <-> two-sided light
    ToggleAxes,           // A: the axes shown or not
    ToggleNormalLines,    // K: the normals drawn as short lines or not (--show-normals)
    ToggleLightGizmos,    // L (the app's: the lights drawn over the picture, or not)
    ToggleKeyHelp,        // H (the app's: the overlay of every key and mouse action)
    ToggleFullScreen,     // F11 (the app's: the window fills its monitor or comes back)
    TogglePresentation,   // F9 (the app's: presentation mode, the interface scaled for a room, lines thick)
    InterfaceSmaller,     // [ (the app's: the panel's text and the lines 1.25 times smaller)
    InterfaceLarger,      // ] (the app's: 1.25 times larger)
    SaveScene,            // Ctrl+S (the app writes the state as a scene file)
    TogglePanel,          // Tab (the app's: the parameter panel shown or hidden)
    ScreenshotWindow,     // Shift+F12 (the app saves the window as it looks, panel included)
    Screenshot,     // F12 (the app saves it; the state does not change)
    Quit,           // Esc
};

std::optional<Action> actionForKey(Key key);

// Every key and mouse action of the window in words, for its start-up line and H's overlay.
struct KeyHelp {
    const char* keys;
    const char* does;
};
std::span<const KeyHelp> keyHelp();

// Applies a state-changing action; NextPattern, ToggleFullScreen, SaveScene, TogglePanel,
// ToggleLightGizmos, ToggleKeyHelp, the presentation's and the interface's, the screenshots and
// Quit are the app's and leave the state as
// it is.
// Returns true when the state changed (the picture must be redrawn).
bool applyAction(SceneState& state, Action action);

// The mouse. The window hands over every movement made with a button held, in pixels (x to the
// right, y down, as windows count them), and every turn of the wheel.
enum class Drag {
    Orbit,      // left button: the eye circles the origin, moving the way the mouse moves
    Turn,       // right button: rot_y with x, rot_x against y (dragging up is the Up arrow)
    MoveLight,  // Shift and a button: light 0 follows the mouse. A directional light's "from"
                // turns about the screen's vertical and horizontal (it comes from where the mouse
                // goes); a point or spot light moves in the screen's plane through it
};
constexpr double ORBIT_DEGREES_PER_PIXEL = 0.4, TURN_DEGREES_PER_PIXEL = 0.5;
constexpr double MAX_ELEVATION_DEGREES = 89.0;  // the eye stops short of the poles
constexpr double WHEEL_FACTOR = 0.9;            // the eye's distance per step of the wheel (towards you: nearer)
constexpr double MIN_EYE_DISTANCE = 1.0, MAX_EYE_DISTANCE = 50.0;  // 50: --eye's range holds
constexpr float ZOOM_KEY_FACTOR = 1.25f;

// A drag of (dx, dy) pixels in a viewport `viewportHeight` pixels high. True when the state changed.
bool applyDrag(SceneState& state, Drag drag, double dx, double dy, int viewportHeight);
// `steps` turns of the wheel, positive away from the user (nearer). True when the state changed.
bool applyWheel(SceneState& state, double steps);

}  // namespace lightlab::core
