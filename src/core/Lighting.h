#pragma once
// The CPU reference of the sheet's lighting equations; shaders/lit.frag computes the same.
//
//   Ambient          C_f = C_m * C_l * A_l                          (eq. 1-2)
//   Diffuse          C_f = C_m * C_l * (A_l + max(0, dot(n, -L)))   (eq. 3 as the shader writes it)
//   DiffuseTwoSided  C_f = C_m * C_l * (A_l + |dot(n, -L)|)         (eq. 3 as the sheet writes it)
//
// Per channel, n the unit world-space normal, L the unit light direction (world space, the
// direction the light travels), clamped to [0, 1], no gamma.
#include <cstdint>
#include <glm/vec3.hpp>

namespace lightlab::core {

enum class LightingModel { Ambient, Diffuse, DiffuseTwoSided };

struct Light {
    glm::vec3 color{1.0f};            // C_l
    glm::vec3 direction{0, -1, 0};    // L, unit length
    float ambient = 0.5f;             // A_l
};

// A_d: the diffuse factor for a unit normal (0 for the ambient model).
float diffuseFactor(LightingModel model, const Light& light, glm::vec3 normal);

// C_f in [0, 1] per channel.
glm::vec3 shade(LightingModel model, const Light& light, glm::vec3 materialColor, glm::vec3 normal);

// The 8-bit value a UNORM framebuffer stores for c in [0, 1]: round(c * 255).
std::uint8_t toUnorm8(float c);
// Relative luminance of stored values (Rec. 709 weights): enough to order dyes, or to tell a light
// background from a dark one.
inline float luminance(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

}  // namespace lightlab::core
