#include "io/Png.h"

#include "core/SceneState.h"
#include "core/Text.h"
#include "io/AtomicFile.h"

#include <cerrno>
#include <png.h>
#include <stdexcept>

namespace lightlab::io {

std::vector<std::uint8_t> encodePng(const core::Image& image, bool alpha) {
    std::vector<std::uint8_t> bytes;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        throw std::runtime_error("libpng could not start");
    }
    const std::size_t channels = alpha ? 4 : 3;
    std::vector<png_byte> row(std::size_t(image.width) * channels);
    // libpng reports errors by longjmp; nothing with a destructor is created after this point.
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        throw std::runtime_error("libpng failed to encode a " + std::to_string(image.width) + " x " +
                                 std::to_string(image.height) + " PNG");
    }
    png_set_write_fn(
        png, &bytes,
        [](png_structp p, png_bytep data, png_size_t size) {
            auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(p));
            out->insert(out->end(), data, data + size);
        },
        nullptr);
    png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y) {
        const std::uint8_t* src = image.pixels.data() + std::size_t(y) * std::size_t(image.width) * 4;
        for (int x = 0; x < image.width; ++x)
            for (std::size_t c = 0; c < channels; ++c) row[std::size_t(x) * channels + c] = src[std::size_t(x) * 4 + c];
        png_write_row(png, row.data());
    }
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return bytes;
}

void writePng(const std::filesystem::path& path, const core::Image& image, bool alpha) {
    std::vector<std::uint8_t> bytes;
    try {
        bytes = encodePng(image, alpha);
    } catch (const std::exception& e) {
        throw std::runtime_error("cannot write " + core::quoted(path.string()) + ": " + e.what());
    }
    writeFileAtomically(path, [&](std::FILE* file) {
        if (std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size())
            throw std::runtime_error("cannot write " + core::quoted(path.string()) + ": " +
                                     writeFailureReason(errno ? errno : EIO, path));
    });
}

core::Image readPng(const std::filesystem::path& path) {
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    const std::string name = core::quoted(path.string());
    if (!png_image_begin_read_from_file(&png, path.string().c_str()))
        throw std::runtime_error("cannot read " + name + " as a PNG: " + png.message);
    if (png.width > png_uint_32(core::MAX_SIZE) || png.height > png_uint_32(core::MAX_SIZE) || png.width == 0 || png.height == 0) {
        png_image_free(&png);
        throw std::runtime_error(name + " is " + std::to_string(png.width) + " x " + std::to_string(png.height) +
                                 " pixels: at most " + std::to_string(core::MAX_SIZE) + " a side are read");
    }
    png.format = PNG_FORMAT_RGBA;
    core::Image image(int(png.width), int(png.height));
    if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr))
        throw std::runtime_error("cannot read " + name + " as a PNG: " + png.message);
    return image;
}

}  // namespace lightlab::io
