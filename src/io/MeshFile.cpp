#include "io/MeshFile.h"

#include "core/Lighting.h"
#include "core/Text.h"
#include "core/Translate.h"
#include "io/AtomicFile.h"
#include "io/Png.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace lightlab::io {

// PLY, STL and GLB are little endian; the binary writers copy the host's floats and integers
// as they are.
static_assert(std::endian::native == std::endian::little, "the binary mesh writers assume a little-endian host");

namespace {

// Collects small writes into one fixed-size chunk and hands each full chunk to fwrite, so that a
// file of any size costs CHUNK_BYTES of memory and no per-value call into stdio.
class ChunkWriter {
public:
    static constexpr std::size_t CHUNK_BYTES = 1 << 16;

    ChunkWriter(std::FILE* file, const std::filesystem::path& path) : mFile(file), mPath(path), mChunk(CHUNK_BYTES) {}

    void bytes(const void* data, std::size_t size) {
        if (size == 0) return;  // and memcpy must not see a null pointer, even for no bytes
        if (size > CHUNK_BYTES - mUsed) flush();
        if (size > CHUNK_BYTES) {
            put(data, size);
            return;
        }
        std::memcpy(mChunk.data() + mUsed, data, size);
        mUsed += size;
    }

    template <typename T>
    void value(T v) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes(&v, sizeof v);
    }

    void text(std::string_view s) { bytes(s.data(), s.size()); }

    // Shortest text that reads back as exactly this float (std::to_chars' round-trip guarantee).
    void number(float v) { append([v](char* first, char* last) { return std::to_chars(first, last, v); }); }
    void number(std::uint64_t v) { append([v](char* first, char* last) { return std::to_chars(first, last, v); }); }

    // Writes out what is left; call once at the end (a destructor could not report a failure).
    void flush() {
        put(mChunk.data(), mUsed);
        mUsed = 0;
    }

private:
    // Room for any float or 64-bit integer std::to_chars writes (at most 15 and 20 characters).
    static constexpr std::size_t MAX_NUMBER_CHARS = 32;

    template <typename Convert>
    void append(Convert convert) {
        if (CHUNK_BYTES - mUsed < MAX_NUMBER_CHARS) flush();
        char* first = mChunk.data() + mUsed;
        mUsed = std::size_t(convert(first, first + MAX_NUMBER_CHARS).ptr - mChunk.data());
    }

    void put(const void* data, std::size_t size) {
        // Stop at the first short write rather than pushing the rest of a large mesh at a full disk.
        if (size > 0 && std::fwrite(data, 1, size, mFile) != size) {
            const std::string why = writeFailureReason(errno ? errno : EIO, mPath);
            throw std::runtime_error(core::fill(core::tr("cannot write %s: %s"), {core::quoted(mPath.string()), why}));
        }
    }

    std::FILE* mFile;
    const std::filesystem::path& mPath;
    std::vector<char> mChunk;
    std::size_t mUsed = 0;
};

// Every format stores triangles only, and the binary ones would otherwise read past the vertices.
void checkTriangles(const core::Mesh& mesh, MeshFormat format) {
    const std::string_view extension = meshFormatExtension(format);
    if (mesh.primitive != core::Primitive::Triangles)
        throw std::invalid_argument(core::fill(core::tr("%s export takes a triangle mesh, got lines"), {extension}));
    if (mesh.indices.size() % 3 != 0)
        throw std::invalid_argument(core::fill(core::tr("%s export takes whole triangles, got %s indices"),
                                               {extension, std::to_string(mesh.indices.size())}));
    for (std::size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= mesh.vertices.size())
            throw std::invalid_argument(core::fill(core::tr("%s export: index %s is %s, past the %s vertices"),
                                                   {extension, std::to_string(i), std::to_string(mesh.indices[i]),
                                                    std::to_string(mesh.vertices.size())}));
}

// The position as every format writes it: scaled in double, rounded once to float.
glm::vec3 scaledPosition(const core::Vertex& v, double scale) { return glm::vec3(glm::dvec3(v.position) * scale); }

