#pragma once
// A random state of everything a scene holds, for the tests that write a state out and read it
// back (scene files, the web page's address).
#include "core/EggPresets.h"
#include "core/LightModel.h"
#include "core/SceneState.h"
#include "io/PatternFile.h"

#include <glm/geometric.hpp>
#include <random>
#include <string>
#include <vector>

namespace lightlab::test {

// A random state of everything a scene holds.
inline core::SceneState randomState(std::mt19937& random) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), coord(-4.0f, 4.0f);
    auto pick = [&](int n) { return int(random() % unsigned(n)); };
    core::SceneState s;
    core::applyStage(s, core::Stage(pick(core::STAGES)));
    if (pick(2)) s.object = core::ObjectKind(pick(core::OBJECT_KINDS));
    s.lights.clear();
    const int count = 1 + pick(core::MAX_LIGHTS);
    for (int i = 0; i < count; ++i) {
        core::LightSource l;
        l.kind = core::LightKind(pick(3));
        l.color = {unit(random), unit(random), unit(random)};
        l.ambient = unit(random);
        l.position = {coord(random), coord(random), coord(random)};
        l.direction = glm::normalize(glm::vec3(coord(random), coord(random), coord(random)) + glm::vec3(0, 0, 0.01f));
        l.attenuation = {unit(random) + 0.01f, unit(random), unit(random)};
        l.innerDegrees = 40.0f * unit(random);
        l.outerDegrees = l.innerDegrees + 40.0f * unit(random);
        // Only the fields of its kind are written: the others keep their defaults.
        const core::LightSource defaults;
        if (l.kind == core::LightKind::Directional) l.position = defaults.position, l.attenuation = defaults.attenuation;
        if (l.kind != core::LightKind::Spot) l.innerDegrees = defaults.innerDegrees, l.outerDegrees = defaults.outerDegrees;
        if (l.kind == core::LightKind::Point) l.direction = defaults.direction;
        s.lights.push_back(l);
    }
    if (pick(2)) s.objectColor = glm::vec3(unit(random), unit(random), unit(random));
    s.rotateX = coord(random) * 100.0f;
    s.rotateY = coord(random);
    s.eggA = 0.5 + unit(random);
    s.eggB = 0.3 + unit(random) / 3.0;
    if (pick(2)) {
        s.egg.length = 2.0 + unit(random);
        const core::EggPreset& preset = core::eggPresets()[std::size_t(pick(5))];
        s.egg = core::scaledEgg(preset, s.egg.length);
        s.eggPreset = std::string(preset.name);
    }
    if (pick(4) == 0) {  // a measured species' egg, at the egg's length
        const auto table = core::speciesTable();
        s.egg = core::speciesEgg(table[std::size_t(pick(int(table.size())))], s.egg.length);
        s.eggPreset.clear();
    }
    if (pick(2)) s.stacks = 3 + pick(200);
    if (pick(2)) s.slices = 3 + pick(200);
    if (pick(2)) s.normals = core::NormalMode(pick(2));
    s.twoSided = pick(2);
    s.axes = pick(2);
    s.width = 16 + pick(2000);
    s.height = 16 + pick(2000);
    s.zoom = 1.0f + 9.0f * unit(random);
    const std::vector<std::string> presets = io::patternPresetNames();
    const std::string pattern = presets[std::size_t(pick(int(presets.size())))];
    s.pattern = io::loadPattern(pattern).ornament;
    s.patternName = pattern;
    s.specular = unit(random);
    s.shininess = 1.0f + 1023.0f * unit(random);
    s.specularModel = core::SpecularModel(pick(2));
    s.shading = core::Shading(pick(2));
    s.eye = {coord(random) + 5.0f, coord(random), coord(random)};
    s.gamma = 1.0f + 2.0f * unit(random);
    s.terms = {bool(pick(2)), bool(pick(2)), true};
    s.background = {unit(random), unit(random), unit(random)};
    return s;
}

}  // namespace lightlab::test
