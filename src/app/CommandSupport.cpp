#include "app/CommandSupport.h"

#include "core/Revolution.h"
#include "core/Text.h"
#include "core/Translate.h"
#include "io/AtomicFile.h"

#include <cstdio>
#include <filesystem>

namespace lightlab::app {

std::string absolute(const std::string& path) {
    return core::escaped(std::filesystem::absolute(path).lexically_normal().string(), core::MESSAGE_LIMIT / 2);
}

std::string megabytes(std::size_t bytes) { return std::to_string((bytes + (1 << 20) - 1) >> 20) + " MiB"; }

std::size_t meshBytes(const core::SceneState& s) {
    if (s.effectiveObject() == core::ObjectKind::Cube) return 0;
    const std::size_t stacks = std::size_t(s.effectiveStacks()), slices = std::size_t(s.effectiveSlices());
    return (stacks + 1) * (slices + 1) * sizeof(core::Vertex) + core::revolutionTriangleCount(int(stacks), int(slices)) * 12;
}

std::string meshAdvice(const core::SceneState& s) {
    return core::fill(core::tr("try smaller --stacks and --slices (now %s and %s)"),
                      {std::to_string(s.effectiveStacks()), std::to_string(s.effectiveSlices())});
}

std::string pictureAdvice(const core::SceneState& s) {
    return core::fill(core::tr("try a smaller --width and --height (now %s x %s)"),
                      {std::to_string(s.width), std::to_string(s.height)});
}

std::string nextNumberedPath(const std::string& dir, const std::string& given, const std::string& kind,
                             const std::string& extension) {
    const std::filesystem::path first = given;
    if (!given.empty() && !std::filesystem::exists(first)) return given;
    for (int n = given.empty() ? 1 : 2;; ++n) {
        char number[16];
        std::snprintf(number, sizeof number, "%03d", n);
        const std::filesystem::path p =
            given.empty() ? std::filesystem::path(dir) / ("lightlab-" + kind + "-" + std::string(number) + extension)
                          : first.parent_path() / (first.stem().string() + "-" + number + first.extension().string());
        if (!std::filesystem::exists(p)) return p.string();
    }
}

void writeTextFile(const std::string& path, const std::string& text) {
    io::writeFileAtomically(path, [&](std::FILE* file) {
        if (std::fputs(text.c_str(), file) < 0) throw std::runtime_error(core::fill(core::tr("cannot write %s"), {absolute(path)}));
    });
}

}  // namespace lightlab::app
