#pragma once
// The CPU's view of one pixel: the ray through its centre, the nearest front face of the
// object it meets, and what the lighting equations make of that point, term by term. The
// `lightlab probe` command prints it; the GL tests hold rendered pixels to it.
#include "core/LightModel.h"
#include "core/Lighting.h"
#include "core/Mesh.h"
#include "core/SceneState.h"

#include <glm/vec2.hpp>
#include <optional>

namespace lightlab::core {

struct RayHit {
    std::size_t triangle = 0;
    glm::vec3 barycentric{0.0f};  // of the triangle's three corners, perspective-correct
    glm::vec3 objectPosition{0.0f}, worldPosition{0.0f};
    glm::vec3 objectNormal{0.0f};  // interpolated and renormalised, as the fragment shader does
    glm::vec2 surface{0.0f};
    glm::vec3 color{0.0f};         // the mesh's colour there (C_m before an ornament)
};

// The nearest counter-clockwise (front) triangle that the ray through the centre of pixel
// (x, y), counted from the top-left corner, meets; nothing when it meets none.
std::optional<RayHit> castPixel(const Mesh& mesh, const SceneState& state, int x, int y);

// MATERIALS.md's maps at a hit: the coordinates and each map's sample (nearest or linear; a
// mipmapped map's level 0 linear sample, what a magnified pixel shows).
struct MapSamples {
    glm::dvec2 uv{0.0};  // (t, s) times the repeats, before wrapping
    std::optional<TextureSample> diffuse, specular, emission;  // D, S, E
};

// The surface's input with the maps applied: k_a * D, k_d * D, k_s * S, k_e + E.
SurfaceInput mappedInput(SurfaceInput in, const MapSamples& maps);

// The maps' samples at surface coordinates (s, t) of a state's object.
MapSamples sampleMaps(const SceneState& state, glm::vec2 surface);

// The terms of the equations at a hit.
struct PixelExplanation {
    glm::vec3 materialColor{0.0f};  // C_m (the ornament's colour on a pisanka)
    int ornamentLayer = -1;         // the layer that gave it, -1 for the background / plain mesh
    glm::vec3 worldNormal{0.0f};    // normalMatrix * n, renormalised
    float dotNL = 0.0f;             // dot(n, -L)
    float diffuse = 0.0f;           // A_d
    glm::vec3 unclamped{0.0f};      // C_m * C_l * (A_l + A_d)
    glm::vec3 color{0.0f};          // clamped to [0, 1]
    // The whole model of LIGHTING.md at the point (every light, specular, terms), in double.
    LightingResult lighting;
    glm::dvec3 output{0.0};         // C_out = lighting.color ^ (1 / gamma): what the pixel holds
    std::optional<MapSamples> maps;  // where the state has lighting maps
};

PixelExplanation explainHit(const SceneState& state, const RayHit& hit);

// Per vertex with maps (MATERIALS.md, not on a pisanka): each corner's P (the lit part with the
// untextured k_a and k_d, clamped) and H (the highlight, clamped), interpolated with the hit's
// barycentrics, and C_f = clamp(k_e + E + D * P + S * H, 0, 1) with the hit's texels (before gamma).
struct GouraudMapped {
    glm::dvec3 lit{0.0}, highlight{0.0};  // P and H at the hit
    glm::dvec3 color{0.0};                // C_f
};
GouraudMapped gouraudMapped(const Mesh& mesh, const SceneState& state, const RayHit& hit, const MapSamples& maps);

// Per vertex on a pisanka, whose C_m (the ornament's, `materialColor` at the hit) varies inside a
// triangle: the corners' sums that do not depend on it interpolated (lit.vert): without material
// colours C_f = clamp(C_m * factor + highlight); with them (and maps)
// C_f = clamp(k_e + E + D * (k_a * ambient + k_d * diffuse) + S * highlight), k_a and k_d C_m's where
// not given.
glm::dvec3 gouraudOrnament(const Mesh& mesh, const SceneState& state, const RayHit& hit, glm::dvec3 materialColor,
                           const std::optional<MapSamples>& maps);

}  // namespace lightlab::core
