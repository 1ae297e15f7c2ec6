#pragma once
// A scene built from its settings: the values given (a scene file's, the command line's), each
// with where it came from, applied in the table's order with the stage first, then the checks
// only the whole state can make.
#include "core/Parameters.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::core {

// One value of a parameter and where it came from, for messages: "--stacks" or
// "scene.toml:3:9: stacks".
struct Setting {
    const Parameter* parameter = nullptr;
    ParameterValue value;
    std::string origin;   // "--stacks", "scene.toml:3:9: stacks"
    std::string written;  // the value as written, quoted for messages ("'2'"); may be empty
};

// What the caller resolves that core cannot read: a pattern's preset or file.
struct PatternChoice {
    Ornament ornament;
    std::string name;  // for the title
    std::string file;  // the file it came from, empty for a preset
};
using PatternLoader = std::function<PatternChoice(const std::string& text, const std::string& origin)>;

// Everything a scene is made of: settings from a scene file and the command line (a later one of
// the same parameter replaces an earlier one), and the lights of a scene file.
struct SceneInput {
    std::vector<Setting> settings;
    std::optional<std::vector<LightSource>> lights;  // replaces the stage's lights
    std::string lightsOrigin;                        // "scene.toml" for messages
    // A scene file's `compare = "NAME=A,B"` (--compare's value, parsed by the caller), and where.
    std::optional<std::string> compare;
    std::string compareOrigin;
    void add(Setting setting);                       // replaces a setting of the same parameter
    const Setting* find(std::string_view name) const;
};

// Applies the input to a default state: the stage (and its lights), the scene file's lights,
// then every setting in the table's order; then checks what only the whole state can say (the
// egg, the lights). Throws ParameterError with the origin in front of each message.
SceneState buildScene(const SceneInput& input, const PatternLoader& loadPattern);

// One parameter given as text (the command line's form) set on the state, as the window's and the
// page's panels edit it: parsed and checked, set, then the whole state checked (sceneProblem).
// Throws ParameterError in the command line's words ("--ambient must be a number in [0, 1], got
// '2'"), the state left as it was.
void editParameter(SceneState& state, const Parameter& p, const std::string& text, const PatternLoader& loadPattern);

// What only the whole state can say is wrong with it, after every value passed its own check:
// no valid egg (`parameter` the egg size at fault, "egg-shift"; the message "no valid egg: ..."),
// or lights the model cannot use (`parameter` empty). buildScene, the panel and --compare ask it.
struct SceneProblem {
    std::string parameter;
    std::string message;
};
std::optional<SceneProblem> sceneProblem(const SceneState& state);

}  // namespace lightlab::core