void writeObjBody(ChunkWriter& out, const core::Mesh& mesh, double scale, const std::filesystem::path& path,
                  const MeshMaterial* material) {
    out.text("# lightlab mesh: ");
    out.number(std::uint64_t(mesh.vertices.size()));
    out.text(" vertices, ");
    out.number(std::uint64_t(mesh.triangleCount()));
    out.text(" triangles, counter-clockwise outward\n");
    if (material) {
        out.text("mtllib ");
        out.text(materialLibraryPath(path).filename().string());
        out.text("\nusemtl ");
        out.text(material->name);
        out.text("\n");
    }
    auto numbers = [&](std::string_view tag, std::initializer_list<float> values) {
        out.text(tag);
        for (float v : values) {
            out.text(" ");
            out.number(v);
        }
        out.text("\n");
    };
    for (const core::Vertex& v : mesh.vertices) {
        const glm::vec3 p = scaledPosition(v, scale);
        numbers("v", {p.x, p.y, p.z, v.color.r, v.color.g, v.color.b});
    }
    if (material && material->hasMaps())
        for (const core::Vertex& v : mesh.vertices) {
            const glm::vec2 uv = core::textureCoordinates(v) * material->repeat;
            numbers("vt", {uv.x, 1.0f - uv.y});
        }
    else
        for (const core::Vertex& v : mesh.vertices) numbers("vt", {v.surface.x, v.surface.y});
    for (const core::Vertex& v : mesh.vertices) numbers("vn", {v.normal.x, v.normal.y, v.normal.z});
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        out.text("f");
        for (std::size_t k = 0; k < 3; ++k) {
            // One index set per vertex: position, surface and normal share the 1-based number.
            const std::uint64_t n = std::uint64_t(mesh.indices[i + k]) + 1;
            for (const char* separator : {" ", "/", "/"}) {
                out.text(separator);
                out.number(n);
            }
        }
        out.text("\n");
    }
}


// The .mtl of a material: MATERIALS.md's colours in the fixed-function model's words (illum 2:
// ambient, diffuse and specular).
void writeMtlBody(ChunkWriter& out, const MeshMaterial& m, const std::filesystem::path& obj) {
    out.text("# lightlab material (MATERIALS.md): k_a, k_d, k_s, alpha, k_e\nnewmtl ");
    out.text(m.name);
    out.text("\n");
    auto colour = [&](std::string_view tag, glm::vec3 c) {
        out.text(tag);
        for (int k = 0; k < 3; ++k) {
            out.text(" ");
            out.number(c[k]);
        }
        out.text("\n");
    };
    colour("Ka", m.ambient);
    colour("Kd", m.diffuse);
    colour("Ks", m.specular);
    out.text("Ns ");
    out.number(m.shininess);
    out.text("\n");
    colour("Ke", m.emission);
    out.text("illum 2\n");
    for (auto [tag, image, name] : {std::tuple{"map_Kd ", m.diffuseMap, "diffuse"}, {"map_Ks ", m.specularMap, "specular"},
                                    {"map_Ke ", m.emissionMap, "emission"}})
        if (image) {
            out.text(tag);
            out.text(mapImagePath(obj, name).filename().string());
            out.text("\n");
        }
}

void writePlyBody(ChunkWriter& out, const core::Mesh& mesh, double scale) {
    out.text("ply\nformat binary_little_endian 1.0\ncomment lightlab mesh, counter-clockwise outward\nelement vertex ");
    out.number(std::uint64_t(mesh.vertices.size()));
    out.text(
        "\nproperty float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty float ny\nproperty float nz\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face ");
    out.number(std::uint64_t(mesh.triangleCount()));
    out.text("\nproperty list uchar uint vertex_indices\nend_header\n");
    for (const core::Vertex& v : mesh.vertices) {
        const glm::vec3 p = scaledPosition(v, scale);
        for (float c : {p.x, p.y, p.z, v.normal.x, v.normal.y, v.normal.z}) out.value(c);
        for (float c : {v.color.r, v.color.g, v.color.b}) out.value(core::toUnorm8(c));
    }
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        out.value(std::uint8_t(3));
        for (std::size_t k = 0; k < 3; ++k) out.value(mesh.indices[i + k]);
    }
}

