#pragma once
// The names of the probe's vectors (n, l, v, r or h) beside their arrows' tips, in their arrows'
// colours: drawn into a figure by `render --show-vectors`, and over the window's picture.
#include "core/Gizmos.h"
#include "core/Image.h"
#include "core/SceneState.h"

#include <glm/vec4.hpp>
#include <string>
#include <vector>

namespace lightlab::app {

struct VectorLabel {
    std::string name;
    glm::ivec4 box{0};  // x, y from the top-left corner, width, height of the text
    glm::vec3 color{0.0f};
};

// Where each vector's name goes in a picture of width x height seen as `state` sees: beyond its
// tip, moved further out where an earlier label is in the way (n, l and r can point the same
// way), text `scale` pixels a font pixel. A vector whose tip is behind the eye has none.
std::vector<VectorLabel> placeVectorLabels(const core::SceneState& state, int width, int height,
                                           const std::vector<core::ProbeVector>& vectors, int scale);
// The labels drawn into a figure: each name over a dark shadow.
void drawVectorLabels(core::Image& image, const std::vector<VectorLabel>& labels, int scale);
// One label as a small opaque picture (the window copies it over its picture): the name on a
// black box `scale` pixels wider on each side.
core::Image vectorLabelImage(const VectorLabel& label, int scale);

}  // namespace lightlab::app
