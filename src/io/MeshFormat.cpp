#include "io/MeshFormat.h"

#include <cctype>
#include <stdexcept>
#include <string>

namespace lightlab::io {

std::optional<MeshFormat> meshFormatFromPath(const std::filesystem::path& path) {
    // The file name from its last dot on, so that a bare ".OBJ" counts as well (std::filesystem
    // would call that a stem with no extension).
    const std::string name = path.filename().string();
    const std::size_t dot = name.rfind('.');
    if (dot == std::string::npos) return std::nullopt;
    std::string extension = name.substr(dot);
    for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
    for (MeshFormat format : {MeshFormat::Obj, MeshFormat::Ply, MeshFormat::Stl, MeshFormat::Glb})
        if (extension == meshFormatExtension(format)) return format;
    return std::nullopt;
}

std::string_view meshFormatExtension(MeshFormat format) {
    switch (format) {
        case MeshFormat::Obj: return ".obj";
        case MeshFormat::Ply: return ".ply";
        case MeshFormat::Stl: return ".stl";
        case MeshFormat::Glb: return ".glb";
    }
    throw std::invalid_argument("unknown mesh format " + std::to_string(int(format)));
}

}  // namespace lightlab::io
