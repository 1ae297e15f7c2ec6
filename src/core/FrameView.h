#pragma once
// One frame's view of a state, computed once and handed down to everything that draws it: the
// projection of the picture's size, the camera, and the mistake's matrices (core::MistakenView).
#include "core/Mistake.h"
#include "core/SceneState.h"

#include <glm/mat4x4.hpp>

namespace lightlab::core {

struct FrameView {
    glm::mat4 projection{1.0f}, view{1.0f};
    MistakenView mistaken;
    glm::mat4 toClip() const { return projection * view; }  // world to clip space
};

inline FrameView frameView(const SceneState& s, int width, int height) {
    return {projectionMatrix(width, height, s.zoom), viewMatrix(s.eye), mistakenView(s)};
}

}  // namespace lightlab::core
