#include "core/Texture.h"

#include "core/Translate.h"

#include <cmath>
#include <glm/common.hpp>
#include <string>
#include <algorithm>
#include <stdexcept>

namespace lightlab::core {
namespace {

TextureLoader& installedLoader() {
    static TextureLoader loader;
    return loader;
}


// The grid's labels: a 3 x 5 pixel font of the characters they use.
struct Glyph {
    char c;
    const char* rows[5];
};
constexpr Glyph GLYPHS[] = {
    {'0', {"###", "#.#", "#.#", "#.#", "###"}}, {'1', {".#.", "##.", ".#.", ".#.", "###"}},
    {'2', {"###", "..#", "###", "#..", "###"}}, {'3', {"###", "..#", "###", "..#", "###"}},
    {'4', {"#.#", "#.#", "###", "..#", "..#"}}, {'5', {"###", "#..", "###", "..#", "###"}},
    {'6', {"###", "#..", "###", "#.#", "###"}}, {'7', {"###", "..#", "..#", "..#", "..#"}},
    {'8', {"###", "#.#", "###", "#.#", "###"}}, {'9', {"###", "#.#", "###", "..#", "###"}},
    {'.', {"...", "...", "...", "...", ".#."}}, {'u', {"...", "#.#", "#.#", "#.#", "###"}},
    {'v', {"...", "#.#", "#.#", "#.#", ".#."}},
};

void put(Image& image, int x, int y, glm::vec3 c) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    std::uint8_t* p = &image.pixels[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 4];
    for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
    p[3] = 255;
}

void drawText(Image& image, int x, int y, std::string_view text, int scale, glm::vec3 colour) {
    for (char ch : text) {
        for (const Glyph& g : GLYPHS)
            if (g.c == ch)
                for (int r = 0; r < 5; ++r)
                    for (int col = 0; col < 3; ++col)
                        if (g.rows[r][col] == '#')
                            for (int dy = 0; dy < scale; ++dy)
                                for (int dx = 0; dx < scale; ++dx) put(image, x + col * scale + dx, y + r * scale + dy, colour);
        x += 4 * scale;
    }
}

// "0", ".125", ".5": an eighth as the grid writes it.
std::string eighth(int i) {
    static const char* const TEXT[] = {"0", ".125", ".25", ".375", ".5", ".625", ".75", ".875"};
    return TEXT[i];
}

Image gridTexture() {
    constexpr int SIZE = 512, CELLS = 8, CELL = SIZE / CELLS;
    Image image(SIZE, SIZE);
    for (int j = 0; j < CELLS; ++j)
        for (int i = 0; i < CELLS; ++i) {
            // A hue a column, lighter and darker rows in turn: every cell told from its neighbours.
            const float h = float(i) / CELLS * 6.0f;
            const glm::vec3 hue = glm::clamp(glm::vec3(std::abs(h - 3.0f) - 1.0f, 2.0f - std::abs(h - 2.0f),
                                                       2.0f - std::abs(h - 4.0f)),
                                             0.0f, 1.0f);
            const float value = j % 2 ? 0.72f : 0.95f;
            const glm::vec3 colour = value * (0.45f + 0.55f * hue);
            for (int y = 0; y < CELL; ++y)
                for (int x = 0; x < CELL; ++x) {
                    const bool line = x < 2 || y < 2;  // the cell's top and left edges: a line between cells
                    put(image, i * CELL + x, j * CELL + y, line ? glm::vec3(0.1f) : colour);
                }
            drawText(image, i * CELL + 5, j * CELL + 9, std::string("u").append(eighth(i)), 3, glm::vec3(0.05f));
            drawText(image, i * CELL + 5, j * CELL + 35, std::string("v").append(eighth(j)), 3, glm::vec3(0.05f));
        }
    return image;
}

Image checkerTexture() {
    constexpr int SIZE = 256, SQUARES = 8;
    Image image(SIZE, SIZE);
    for (int y = 0; y < SIZE; ++y)
        for (int x = 0; x < SIZE; ++x) {
            const bool white = ((x * SQUARES / SIZE) + (y * SQUARES / SIZE)) % 2 == 0;
            std::uint8_t* p = &image.pixels[(std::size_t(y) * SIZE + std::size_t(x)) * 4];
            p[0] = p[1] = p[2] = white ? 255 : 0;
            p[3] = 255;
        }
    return image;
}

}  // namespace

void setTextureLoader(TextureLoader loader) { installedLoader() = std::move(loader); }

