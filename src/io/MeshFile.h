#pragma once
// Mesh files for other programs, the format chosen by the file's extension:
//   .obj  Wavefront OBJ, text: "v x y z r g b" positions with vertex colours (the extension
//         MeshLab, Blender and assimp read),
//         "vt" surface coordinates, "vn" unit normals, 1-based "f a/a/a b/b/b c/c/c" triangles;
//         every number in the shortest form that reads back as the same float
//   .ply  PLY 1.0, binary little endian: per vertex float x y z, float nx ny nz, uchar red green
//         blue (round(c * 255)); per face "list uchar uint vertex_indices"
//   .stl  binary STL: an 80-byte header, a uint32 facet count, then per triangle its unit facet
//         normal (from its corners as written), its three corners and a zero uint16; unindexed,
//         but watertight as the mesh is (shared corners are bit-identical)
//   .glb  glTF 2.0 binary: one scene, node, mesh and triangle primitive; POSITION (with exact
//         min and max), NORMAL and COLOR_0 (VEC3 float) interleaved in one 36-byte-stride view,
//         uint32 indices in another; an unlit-looking material (white, metallic 0, roughness 1)
//         so that the vertex colours show. With a texture (MeshFileOptions::texture): POSITION,
//         NORMAL and TEXCOORD_0 (the surface coordinates) in a 32-byte stride, the PNG in a third
//         view, and the material's baseColorTexture.
// With a material (MeshFileOptions::material, MATERIALS.md's colours): .obj names "NAME.mtl"
// (mtllib, usemtl) and writes it beside, with Ka, Kd, Ks, Ns, Ke and illum 2; .glb's material has
// the diffuse colour as its baseColorFactor (and then white vertex colours), k_e as its
// emissiveFactor and k_s as KHR_materials_specular's specularColorFactor, k_a and alpha in its
// extras. PLY and STL have no material (PLY keeps the vertex colours).
// Positions are object space (the solids' axis is X; glTF's +Y up is not imposed) times
// `scale` in every format, for example 10 to print an egg 2.6 units long as 26 mm. Triangles
// stay counter-clockwise seen from outside, normals stay unit length.
// Every write is atomic (io/AtomicFile.h) and streams the mesh through a 64 KiB chunk, never
// copying it whole.
#include "core/Image.h"
#include "core/Mesh.h"
#include "core/Texture.h"

#include "io/MeshFormat.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace lightlab::io {

// MATERIALS.md's colours as a mesh file's material.
struct MeshMaterial {
    std::string name = "lightlab";  // the OBJ's newmtl, the glTF material's name
    glm::vec3 ambient{0.0f}, diffuse{1.0f}, specular{0.0f}, emission{0.0f};  // k_a, k_d, k_s, k_e
    float shininess = 32.0f;  // alpha: OBJ's Ns
    // MATERIALS.md's maps (null: none). An .obj writes each as a PNG beside it ("egg-diffuse.png",
    // map_Kd, map_Ks, map_Ke) and its "vt" as the maps' coordinates (u * repeat_u, 1 - v *
    // repeat_v: OBJ's v points up); a .glb takes the diffuse map as its base colour texture
    // (MeshFileOptions::texture), TEXCOORD_0 times the repeats, its sampler wrapping as `wrap`.
    const core::Image *diffuseMap = nullptr, *specularMap = nullptr, *emissionMap = nullptr;
    glm::vec2 repeat{1.0f};
    core::TextureWrap wrap = core::TextureWrap::Repeat;
    bool hasMaps() const { return diffuseMap || specularMap || emissionMap; }
};

// The PNG an .obj's map is written to: "egg.obj", "diffuse" -> "egg-diffuse.png".
std::filesystem::path mapImagePath(const std::filesystem::path& obj, std::string_view map);

// The .mtl file an .obj names beside it: "egg.obj" -> "egg.mtl".
std::filesystem::path materialLibraryPath(const std::filesystem::path& obj);

struct MeshFileOptions {
    double scale = 1.0;  // positions are multiplied by it (all formats); finite and > 0
    // .glb only: a base-colour texture (the pisanka's ornament, core::bakeOrnamentTexture), mapped
    // by TEXCOORD_0 = the surface coordinates (t around, s along) and embedded as PNG; the vertices
    // then carry TEXCOORD_0 instead of COLOR_0. Other formats keep their vertex colours.
    const core::Image* texture = nullptr;
    const MeshMaterial* material = nullptr;  // .obj and .glb
};

// Throws std::runtime_error naming the file when it cannot be written (and leaves no file
// behind), std::invalid_argument for a mesh that is not made of whole triangles with indices
// below its vertex count, for a scale that is not finite and > 0, for a .glb of no triangles
// (glTF accessors are never empty) and for a mesh past a format's 32-bit limit (STL's facet
// count, GLB's file length).
void writeMesh(const std::filesystem::path& path, const core::Mesh& mesh, MeshFormat format,
               const MeshFileOptions& options = {});

}  // namespace lightlab::io
