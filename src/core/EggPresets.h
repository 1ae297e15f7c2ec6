#pragma once
// Egg shapes by name, for --egg-preset and the window's E key. Each gives L, B, w and D of the
// universal egg formula as its source printed them; lightlab keeps the proportions and scales
// them to the scene's egg length (2.6 by default, --egg-length to change it).
//
// These are the illustrative shapes of the public sources named in `source` (docs/eggs.md), not
// measurements of particular eggs.
#include "core/SceneState.h"

#include <span>
#include <string_view>

namespace lightlab::core {

struct EggPreset {
    std::string_view name;
    double length, breadth, shift, d4;  // L, B, w, D as published (units in `source`)
    std::string_view source;
};

std::span<const EggPreset> eggPresets();
const EggPreset* findEggPreset(std::string_view name);

// The preset's proportions at the given length.
EggParams scaledEgg(const EggPreset& preset, double length);

}  // namespace lightlab::core
