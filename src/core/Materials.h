#pragma once
// The 24 classic materials of the Red Book's teapots program (data/materials/, MATERIALS.md):
// each sets k_a, k_d, k_s and the shininess alpha at once (--material gold). The table is
// embedded at build time; MATERIAL_NAMES is the parameter's list of choices, in the table's order
// (checked against it when the table is first read).
#include <array>
#include <glm/vec3.hpp>
#include <span>
#include <string_view>

namespace lightlab::core {

constexpr int MATERIAL_COUNT = 24;
inline constexpr std::array<std::string_view, MATERIAL_COUNT> MATERIAL_NAMES = {
    "emerald",      "jade",         "obsidian",      "pearl",         "ruby",         "turquoise",
    "brass",        "bronze",       "chrome",        "copper",        "gold",         "silver",
    "black-plastic", "cyan-plastic", "green-plastic", "red-plastic",  "white-plastic", "yellow-plastic",
    "black-rubber", "cyan-rubber",  "green-rubber",  "red-rubber",    "white-rubber", "yellow-rubber"};

// The index of a name in MATERIAL_NAMES, or -1.
constexpr int materialIndex(std::string_view name) {
    for (int i = 0; i < MATERIAL_COUNT; ++i)
        if (MATERIAL_NAMES[std::size_t(i)] == name) return i;
    return -1;
}

struct NamedMaterial {
    std::string_view name, kind;  // "gold", "metal" (gem, metal, plastic, rubber)
    glm::vec3 ambient{0.0f}, diffuse{0.0f}, specular{0.0f};  // k_a, k_d, k_s (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR)
    float shininessFraction = 0.0f;  // as the program writes it
    float shininess = 0.0f;          // the exponent alpha = 128 * fraction, as the program passes it
};

// The table, in its order (MATERIAL_NAMES's).
std::span<const NamedMaterial> namedMaterials();
// By index into MATERIAL_NAMES.
const NamedMaterial& namedMaterial(int index);

// The Red Book plate's light (teapots.c): directional, white, from (0, 3, 3) towards the origin,
// a global ambient of 0.2.
constexpr float REDBOOK_AMBIENT = 0.2f;
inline glm::vec3 redBookLightDirection() { return {0.0f, -0.70710678f, -0.70710678f}; }

}  // namespace lightlab::core
