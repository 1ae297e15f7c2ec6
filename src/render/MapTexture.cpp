#include "render/MapTexture.h"

#include "core/Translate.h"

#include <cmath>
#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace lightlab::render {
namespace {

// IEEE half from float, rounded to nearest (the values are in [0, 1]: no infinities or NaN).
std::uint16_t half(float f) {
    std::uint32_t x;
    std::memcpy(&x, &f, 4);
    const std::uint32_t sign = (x >> 16) & 0x8000u;
    const int exponent = int((x >> 23) & 0xff) - 127 + 15;
    std::uint32_t mantissa = x & 0x7fffffu;
    if (exponent <= 0) {  // subnormal or zero
        if (exponent < -10) return std::uint16_t(sign);
        mantissa |= 0x800000u;
        const int shift = 14 - exponent;
        std::uint32_t h = mantissa >> shift;
        if ((mantissa >> (shift - 1)) & 1u) ++h;
        return std::uint16_t(sign | h);
    }
    std::uint32_t h = sign | std::uint32_t(exponent) << 10 | mantissa >> 13;
    if (mantissa & 0x1000u) ++h;  // round half up (carries into the exponent correctly)
    return std::uint16_t(h);
}

GLint wrapMode(core::TextureWrap wrap) {
    switch (wrap) {
        case core::TextureWrap::Repeat: return GL_REPEAT;
        case core::TextureWrap::Clamp: return GL_CLAMP_TO_EDGE;
        case core::TextureWrap::Mirror: return GL_MIRRORED_REPEAT;
    }
    return GL_REPEAT;
}

// A linearised level: RGBA floats, rows top to bottom.
struct FloatLevel {
    int width = 0, height = 0;
    std::vector<float> texels;
};

FloatLevel linearised(const core::Image& image, float gamma) {
    float table[256];
    for (int i = 0; i < 256; ++i) table[i] = float(std::pow(i / 255.0, double(gamma)));
    FloatLevel level{image.width, image.height, std::vector<float>(image.pixels.size())};
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        level.texels[i] = i % 4 == 3 ? image.pixels[i] / 255.0f : table[image.pixels[i]];
    return level;
}

// core::nextMipLevel's box filter on linear values (a chain made after linearising, as an sRGB
// texture's is).
FloatLevel nextLevel(const FloatLevel& in) {
    FloatLevel out{std::max(1, in.width / 2), std::max(1, in.height / 2), {}};
    out.texels.resize(std::size_t(out.width) * std::size_t(out.height) * 4);
    if (in.width % 2 == 0 && in.height % 2 == 0) {  // each texel its 2 x 2 block's mean
        const std::size_t row = std::size_t(in.width) * 4;
        for (int y = 0; y < out.height; ++y) {
            const float* a = &in.texels[std::size_t(2 * y) * row];
            const float* b = a + row;
            float* o = &out.texels[std::size_t(y) * std::size_t(out.width) * 4];
            for (int x = 0; x < out.width; ++x, a += 8, b += 8, o += 4)
                for (int c = 0; c < 4; ++c) o[c] = 0.25f * (a[c] + a[c + 4] + b[c] + b[c + 4]);
        }
        return out;
    }
    const double kx = double(in.width) / out.width, ky = double(in.height) / out.height;
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            const int x0 = int(x * kx), x1 = std::min(in.width, std::max(x0 + 1, int((x + 1) * kx)));
            const int y0 = int(y * ky), y1 = std::min(in.height, std::max(y0 + 1, int((y + 1) * ky)));
            float sum[4] = {};
            for (int sy = y0; sy < y1; ++sy)
                for (int sx = x0; sx < x1; ++sx)
                    for (std::size_t c = 0; c < 4; ++c)
                        sum[c] += in.texels[(std::size_t(sy) * std::size_t(in.width) + std::size_t(sx)) * 4 + c];
            const float n = float((x1 - x0) * (y1 - y0));
            for (std::size_t c = 0; c < 4; ++c)
                out.texels[(std::size_t(y) * std::size_t(out.width) + std::size_t(x)) * 4 + c] = sum[c] / n;
        }
    return out;
}

void uploadHalves(int level, const FloatLevel& in) {
    std::vector<std::uint16_t> halves(in.texels.size());
    for (std::size_t i = 0; i < in.texels.size(); ++i) halves[i] = half(in.texels[i]);
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA16F, in.width, in.height, 0, GL_RGBA, GL_HALF_FLOAT, halves.data());
}

// The image and, mipmapped, its chain: 8-bit as they are where gamma is 1, else linearised
// into half floats.
void uploadLevels(const core::Image& image, float gamma, bool mipmapped) {
    if (gamma == 1.0f) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     image.pixels.data());
        core::Image level = image;
        for (int i = 1; mipmapped && (level.width > 1 || level.height > 1); ++i) {
            level = core::nextMipLevel(level);
            glTexImage2D(GL_TEXTURE_2D, i, GL_RGBA8, level.width, level.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                         level.pixels.data());
        }
        return;
    }
    FloatLevel level = linearised(image, gamma);
    uploadHalves(0, level);
    for (int i = 1; mipmapped && (level.width > 1 || level.height > 1); ++i) {
        level = nextLevel(level);
        uploadHalves(i, level);
    }
}

}  // namespace

void MapTexture::prepare(const core::TextureMap& map, core::TextureFilter filter, core::TextureWrap wrap, float gamma) {
    const bool mipmapped = filter == core::TextureFilter::Mipmap;
    glBindTexture(GL_TEXTURE_2D, mTexture.id());
    if (map.image != mImage || gamma != mGamma || (mipmapped && !mMipmapped)) {
        const core::Image& image = *map.image;
        GLint largest = 0;
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &largest);
        if (image.width > largest || image.height > largest)
            throw std::runtime_error(core::fill(core::tr("the image %s x %s is larger than this driver's textures (%s a side)"),
                                                {std::to_string(image.width), std::to_string(image.height),
                                                 std::to_string(largest)}));
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        uploadLevels(image, gamma, mipmapped);
        mImage = map.image;
        mGamma = gamma;
        mMipmapped = mipmapped;
        mParameters = false;
    }
    if (!mParameters || filter != mFilter || wrap != mWrap) {
        const GLint min = filter == core::TextureFilter::Nearest  ? GL_NEAREST
                          : filter == core::TextureFilter::Linear ? GL_LINEAR
                                                                  : GL_LINEAR_MIPMAP_LINEAR;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter == core::TextureFilter::Nearest ? GL_NEAREST : GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrapMode(wrap));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrapMode(wrap));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, mMipmapped && filter == core::TextureFilter::Mipmap ? 1000 : 0);
        mFilter = filter;
        mWrap = wrap;
        mParameters = true;
    }
    glBindTexture(GL_TEXTURE_2D, 0);
}

void MapTexture::bind(int unit) const {
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_2D, mTexture.id());
    glActiveTexture(GL_TEXTURE0);
}

}  // namespace lightlab::render
