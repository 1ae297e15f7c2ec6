#include "core/EggPresets.h"

#include <array>
#include <cmath>

namespace lightlab::core {
namespace {

// Quoted in docs/eggs.md with where each was found.
const std::array<EggPreset, 10> PRESETS = {{
    {"hen", 0, 0, 0, 0, "measured: Gallus gallus, Stoddard et al. 2017 (8 eggs, 54.2 mm)", "Gallus gallus"},
    {"guillemot", 0, 0, 0, 0, "measured: Uria aalge, Stoddard et al. 2017 (33 eggs, 81.7 mm)", "Uria aalge"},
    {"ostrich", 0, 0, 0, 0, "measured: Struthio camelus, Stoddard et al. 2017 (6 eggs, 144.2 mm)", "Struthio camelus"},
    {"mallard", 0, 0, 0, 0, "measured: Anas platyrhynchos, Stoddard et al. 2017 (161 eggs, 57.7 mm)", "Anas platyrhynchos"},
    {"pigeon", 0, 0, 0, 0, "measured: Columba livia, Stoddard et al. 2017 (2 eggs, 38.1 mm)", "Columba livia"},
    {"blackbird", 0, 0, 0, 0, "measured: Turdus merula, Stoddard et al. 2017 (61 eggs, 30.4 mm)", "Turdus merula"},
    {"house-sparrow", 0, 0, 0, 0, "measured: Passer domesticus, Stoddard et al. 2017 (242 eggs, 21.4 mm)", "Passer domesticus"},
    {"king-penguin", 0, 0, 0, 0, "measured: Aptenodytes patagonicus, Stoddard et al. 2017 (1 egg, 100.2 mm)", "Aptenodytes patagonicus"},
    {"ural-owl", 1.0, 1.0, 0.0, 0.86602540378443865, "illustrative (a sphere, D = L sqrt(3)/2): C. Hill (scipython.com, 2021)"},
    {"pear", 11.5, 7.8, 1.1, 5.6, "the 'pear-shaped egg' example of the R package biogeom (man/NRGE.Rd), in cm"},
}};

}  // namespace

std::span<const EggPreset> eggPresets() { return PRESETS; }

const EggPreset* findEggPreset(std::string_view name) {
    for (const EggPreset& p : PRESETS)
        if (p.name == name) return &p;
    return nullptr;
}

EggParams scaledEgg(const EggPreset& p, double length) {
    if (!p.species.empty()) return speciesEgg(*findSpecies(p.species), length);  // the table is embedded
    const double k = length / p.length;
    return {length, p.breadth * k, p.shift * k, p.d4 * k, {}};
}

EggParams speciesEgg(const Species& species, double length) {
    EggParams egg;
    egg.length = length;
    egg.breadth = length * bakerMaxY(species.t(), species.lambda());
    egg.shift = -0.5 * length * bakerWidestU(species.lambda());  // the widest point at x = -w
    egg.species = species.key;
    return egg;
}

}  // namespace lightlab::core
