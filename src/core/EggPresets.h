#pragma once
// Egg shapes by name, for --egg-preset and the window's E key. Each gives L, B, w and D of the
// universal egg formula as its source printed them; lightlab keeps the proportions and scales
// them to the scene's egg length (2.6 by default, --egg-length to change it).
//
// Most are measured: a species of Stoddard et al.'s table (core/Species.h), its average egg by
// Baker's model; the rest are the illustrative universal-egg shapes of the sources named in
// `source` (docs/eggs.md).
#include "core/SceneState.h"
#include "core/Species.h"

#include <span>
#include <string_view>

namespace lightlab::core {

struct EggPreset {
    std::string_view name;
    double length, breadth, shift, d4;  // L, B, w, D as published (units in `source`); 0 where measured
    std::string_view source;
    std::string_view species = {};      // measured: the species' key in the table
};

std::span<const EggPreset> eggPresets();
const EggPreset* findEggPreset(std::string_view name);

// The preset's proportions at the given length.
EggParams scaledEgg(const EggPreset& preset, double length);
// A species' average egg at the given length (B and w its breadth and widest point there).
EggParams speciesEgg(const Species& species, double length);

}  // namespace lightlab::core
