#pragma once
// MATERIALS.md's lighting maps on the CPU: which image each map is, how it is wrapped and filtered,
// and the reference's sampling of it (what a GL texture unit returns, for the tests and the probe).
//
//   (u, v) = (t, s) of the mesh's surface coordinates (core/Mesh.h), times the repeats, then
//   wrapped per texel index as GL 4.6's section 8.14.2 does it (repeat: i mod W; clamp: the edge
//   texels; mirror: mirrored repeat), and filtered: nearest (the texel whose square holds the
//   point), linear (bilinear between the four nearest texel centres). Mipmapped, a magnified
//   pixel is the linear sample (GL takes the magnification filter there); a minified one is the
//   mean over its footprint (footprintMean).
//
// Texel values are T / 255, linearised T^gamma where gamma != 1 (before filtering, as an sRGB
// texture decodes its texels).
#include "core/Image.h"

#include <array>
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace lightlab::core {

enum class TextureFilter { Nearest, Linear, Mipmap };
enum class TextureWrap { Repeat, Clamp, Mirror };
inline constexpr std::array<std::string_view, 3> TEXTURE_FILTER_NAMES = {"nearest", "linear", "mipmap"};
inline constexpr std::array<std::string_view, 3> TEXTURE_WRAP_NAMES = {"repeat", "clamp", "mirror"};
// The images that ship inside the program, named like files (--texture grid).
inline constexpr std::array<std::string_view, 2> BUILTIN_TEXTURES = {"grid", "checker"};

// One map: the image and where it came from ("grid", or the file as given).
struct TextureMap {
    std::string source;                  // empty: no map
    std::shared_ptr<const Image> image;  // RGBA8, rows top to bottom (the image's first row is v = 0)
    explicit operator bool() const { return image != nullptr; }
    bool operator==(const TextureMap& o) const { return source == o.source && image == o.image; }
};

// The three maps and their sampling, the same for each (MATERIALS.md).
struct Textures {
    TextureMap diffuse, specular, emission;  // D, S, E
    TextureFilter filter = TextureFilter::Mipmap;
    TextureWrap wrap = TextureWrap::Repeat;
    glm::vec2 repeat{1.0f};
    // What the texels are linearised by where not the picture's gamma: a mistake's (core/Mistake.h).
    std::optional<float> texelGamma;
    bool any() const { return diffuse || specular || emission; }
    bool operator==(const Textures&) const = default;
};

// A picture file's image, read by the program's io/ (installed at its start: core reads no
// files); throws std::runtime_error with a message that names the file and what is wrong.
using TextureLoader = std::function<std::shared_ptr<const Image>(const std::string& file)>;
void setTextureLoader(TextureLoader loader);
// The image of a map's source: a built-in image by its name (the same image every time), else the
// installed loader's for the file. Throws std::runtime_error (with no loader: for a file).
std::shared_ptr<const Image> loadTexture(const std::string& source);

// The built-in images, or null for another name:
//   grid     512 x 512, 8 x 8 cells, each a colour of its own, its top-left corner's (u, v)
//            written in it ("u.375" over "v.5"), dark lines between the cells
//   checker  256 x 256, 8 x 8 squares, black and white, the top-left square white
std::shared_ptr<const Image> builtinTexture(std::string_view name);
// Whether a map's source names a file (not a built-in image, not "none"): what a scene file finds
// beside itself and a link cannot carry.
inline bool isTextureFile(std::string_view source) { return source != "none" && !builtinTexture(source); }

// One texel's value in [0, 1], linearised where gamma != 1.
glm::dvec3 texelValue(const Image& image, int x, int y, double gamma);
// The texel a wrap gives for integer coordinate i of an axis of `size` texels.
int wrapTexel(int i, int size, TextureWrap wrap);

// A sample at (u, v) (already repeated), nearest or linear (Mipmap: linear, level 0).
struct TextureSample {
    glm::dvec3 value{0.0};
    glm::ivec2 texel{0};  // the nearest texel (nearest), or the top-left one of the four (linear)
    glm::dvec2 weight{0.0};  // linear: the weights of the right and the lower texels
};
TextureSample sampleTexture(const Image& image, glm::dvec2 uv, TextureFilter filter, TextureWrap wrap, double gamma);

// The next level of a mipmap chain: half the size (at least 1), each texel the mean of the 2 x 2
// (at an odd edge 2 x 1, 1 x 2) texels it covers (core::shrunk's box filter).
Image nextMipLevel(const Image& level);

// The mean of the image (wrapped, linearised) over the parallelogram of texture coordinates with
// corner `uv` and edges `du`, `dv` (a pixel's footprint), by n x n nearest samples.
glm::dvec3 footprintMean(const Image& image, glm::dvec2 uv, glm::dvec2 du, glm::dvec2 dv, TextureWrap wrap,
                         double gamma, int n = 32);

}  // namespace lightlab::core