void writeStlBody(ChunkWriter& out, const core::Mesh& mesh, double scale) {
    // Binary STL counts its facets in 32 bits.
    if (mesh.triangleCount() > std::numeric_limits<std::uint32_t>::max())
        throw std::invalid_argument(core::fill(core::tr("binary STL holds at most 2^32 - 1 triangles, got %s"),
                                               {std::to_string(mesh.triangleCount())}));
    // The header must not begin with "solid", which readers take for an ASCII STL.
    std::array<char, 80> header{};
    const std::string_view title = "lightlab binary STL, counter-clockwise outward";
    std::memcpy(header.data(), title.data(), title.size());
    out.bytes(header.data(), header.size());
    out.value(std::uint32_t(mesh.triangleCount()));
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const glm::vec3 a = scaledPosition(mesh.vertices[mesh.indices[i]], scale),
                        b = scaledPosition(mesh.vertices[mesh.indices[i + 1]], scale),
                        c = scaledPosition(mesh.vertices[mesh.indices[i + 2]], scale);
        // The facet normal of the corners as written, in double: thin triangles near a pole have
        // edges too short for a float cross product to keep its direction.
        const glm::dvec3 n = glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
        const double length = glm::length(n);
        // A degenerate facet gets the zero normal that STL readers take as "compute it yourself".
        const glm::vec3 normal = length > 0.0 ? glm::vec3(n / length) : glm::vec3(0.0f);
        for (const glm::vec3& v : {normal, a, b, c})
            for (int k = 0; k < 3; ++k) out.value(v[k]);
        out.value(std::uint16_t(0));  // attribute byte count, always 0
    }
}

// glTF's binary container: the JSON chunk (padded with spaces) and the BIN chunk (padded with
// zeros), each a multiple of 4 bytes long.
constexpr std::uint32_t GLB_MAGIC = 0x46546C67;  // "glTF"
constexpr std::uint32_t GLB_CHUNK_JSON = 0x4E4F534A;
constexpr std::uint32_t GLB_CHUNK_BIN = 0x004E4942;
// One interleaved record per vertex: position, normal, then the colour (36 bytes), or with a
// texture the surface coordinates as TEXCOORD_0 (32 bytes), which glTF reads as an image lookup.
constexpr std::uint64_t GLB_VERTEX_STRIDE = 36, GLB_TEXTURED_STRIDE = 32;

void appendNumber(std::string& json, double v) {
    std::array<char, 32> digits;
    // Shortest decimal of the double: a reader gets back exactly this value, so min and max agree
    // bit for bit with the floats in the BIN chunk.
    json.append(digits.data(), std::to_chars(digits.data(), digits.data() + digits.size(), v).ptr);
}

void appendVec3(std::string& json, glm::vec3 v) {
    json += '[';
    for (int k = 0; k < 3; ++k) {
        if (k > 0) json += ',';
        appendNumber(json, double(v[k]));
    }
    json += ']';
}

struct GlbLayout {
    std::uint64_t stride, vertexBytes, indexBytes, imageBytes;
    std::uint64_t imageOffset() const { return vertexBytes + indexBytes; }
    std::uint64_t binBytes() const { return (imageOffset() + imageBytes + 3) / 4 * 4; }
};

