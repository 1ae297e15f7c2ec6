#include "core/SceneBuild.h"

#include "core/EggPresets.h"
#include "core/LightModel.h"
#include "core/Shapes.h"
#include "core/Text.h"
#include "core/Translate.h"
#include "core/ValueCheck.h"

namespace lightlab::core {
namespace {
using T = ParameterType;
using values::text;

using values::got;
using values::saysMustBe;
}  // namespace

void SceneInput::add(Setting setting) {
    for (Setting& s : settings)
        if (s.parameter == setting.parameter) {
            s = std::move(setting);
            return;
        }
    settings.push_back(std::move(setting));
}

const Setting* SceneInput::find(std::string_view name) const {
    for (const Setting& s : settings)
        if (s.parameter->name == name) return &s;
    return nullptr;
}

SceneState buildScene(const SceneInput& input, const PatternLoader& loadPattern) {
    SceneState s;
    const auto apply = [&](const Setting& setting) {
        try {
            if (setting.parameter->type == T::Path) {
                PatternChoice pattern = loadPattern(text(setting.value), setting.origin);
                s.pattern = std::move(pattern.ornament);
                s.patternName = std::move(pattern.name);
                s.patternFile = std::move(pattern.file);
            } else {
                setting.parameter->set(s, setting.value);
            }
        } catch (const ParameterError& e) {
            const std::string what = e.what();
            const bool range = saysMustBe(what) && !setting.written.empty();
            throw ParameterError(setting.origin + " " + what + (range ? got(setting.written) + e.hint : ""));
        }
    };
    if (const Setting* stage = input.find("stage")) apply(*stage);
    if (input.lights) s.lights = *input.lights;
    for (const Parameter& p : parameters())
        if (const Setting* setting = input.find(p.name); setting && p.name != "stage") apply(*setting);

    if (auto problem = sceneProblem(s)) {
        if (problem->parameter.empty())  // the lights
            throw ParameterError((input.lights ? input.lightsOrigin + ": " : std::string()) + problem->message);
        // Named by the parameter at fault where it was given, else by the one given that made it so.
        const Setting* setting = input.find(problem->parameter);
        for (const char* given : {"egg-length", "egg-preset", "egg-breadth", "egg-shift", "egg-d4"})
            if (!setting) setting = input.find(given);
        const std::string origin = setting ? setting->origin : "--" + problem->parameter;
        throw ParameterError(origin + ": " + problem->message);
    }
    return s;
}

void editParameter(SceneState& state, const Parameter& p, const std::string& text, const PatternLoader& loadPattern) {
    const std::string origin = std::string("--").append(p.name);
    SceneState next = state;
    try {
        if (p.type == T::Path) {
            PatternChoice pattern = loadPattern(text, origin);
            next.pattern = std::move(pattern.ornament);
            next.patternName = std::move(pattern.name);
            next.patternFile = std::move(pattern.file);
        } else {
            p.set(next, parseParameter(p, text));
        }
    } catch (const ParameterError& e) {
        const std::string what = e.what();
        const bool range = saysMustBe(what) && p.type != T::Path;
        throw ParameterError(origin + " " + what + (range ? got(quoted(text)) + e.hint : std::string()));
    }
    if (auto problem = sceneProblem(next)) throw ParameterError(origin + ": " + problem->message);
    state = std::move(next);
}

std::optional<SceneProblem> sceneProblem(const SceneState& s) {
    if (auto egg = s.egg.species.empty() ? eggProblem(s.egg.length, s.egg.breadth, s.egg.shift, s.egg.d4) : std::nullopt)
        return SceneProblem{"egg-" + egg->parameter, fill(tr("no valid egg: %s"), {egg->message})};
    if (auto lights = validateLights(s.lights)) return SceneProblem{"", *lights};
    return std::nullopt;
}

}  // namespace lightlab::core