std::shared_ptr<const Image> builtinTexture(std::string_view name) {
    static const std::shared_ptr<const Image> grid = std::make_shared<const Image>(gridTexture());
    static const std::shared_ptr<const Image> checker = std::make_shared<const Image>(checkerTexture());
    if (name == "grid") return grid;
    if (name == "checker") return checker;
    return nullptr;
}

std::shared_ptr<const Image> loadTexture(const std::string& source) {
    if (auto builtin = builtinTexture(source)) return builtin;
    if (!installedLoader()) throw std::runtime_error(tr("images are not read from files here"));
    return installedLoader()(source);
}

glm::dvec3 texelValue(const Image& image, int x, int y, double gamma) {
    const std::size_t i = (std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 4;
    glm::dvec3 c(image.pixels[i] / 255.0, image.pixels[i + 1] / 255.0, image.pixels[i + 2] / 255.0);
    if (gamma != 1.0) c = {std::pow(c.r, gamma), std::pow(c.g, gamma), std::pow(c.b, gamma)};
    return c;
}

int wrapTexel(int i, int size, TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::Repeat: return ((i % size) + size) % size;
        case TextureWrap::Clamp: return std::clamp(i, 0, size - 1);
        case TextureWrap::Mirror: {
            // (size - 1) - mirror(fmod(i, 2 size) - size), mirror(a) = a >= 0 ? a : -(1 + a)
            const int m = ((i % (2 * size)) + 2 * size) % (2 * size) - size;
            return (size - 1) - (m >= 0 ? m : -(1 + m));
        }
    }
    return 0;
}

TextureSample sampleTexture(const Image& image, glm::dvec2 uv, TextureFilter filter, TextureWrap wrap, double gamma) {
    TextureSample s;
    const glm::dvec2 size(image.width, image.height);
    if (filter == TextureFilter::Nearest) {
        const int i = int(std::floor(uv.x * size.x)), j = int(std::floor(uv.y * size.y));
        s.texel = {wrapTexel(i, image.width, wrap), wrapTexel(j, image.height, wrap)};
        s.value = texelValue(image, s.texel.x, s.texel.y, gamma);
        return s;
    }
    const glm::dvec2 p = uv * size - 0.5;
    const glm::dvec2 base = glm::floor(p);
    s.weight = p - base;
    const int i0 = int(base.x), j0 = int(base.y);
    const int x0 = wrapTexel(i0, image.width, wrap), x1 = wrapTexel(i0 + 1, image.width, wrap);
    const int y0 = wrapTexel(j0, image.height, wrap), y1 = wrapTexel(j0 + 1, image.height, wrap);
    s.texel = {x0, y0};
    const glm::dvec2 w = s.weight;
    s.value = (1 - w.x) * (1 - w.y) * texelValue(image, x0, y0, gamma) + w.x * (1 - w.y) * texelValue(image, x1, y0, gamma) +
              (1 - w.x) * w.y * texelValue(image, x0, y1, gamma) + w.x * w.y * texelValue(image, x1, y1, gamma);
    return s;
}

Image nextMipLevel(const Image& level) {
    if (level.width % 2 || level.height % 2)
        return shrunk(level, std::max(1, level.width / 2), std::max(1, level.height / 2));
    // Even sides (every level of a power of two): each texel the floor of its 2 x 2 block's mean,
    // what shrunk gives, without its per-texel arithmetic in double.
    Image out(level.width / 2, level.height / 2);
    const std::size_t row = std::size_t(level.width) * 4;
    for (int y = 0; y < out.height; ++y) {
        const std::uint8_t* a = &level.pixels[std::size_t(2 * y) * row];
        const std::uint8_t* b = a + row;
        std::uint8_t* o = &out.pixels[std::size_t(y) * std::size_t(out.width) * 4];
        for (int x = 0; x < out.width; ++x, a += 8, b += 8, o += 4)
            for (int c = 0; c < 4; ++c) o[c] = std::uint8_t((unsigned(a[c]) + a[c + 4] + b[c] + b[c + 4]) / 4);
    }
    return out;
}

glm::dvec3 footprintMean(const Image& image, glm::dvec2 uv, glm::dvec2 du, glm::dvec2 dv, TextureWrap wrap,
                         double gamma, int n) {
    glm::dvec3 sum(0.0);
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            const glm::dvec2 p = uv + (a + 0.5) / n * du + (b + 0.5) / n * dv;
            sum += sampleTexture(image, p, TextureFilter::Nearest, wrap, gamma).value;
        }
    return sum / double(n * n);
}

}  // namespace lightlab::core
