#pragma once
// The input model: keys -> actions -> scene state, in core so that a test can press F2 without a
// window. The platform layer only translates its key codes into Key.
#include "core/SceneState.h"

#include <optional>

namespace lightlab::core {

enum class Key { Up, Down, Left, Right, F1, F2, Digit1, Digit2, Digit3, Digit4, Digit5, Digit6, Digit7, Digit8, N, O, E, P, F12, Escape };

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
    ToggleNormals,  // N: flat <-> smooth
    NextObject,     // O: cube, ellipsoid, hugelschaffer, universal-egg, pisanka, cube, ...
    NextEggPreset,  // E: the next egg preset (on an egg; from another object, the universal egg)
    NextPattern,    // P: the next pattern preset (the app loads it; it shows on the pisanka)
    Screenshot,     // F12 (the app saves it; the state does not change)
    Quit,           // Esc
};

std::optional<Action> actionForKey(Key key);

// Applies a state-changing action; NextPattern, Screenshot and Quit are the app's and leave the
// state as it is.
// Returns true when the state changed (the picture must be redrawn).
bool applyAction(SceneState& state, Action action);

}  // namespace lightlab::core
