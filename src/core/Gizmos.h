#pragma once
// Line meshes that show what the equations use: the vectors at a probed point, the lights, the
// normals. The window draws the probe's arrows and the lights over the picture (F12 and `render`
// leave them out); the normals are part of the picture where --show-normals asks for them.
#include "core/Mesh.h"
#include "core/RayCast.h"
#include "core/SceneState.h"

#include <string>
#include <vector>

namespace lightlab::core {

// The colours of the probe's arrows (each light's l is drawn in that light's colour).
inline constexpr glm::vec3 NORMAL_ARROW{1.0f, 1.0f, 0.0f};   // n: yellow
inline constexpr glm::vec3 VIEW_ARROW{0.0f, 1.0f, 1.0f};     // v: cyan
inline constexpr glm::vec3 MIRROR_ARROW{1.0f, 0.0f, 1.0f};   // r (Phong) or h (Blinn-Phong) of light 0: magenta
inline constexpr float ARROW_LENGTH = DEFAULT_VECTOR_LENGTH;
inline constexpr glm::vec3 NORMAL_LINE{1.0f, 0.35f, 0.1f};   // --show-normals: orange

// The surface point of a hit as the object stands now (the hit keeps its object-space point and
// normal, so a probe follows the surface as the object turns): world position and unit normal.
struct SurfacePoint {
    glm::vec3 position{0.0f}, normal{0.0f};
};
SurfacePoint surfacePoint(const SceneState& state, const RayHit& hit);

// The vectors of the equations at the hit's point, as the arrows draw them: n, l (l0, l1, ...
// where there are several lights), v, and r or h; each a unit direction from the point.
struct ProbeVector {
    std::string name;
    glm::vec3 from{0.0f}, direction{0.0f}, color{0.0f};
    float length = ARROW_LENGTH;  // the state's --vector-length
    glm::vec3 tip() const { return from + direction * length; }
};
// Within this angle of the line of sight (v itself, r on a face that mirrors the light towards
// the eye) an arrow is seen nearly end-on: its head is drawn as a ring about its tip facing the
// viewer, with a dot where it points towards the eye and a cross where it points away.
inline constexpr float END_ON_DEGREES = 25.0f;
std::vector<ProbeVector> probeVectors(const SceneState& state, const RayHit& hit);

// World-space arrows from the hit's point: n, l_i for each light (in its colour, grey where it
// is too dark to see), v, and r or h of light 0 (by the specular model), each --vector-length long
// with a head (seen end-on: a ring, see END_ON_DEGREES).
Mesh probeArrows(const SceneState& state, const RayHit& hit);

// Which lights lightGizmos draws: bit 0 directional, 1 point, 2 spot (LightKind's order).
constexpr unsigned ALL_LIGHT_GIZMOS = 7;
// World-space gizmos of the lights whose kind's bit is set: a directional light as an arrow
// travelling along L towards the origin, a point light as a small wire sphere at P, a spot light
// as its inner and outer cones from P along S; each in its light's colour.
Mesh lightGizmos(const SceneState& state, unsigned kinds = ALL_LIGHT_GIZMOS);

// Object-space lines from every vertex of a triangle mesh along its normal, `length` long
// (NORMAL_LINE): the normals the lighting uses, flat or smooth.
Mesh normalLines(const Mesh& mesh, float length);

// `from`'s vertices and indices added to `to` (both line meshes).
void append(Mesh& to, const Mesh& from);

}  // namespace lightlab::core
