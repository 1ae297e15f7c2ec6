#include "io/Png.h"

#include "core/SceneState.h"
#include "core/Text.h"
#include "core/Translate.h"
#include "io/AtomicFile.h"
#include "io/InputFile.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <png.h>
#include <stdexcept>
#include <unistd.h>

namespace lightlab::io {

std::vector<std::uint8_t> encodePng(const core::Image& image, bool alpha, double dpi) {
    std::vector<std::uint8_t> bytes;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        throw std::runtime_error(core::tr("libpng could not start"));
    }
    const std::size_t channels = alpha ? 4 : 3;
    std::vector<png_byte> row(std::size_t(image.width) * channels);
    // libpng reports errors by longjmp; nothing with a destructor is created after this point.
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        throw std::runtime_error(core::fill(core::tr("libpng failed to encode a %s x %s PNG"),
                                            {std::to_string(image.width), std::to_string(image.height)}));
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
    if (dpi > 0.0) {
        const auto perMetre = png_uint_32(std::lround(dpi / 0.0254));
        png_set_pHYs(png, info, perMetre, perMetre, PNG_RESOLUTION_METER);
    }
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

void writePng(const std::filesystem::path& path, const core::Image& image, bool alpha, double dpi) {
    std::vector<std::uint8_t> bytes;
    try {
        bytes = encodePng(image, alpha, dpi);
    } catch (const std::exception& e) {
        throw std::runtime_error(core::fill(core::tr("cannot write %s: %s"), {core::quoted(path.string()), e.what()}));
    }
    writeFileAtomically(path, [&](std::FILE* file) {
        if (std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size()) {
            const std::string why = writeFailureReason(errno ? errno : EIO, path);
            throw std::runtime_error(core::fill(core::tr("cannot write %s: %s"), {core::quoted(path.string()), why}));
        }
    });
}

namespace {

// A screenshot of the largest size read, 16 bits a channel with alpha and no compression at all,
// fits in this; anything larger is no picture lightlab reads.
constexpr std::size_t MAX_PNG_BYTES = std::size_t(1) << 30;

// What decoding one file holds: outside the function that calls setjmp, so that nothing it
// changes is a local that libpng's longjmp leaves indeterminate, and no destructor is skipped.
struct Decoding {
    png_structp png = nullptr;
    png_infop info = nullptr;
    std::FILE* file = nullptr;
    core::Image image;
    std::vector<png_byte> row;          // a 16-bit row
    std::vector<std::uint8_t> table;    // a 16-bit value to its 8-bit sRGB value
    char message[256] = {};             // libpng's words
    bool starting = false;              // libpng could not start
    bool outsized = false;              // the size below is not read
    png_uint_32 width = 0, height = 0;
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
        d.starting = true;
        return false;
    }
    if (setjmp(png_jmpbuf(d.png))) return false;
    png_init_io(d.png, d.file);
    png_set_sig_bytes(d.png, 8);
    png_read_info(d.png, d.info);
    const png_uint_32 width = png_get_image_width(d.png, d.info), height = png_get_image_height(d.png, d.info);
    if (width > png_uint_32(core::MAX_SIZE) || height > png_uint_32(core::MAX_SIZE) || width == 0 || height == 0) {
        d.outsized = true, d.width = width, d.height = height;
        return false;
    }
    // As a viewer shows it, in 8-bit sRGB: palette, grey and fewer bits expanded, transparency as
    // alpha (opaque where there is none). The file's gamma is its gAMA chunk where it has one and
    // no sRGB chunk; else sRGB (every program's screenshots, 16-bit ones included: libpng's
    // simplified reader takes those as linear). Values of another gamma, and 16-bit ones, go
    // through a table: decoded to linear light, encoded as sRGB, rounded to 8 bits.
    png_set_expand(d.png);
    png_set_gray_to_rgb(d.png);
    png_set_add_alpha(d.png, 0xFF, PNG_FILLER_AFTER);
    png_set_interlace_handling(d.png);
    double fileGamma = 1.0 / 2.2;
    if (!png_get_valid(d.png, d.info, PNG_INFO_sRGB)) png_get_gAMA(d.png, d.info, &fileGamma);
    const bool srgb = std::abs(fileGamma - 1.0 / 2.2) < 0.01;
    const bool wide = png_get_bit_depth(d.png, d.info) == 16 || !srgb;
    if (wide) png_set_expand_16(d.png);
    png_read_update_info(d.png, d.info);
    const std::size_t bytes = wide ? 8 : 4;
    if (png_get_rowbytes(d.png, d.info) != std::size_t(width) * bytes) png_error(d.png, "unexpected row size");
    d.image = core::Image(int(width), int(height));
    std::vector<png_byte>& row = d.row;
    std::vector<std::uint8_t>& table = d.table;
    if (wide) {
        row.resize(std::size_t(width) * bytes);
        table.resize(65536);
        for (std::size_t v = 0; v < table.size(); ++v) {
            const double c = std::pow(double(v) / 65535.0, srgb ? 1.0 : 1.0 / fileGamma);  // linear light
            const double e = srgb ? c : c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
            table[v] = std::uint8_t(std::lround(std::clamp(e, 0.0, 1.0) * 255.0));
        }
    }
    const int passes = png_set_interlace_handling(d.png);
    for (int pass = 0; pass < passes; ++pass)
        for (png_uint_32 y = 0; y < height; ++y) {
            std::uint8_t* out = d.image.pixels.data() + std::size_t(y) * width * 4;
            if (!wide) {
                png_read_row(d.png, out, nullptr);
                continue;
            }
            if (passes > 1)  // an interlaced file's later passes fill in the row read before
                for (png_uint_32 x = 0; x < width * 4; ++x) {
                    const std::uint16_t v = std::uint16_t(out[x] * 257);
                    row[x * 2] = png_byte(v >> 8), row[x * 2 + 1] = png_byte(v & 0xFF);
                }
            png_read_row(d.png, row.data(), nullptr);
            for (png_uint_32 x = 0; x < width * 4; ++x) {
                const unsigned v = unsigned(row[x * 2]) << 8 | row[x * 2 + 1];
                out[x] = x % 4 == 3 ? std::uint8_t((v * 255 + 32767) / 65535) : table[v];
            }
        }
    png_read_end(d.png, nullptr);
    return true;
}

}  // namespace

core::Image readPng(const std::filesystem::path& path) {
    const std::string name = core::quoted(path.string());
    Decoding d;
    const int fd = openRegularFile(path.string(), MAX_PNG_BYTES, core::tr("a picture"));
    d.file = fdopen(fd, "rb");
    if (!d.file) {
        const std::string why = std::strerror(errno);
        ::close(fd);
        throw std::runtime_error(core::fill(core::tr("cannot read %s: %s"), {name, why}));
    }
    png_byte signature[8] = {};
    if (std::fread(signature, 1, 8, d.file) != 8 || png_sig_cmp(signature, 0, 8) != 0)
        throw std::runtime_error(core::fill(core::tr("cannot read %s: it is not a PNG file"), {name}));
    if (!decode(d)) {
        if (d.outsized)
            throw std::runtime_error(core::fill(core::tr("%s is %s x %s pixels: at most %s a side are read"),
                                                {name, std::to_string(d.width), std::to_string(d.height),
                                                 std::to_string(core::MAX_SIZE)}));
        throw std::runtime_error(core::fill(core::tr("cannot read %s as a PNG: %s"),
                                            {name, d.starting ? core::tr("libpng could not start") : std::string(d.message)}));
    }
    return std::move(d.image);
}

}  // namespace lightlab::io
