#pragma once
// A CPU mesh: what every generator returns and the one thing render/ uploads.
//
// Triangles are indexed with 32-bit indices and wind counter-clockwise seen from outside, so a
// closed mesh's front faces point out. Lines (the axes) are pairs of indices.
// Attributes per vertex (locations in shaders/locations.glsl):
//   position  object space
//   color     C_m, the material colour, each channel in [0, 1]
//   normal    unit length in object space (zero only for unlit lines)
//   surface   (s, t): s in [0, 1] along the solid from its start (x min) to its end (x max),
//             t in [0, 1] the angle around the X axis as a fraction of a turn; on the cube (v, u) of
//             MATERIALS.md's face table. So (t, s) is MATERIALS.md's texture coordinates (u, v) on
//             every mesh (textureCoordinates).
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace lightlab::core {

struct Vertex {
    glm::vec3 position;
    glm::vec3 color;
    glm::vec3 normal;
    glm::vec2 surface;
};

// MATERIALS.md's (u, v) of a vertex: u around (to the right on a cube's face), v along (down).
inline glm::vec2 textureCoordinates(const Vertex& v) { return {v.surface.y, v.surface.x}; }

enum class Primitive { Triangles, Lines };

struct Mesh {
    Primitive primitive = Primitive::Triangles;
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;

    std::size_t triangleCount() const { return primitive == Primitive::Triangles ? indices.size() / 3 : 0; }
};

}  // namespace lightlab::core
