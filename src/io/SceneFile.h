#pragma once
// Scene files (TOML): everything that decides a picture. The keys are the parameters of
// core/Parameters.h (the long options without their dashes), with TOML values, plus the lights
// as [[light]] tables, which replace the stage's lights:
//
//   stage = "spot"
//   rotate-x = 15
//   eye = [6, 4, 5]
//   [[light]]
//   type = "spot"              # directional | point | spot
//   position = [0, 4, 0]       # point and spot
//   direction = [0, -1, 0]     # directional: where the light travels; spot: its axis
//   angles = [15, 25]          # spot: inner and outer half-angles in degrees
//
// and `compare = "shading=vertex,fragment"` (--compare: the picture in two halves).
//
// `lightlab render --scene FILE.toml` with no other option draws the picture the file describes.
#include "core/Comparison.h"
#include "core/Parameters.h"
#include "core/SceneBuild.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace lightlab::io {

// An error in a scene file: "SOURCE:LINE:COLUMN: what was expected", one printable line.
struct SceneError : std::runtime_error {
    explicit SceneError(const std::string& message);
};

// The largest scene file read; anything larger is refused before it is read.
constexpr std::size_t MAX_SCENE_BYTES = 1 << 20;

// Parses TOML text (`source` names it in messages; a pattern file named in it is found relative
// to `folder`). Every value is checked against the parameter table; throws SceneError.
core::SceneInput parseScene(std::string_view text, const std::string& source, const std::filesystem::path& folder);

// Reads a regular .toml file of at most MAX_SCENE_BYTES; throws SceneError.
core::SceneInput loadScene(const std::string& path);

// The state as a scene file that reads back to the same state; a pattern file is named relative
// to `folder`, where the scene file goes. With a comparison, its `compare = "NAME=A|B"` too.
std::string writeScene(const core::SceneState& state, const std::filesystem::path& folder,
                       const core::Comparison* comparison = nullptr);

}  // namespace lightlab::io