std::string glbJson(const core::Mesh& mesh, const GlbLayout& layout, glm::vec3 min, glm::vec3 max,
                    const MeshMaterial* material) {
    const bool textured = layout.imageBytes > 0;
    const std::string vertexCount = std::to_string(mesh.vertices.size());
    std::string json = R"({"asset":{"version":"2.0","generator":"lightlab"},"scene":0,"scenes":[{"nodes":[0]}],)";
    json += R"("nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,)";
    json += textured ? R"("TEXCOORD_0":2},)" : R"("COLOR_0":2},)";
    json += R"("indices":3,"material":0,"mode":4}]}],)";
    // glTF's default material is fully metallic, which would show the vertex colours black.
    json += R"("materials":[{)";
    if (material) {
        json += R"("name":")" + material->name + R"(","emissiveFactor":)";
        appendVec3(json, material->emission);
        json += R"(,"extensions":{"KHR_materials_specular":{"specularColorFactor":)";
        appendVec3(json, material->specular);
        json += R"(}},"extras":{"ambient":)";
        appendVec3(json, material->ambient);
        json += R"(,"shininess":)";
        appendNumber(json, double(material->shininess));
        json += R"(},"pbrMetallicRoughness":{"baseColorFactor":)";
        json += '[';
        for (int k = 0; k < 3; ++k) appendNumber(json, double(material->diffuse[k])), json += ',';
        json += R"(1],"metallicFactor":0,)";
    } else {
        json += R"("pbrMetallicRoughness":{"baseColorFactor":[1,1,1,1],"metallicFactor":0,)";
    }
    json += textured ? R"("roughnessFactor":1,"baseColorTexture":{"index":0}}}],)" : R"("roughnessFactor":1}}],)";
    if (material) json += R"("extensionsUsed":["KHR_materials_specular"],)";
    if (textured) {
        // Around the egg the texture repeats (the seam at t = 0 = 1); along it, it stops at the poles.
        if (material && material->diffuseMap) {
            // A diffuse map: mipmapped, wrapped as the state wraps it (GL's REPEAT, CLAMP_TO_EDGE, MIRRORED_REPEAT).
            const char* wrap = material->wrap == core::TextureWrap::Clamp    ? "33071"
                               : material->wrap == core::TextureWrap::Mirror ? "33648"
                                                                             : "10497";
            json += R"("samplers":[{"magFilter":9729,"minFilter":9987,"wrapS":)" + std::string(wrap) + R"(,"wrapT":)" +
                    wrap + "}],";
        } else {
            json += R"("samplers":[{"magFilter":9729,"minFilter":9729,"wrapS":10497,"wrapT":33071}],)";
        }
        json += R"("textures":[{"sampler":0,"source":0}],"images":[{"bufferView":2,"mimeType":"image/png"}],)";
    }
    json += R"("buffers":[{"byteLength":)" + std::to_string(layout.binBytes()) + "}],";
    json += R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" + std::to_string(layout.vertexBytes) +
            R"(,"byteStride":)" + std::to_string(layout.stride) + R"(,"target":34962},)";
    json += R"({"buffer":0,"byteOffset":)" + std::to_string(layout.vertexBytes) + R"(,"byteLength":)" +
            std::to_string(layout.indexBytes) + R"(,"target":34963})";
    if (textured)
        json += R"(,{"buffer":0,"byteOffset":)" + std::to_string(layout.imageOffset()) + R"(,"byteLength":)" +
                std::to_string(layout.imageBytes) + "}";
    json += "],";
    json += R"("accessors":[{"bufferView":0,"byteOffset":0,"componentType":5126,"count":)" + vertexCount +
            R"(,"type":"VEC3","min":)";
    appendVec3(json, min);
    json += R"(,"max":)";
    appendVec3(json, max);
    json += "},";
    json += R"({"bufferView":0,"byteOffset":12,"componentType":5126,"count":)" + vertexCount + R"(,"type":"VEC3"},)";
    json += R"({"bufferView":0,"byteOffset":24,"componentType":5126,"count":)" + vertexCount +
            (textured ? R"(,"type":"VEC2"},)" : R"(,"type":"VEC3"},)");
    json += R"({"bufferView":1,"byteOffset":0,"componentType":5125,"count":)" + std::to_string(mesh.indices.size()) +
            R"(,"type":"SCALAR"}]})";
    return json;
}

