#include "io/MeshFormat.h"

#include "core/Text.h"
#include "core/Translate.h"

#include <stdexcept>
#include <string>

namespace lightlab::io {

std::optional<MeshFormat> meshFormatFromPath(const std::filesystem::path& path) {
    const std::string extension = core::lowerExtension(path.filename().string());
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
    throw std::invalid_argument(core::fill(core::tr("unknown mesh format %s"), {std::to_string(int(format))}));
}

}  // namespace lightlab::io
