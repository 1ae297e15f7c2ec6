#pragma once
// Vertex attribute locations. Kept consistent with shaders/locations.glsl (tested in
// tests/render/ShaderSourceTest.cpp).
#include "render/Gl.h"

namespace lightlab::render {

constexpr GLuint POSITION_LOCATION = 0;
constexpr GLuint COLOR_LOCATION = 1;
constexpr GLuint NORMAL_LOCATION = 2;
constexpr GLuint SURFACE_LOCATION = 3;

}  // namespace lightlab::render
