#pragma once
// How the panels (the window's, the web page's) present a state: the parameter table in groups,
// and the equation the state sums with its numbers in it.
#include "core/SceneState.h"

#include <string>
#include <string_view>
#include <vector>

namespace lightlab::core {

// The panels' groups, each a list of the table's names in the table's order. A parameter the
// table has and no group names falls into "More" (the panel tests keep them all shown).
struct ParameterGroup {
    const char* title;
    std::vector<std::string_view> names;
};
const std::vector<ParameterGroup>& parameterGroups();

// The equation the current state sums, with its numbers: the sheet's eq. 3 (or eq. 1 in the
// ambient stage) with C_m, C_l, A_l and l, or LIGHTING.md's sum with k_s, alpha, the lights'
// kinds and gamma. Several lines.
std::string equationText(const SceneState& state);

}  // namespace lightlab::core
