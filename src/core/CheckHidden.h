#pragma once
// What a screenshot's state cannot show: the mistakes that draw exactly the correct picture in it
// (the normal matrix left out at rotations (0, 0), abs for max where no visible face turns away),
// and a state reachable with the sheet's arrow keys from the start in which each of them draws a
// picture of its own. `lightlab check` says both, so that "right" is not read as "my program is
// right" where the picture could not tell.
#include "core/Check.h"

#include <optional>
#include <string>
#include <vector>

namespace lightlab::core {

struct Hidden {
    std::vector<Mistake> mistakes;  // those of `identical` that some state of this stage shows
    std::optional<Reveal> reveal;   // a state that shows every one of them
};

// Of `identical` (the mistakes whose picture equals the correct one in `state`), those the stage
// can show at all (a mistake of the highlight shows nowhere on a stage without one: it is left
// out), and the first state, in the order of the fewest key presses from (0, 0) among a few
// dozen, that shows them all: each differs from the correct picture by more than a faint shade
// in a share of the object's pixels. Small pictures of the state's aspect are drawn for it.
Hidden hiddenMistakes(const SceneState& state, const CheckRender& render, const std::vector<Mistake>& identical);

// "7 presses of Up and 8 of Right": the arrow keys from the start (0, 0) to a state.
std::string keyPresses(const Reveal& r);

}  // namespace lightlab::core
