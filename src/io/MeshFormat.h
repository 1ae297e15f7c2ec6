#pragma once
// The mesh file formats `lightlab export` writes, named by the output's file name.
#include <filesystem>
#include <optional>
#include <string_view>

namespace lightlab::io {

enum class MeshFormat { Obj, Ply, Stl, Glb };

// The format named by the file name's ending from its last dot (case-insensitive: "egg.GLB", and
// a bare ".obj" too), or nothing ("egg.fbx", "egg").
std::optional<MeshFormat> meshFormatFromPath(const std::filesystem::path& path);
std::string_view meshFormatExtension(MeshFormat format);  // ".obj", ".ply", ".stl", ".glb"

}  // namespace lightlab::io
