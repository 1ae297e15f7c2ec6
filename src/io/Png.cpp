#include "io/Png.h"

#include "core/SceneState.h"
#include "core/Text.h"
#include "io/AtomicFile.h"
#include "io/InputFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <png.h>
#include <stdexcept>
#include <unistd.h>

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

namespace {

// A screenshot of the largest size read, 16 bits a channel with alpha and no compression at all,
// fits in this; anything larger is no picture lightlab reads.
constexpr std::size_t MAX_PNG_BYTES = std::size_t(1) << 30;

// What decoding one file holds: outside the function that calls setjmp, so that nothing it
// changes is a local that libpng's longjmp leaves indeterminate.
struct Decoding {
    png_structp png = nullptr;
    png_infop info = nullptr;
    std::FILE* file = nullptr;
    core::Image image;
    std::vector<png_bytep> rows;
    char message[256] = {};
    ~Decoding() {
        png_destroy_read_struct(&png, &info, nullptr);
        if (file) std::fclose(file);
    }
};

// Decodes d.file into d.image; false with d.message on failure.
bool decode(Decoding& d) {
    d.png = png_create_read_struct(
        PNG_LIBPNG_VER_STRING, &d,
        [](png_structp p, png_const_charp text) {
            auto* self = static_cast<Decoding*>(png_get_error_ptr(p));
            if (!self->message[0]) std::snprintf(self->message, sizeof self->message, "%s", text);
            png_longjmp(p, 1);
        },
        [](png_structp, png_const_charp) {});
    d.info = d.png ? png_create_info_struct(d.png) : nullptr;
    if (!d.info) {
        std::snprintf(d.message, sizeof d.message, "libpng could not start");
        return false;
    }
    if (setjmp(png_jmpbuf(d.png))) return false;
    png_init_io(d.png, d.file);
    png_set_sig_bytes(d.png, 8);
    png_read_info(d.png, d.info);
    const png_uint_32 width = png_get_image_width(d.png, d.info), height = png_get_image_height(d.png, d.info);
    if (width > png_uint_32(core::MAX_SIZE) || height > png_uint_32(core::MAX_SIZE) || width == 0 || height == 0) {
        std::snprintf(d.message, sizeof d.message, "it is %u x %u pixels: at most %d a side are read", unsigned(width),
                      unsigned(height), core::MAX_SIZE);
        return false;
    }
    // As a viewer shows it, in 8-bit sRGB: palette, grey and fewer bits expanded, transparency as
    // alpha (opaque where there is none), 16 bits rounded to 8. The file's gamma is its gAMA
    // chunk, sRGB for an sRGB chunk, and sRGB where it says nothing (the screenshots of every
    // program, 16-bit ones included: libpng's simplified reader takes those as linear).
    png_set_expand(d.png);
    png_set_gray_to_rgb(d.png);
    png_set_add_alpha(d.png, 0xFF, PNG_FILLER_AFTER);
    png_set_gamma(d.png, PNG_DEFAULT_sRGB, PNG_DEFAULT_sRGB);
    png_set_scale_16(d.png);
    png_set_interlace_handling(d.png);
    png_read_update_info(d.png, d.info);
    if (png_get_rowbytes(d.png, d.info) != std::size_t(width) * 4) png_error(d.png, "unexpected row size");
    d.image = core::Image(int(width), int(height));
    d.rows.resize(height);
    for (png_uint_32 y = 0; y < height; ++y) d.rows[y] = d.image.pixels.data() + std::size_t(y) * width * 4;
    png_read_image(d.png, d.rows.data());
    png_read_end(d.png, nullptr);
    return true;
}

}  // namespace

core::Image readPng(const std::filesystem::path& path) {
    const std::string name = core::quoted(path.string());
    Decoding d;
    const int fd = openRegularFile(path.string(), MAX_PNG_BYTES, "a picture");
    d.file = fdopen(fd, "rb");
    if (!d.file) {
        ::close(fd);
        throw std::runtime_error("cannot read " + name + ": " + std::strerror(errno));
    }
    png_byte signature[8] = {};
    if (std::fread(signature, 1, 8, d.file) != 8 || png_sig_cmp(signature, 0, 8) != 0)
        throw std::runtime_error("cannot read " + name + ": it is not a PNG file");
    if (!decode(d)) {
        if (std::string_view(d.message).starts_with("it is ")) throw std::runtime_error(name + std::string(d.message).substr(2));
        throw std::runtime_error("cannot read " + name + " as a PNG: " + d.message);
    }
    return std::move(d.image);
}

}  // namespace lightlab::io