void writeGlbBody(ChunkWriter& out, const core::Mesh& mesh, const MeshFileOptions& options) {
    // glTF accessors count at least one element, and POSITION needs a min and max.
    if (mesh.indices.empty()) throw std::invalid_argument(core::tr(".glb export needs at least one triangle, got none"));
    // One pass ahead of the data: the JSON, which comes first, states the bounds of the positions.
    glm::vec3 min(std::numeric_limits<float>::infinity()), max(-std::numeric_limits<float>::infinity());
    for (const core::Vertex& v : mesh.vertices) {
        const glm::vec3 p = scaledPosition(v, options.scale);
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    const std::vector<std::uint8_t> png = options.texture ? encodePng(*options.texture) : std::vector<std::uint8_t>();
    const std::uint64_t stride = options.texture ? GLB_TEXTURED_STRIDE : GLB_VERTEX_STRIDE;
    const GlbLayout layout{stride, stride * mesh.vertices.size(), 4 * mesh.indices.size(), png.size()};
    std::string json = glbJson(mesh, layout, min, max, options.material);
    json.resize((json.size() + 3) / 4 * 4, ' ');
    const std::uint64_t total = 12 + 8 + json.size() + 8 + layout.binBytes();
    if (total > std::numeric_limits<std::uint32_t>::max())
        throw std::invalid_argument(
            core::fill(core::tr(".glb export holds at most 4 GiB, this mesh needs %s bytes"), {std::to_string(total)}));
    for (std::uint32_t word : {GLB_MAGIC, 2u, std::uint32_t(total), std::uint32_t(json.size()), GLB_CHUNK_JSON})
        out.value(word);
    out.text(json);
    out.value(std::uint32_t(layout.binBytes()));
    out.value(GLB_CHUNK_BIN);
    for (const core::Vertex& v : mesh.vertices) {
        const glm::vec3 p = scaledPosition(v, options.scale);
        for (const glm::vec3& a : {p, v.normal})
            for (int k = 0; k < 3; ++k) out.value(a[k]);
        if (options.texture) {
            const glm::vec2 repeat = options.material && options.material->diffuseMap ? options.material->repeat : glm::vec2(1.0f);
            out.value(v.surface.y * repeat.x);  // u: around the egg
            out.value(v.surface.x * repeat.y);  // v: along it, from the blunt end (the image's first row)
        } else {
            // With a material the diffuse colour is the material's factor: white vertices, not C_m twice.
            for (int k = 0; k < 3; ++k) out.value(options.material ? 1.0f : v.color[k]);
        }
    }
    out.bytes(mesh.indices.data(), layout.indexBytes);
    out.bytes(png.data(), png.size());
    const std::array<char, 3> zeros{};
    out.bytes(zeros.data(), layout.binBytes() - layout.imageOffset() - layout.imageBytes);  // BIN pads with zeros
}

}  // namespace

void writeMesh(const std::filesystem::path& path, const core::Mesh& mesh, MeshFormat format,
               const MeshFileOptions& options) {
    checkTriangles(mesh, format);
    if (!(std::isfinite(options.scale) && options.scale > 0.0))
        throw std::invalid_argument(
            core::fill(core::tr("mesh scale must be a finite number > 0, got %s"), {std::to_string(options.scale)}));
    writeFileAtomically(path, [&](std::FILE* file) {
        ChunkWriter out(file, path);
        switch (format) {
            case MeshFormat::Obj: writeObjBody(out, mesh, options.scale, path, options.material); break;
            case MeshFormat::Ply: writePlyBody(out, mesh, options.scale); break;
            case MeshFormat::Stl: writeStlBody(out, mesh, options.scale); break;
            case MeshFormat::Glb: writeGlbBody(out, mesh, options); break;
        }
        out.flush();
    });
    if (format == MeshFormat::Obj && options.material) {
        const MeshMaterial& m = *options.material;
        for (auto [image, name] : {std::pair{m.diffuseMap, "diffuse"}, {m.specularMap, "specular"}, {m.emissionMap, "emission"}})
            if (image) writePng(mapImagePath(path, name), *image);
        writeFileAtomically(materialLibraryPath(path), [&](std::FILE* file) {
            ChunkWriter out(file, materialLibraryPath(path));
            writeMtlBody(out, m, path);
            out.flush();
        });
    }
}

std::filesystem::path mapImagePath(const std::filesystem::path& obj, std::string_view map) {
    std::filesystem::path image = obj;
    return image.replace_filename(obj.stem().string().append("-").append(map).append(".png"));
}

std::filesystem::path materialLibraryPath(const std::filesystem::path& obj) {
    std::filesystem::path mtl = obj;
    return mtl.replace_extension(".mtl");
}

}  // namespace lightlab::io
