#include "io/Jpeg.h"

#include "core/SceneState.h"
#include "core/Text.h"
#include "core/Translate.h"
#include "io/InputFile.h"
#include "io/Png.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <unistd.h>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC  // its functions this file's own: another stb_image (the tests') links beside it
#define STBI_ONLY_JPEG
#define STBI_NO_STDIO
#define STBI_FAILURE_USERMSG
#include <stb/stb_image.h>

namespace lightlab::io {

namespace {

constexpr std::size_t MAX_PICTURE_BYTES = std::size_t(1) << 30;

bool isJpeg(const std::string& bytes) { return bytes.size() >= 3 && bytes.compare(0, 3, "\xff\xd8\xff") == 0; }

core::Image decodeJpeg(const std::string& bytes, const std::string& name) {
    if (!isJpeg(bytes)) throw std::runtime_error(core::fill(core::tr("cannot read %s: it is not a JPEG file"), {name}));
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int length = int(std::min<std::size_t>(bytes.size(), std::size_t(INT32_MAX)));
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(data, length, &width, &height, &channels))
        throw std::runtime_error(core::fill(core::tr("cannot read %s as a JPEG: %s"), {name, stbi_failure_reason()}));
    if (width > core::MAX_SIZE || height > core::MAX_SIZE)
        throw std::runtime_error(core::fill(core::tr("cannot read %s: it is %s x %s pixels, larger than %s a side"),
                                            {name, std::to_string(width), std::to_string(height),
                                             std::to_string(core::MAX_SIZE)}));
    const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(stbi_load_from_memory(data, length, &width, &height, &channels, 4),
                                                           stbi_image_free);
    if (!pixels) throw std::runtime_error(core::fill(core::tr("cannot read %s as a JPEG: %s"), {name, stbi_failure_reason()}));
    core::Image image(width, height);
    std::memcpy(image.pixels.data(), pixels.get(), image.pixels.size());
    return image;
}

}  // namespace

core::Image readJpeg(const std::filesystem::path& path) {
    return decodeJpeg(readSmallFile(path.string(), MAX_PICTURE_BYTES, core::tr("a picture")), core::quoted(path.string()));
}

core::Image readPicture(const std::filesystem::path& path, bool* lossy) {
    std::string first(8, '\0');
    {
        const int fd = openRegularFile(path.string(), MAX_PICTURE_BYTES, core::tr("a picture"));
        const ssize_t n = ::read(fd, first.data(), first.size());
        ::close(fd);
        first.resize(n > 0 ? std::size_t(n) : 0);
    }
    if (lossy) *lossy = isJpeg(first);
    if (isJpeg(first)) return readJpeg(path);
    if (first != "\x89PNG\r\n\x1a\n")
        throw std::runtime_error(
            core::fill(core::tr("cannot read %s: it is neither a PNG nor a JPEG file"), {core::quoted(path.string())}));
    return readPng(path);
}

}  // namespace lightlab::io
