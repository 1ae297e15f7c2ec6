// Mesh files read back by independent readers: assimp for all four formats (the solid it sees is
// closed, has the volume and area of the exact solid of revolution, unit normals), tinyobjloader
// for OBJ, and this file's own byte-level readers for PLY, STL and GLB (every value where the
// format says, glTF 2.0's structure rules for GLB).
#include "core/Revolution.h"
#include "core/Shapes.h"
#include "io/MeshFile.h"
#include "support/MeshChecks.h"
#include "support/TempDir.h"

#include <algorithm>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <tiny_obj_loader.h>
#include <unistd.h>

using namespace lightlab;
using io::MeshFormat;
namespace fs = std::filesystem;

namespace {

constexpr MeshFormat ALL_FORMATS[] = {MeshFormat::Obj, MeshFormat::Ply, MeshFormat::Stl, MeshFormat::Glb};

using test::TempDir;

std::vector<char> readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A value of type T at byte `offset` of `bytes` (the files are little endian, as the host).
template <typename T>
T at(const std::vector<char>& bytes, std::size_t offset) {
    T v;
    std::memcpy(&v, bytes.data() + offset, sizeof v);
    return v;
}

// ---- the expected solids ---------------------------------------------------------------------

struct Measures {
    double volume = 0.0;
    double area = 0.0;
};

// The exact solid of revolution by composite Simpson in x. With R = r^2 (what the profile gives,
// with its slope): V = pi int R dx, and since r r' = R'/2, A = 2 pi int r sqrt(1 + r'^2) dx =
// 2 pi int sqrt(R + R'^2 / 4) dx, whose integrand stays finite and smooth at the poles, where r'
// is infinite (it tends to |R'| / 2 there).
Measures profileIntegrals(const core::Profile& profile) {
    constexpr int INTERVALS = 20000;  // even; Simpson's error is then far below 1e-9 of the result
    const double h = (profile.xMax - profile.xMin) / INTERVALS;
    Measures m;
    for (int i = 0; i <= INTERVALS; ++i) {
        const double x = i == INTERVALS ? profile.xMax : profile.xMin + i * h;
        const core::Dual r2 = profile.radiusSquared(core::Dual(x, 1.0));
        const double weight = (i == 0 || i == INTERVALS) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
        // Rounding can leave R a hair below 0 at a pole.
        m.volume += weight * std::max(r2.v, 0.0);
        m.area += weight * std::sqrt(std::max(r2.v, 0.0) + r2.d * r2.d / 4.0);
    }
    m.volume *= std::numbers::pi * h / 3.0;
    m.area *= 2.0 * std::numbers::pi * h / 3.0;
    return m;
}

// A closed mesh's volume (divergence theorem: signed tetrahedra from the origin) and area.
Measures measure(const core::Mesh& mesh) {
    Measures m;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::dvec3 a = mesh.vertices[mesh.indices[t]].position, b = mesh.vertices[mesh.indices[t + 1]].position,
                         c = mesh.vertices[mesh.indices[t + 2]].position;
        m.volume += glm::dot(a, glm::cross(b, c)) / 6.0;
        m.area += glm::length(glm::cross(b - a, c - a)) / 2.0;
    }
    return m;
}

enum class ShapeId { EllipsoidCosine, EllipsoidUniform, EggCosine, EggUniform, Cube };
constexpr ShapeId ALL_SHAPES[] = {ShapeId::EllipsoidCosine, ShapeId::EllipsoidUniform, ShapeId::EggCosine,
                                  ShapeId::EggUniform, ShapeId::Cube};

struct Shape {
    std::string name;
    core::Mesh mesh;
    glm::vec3 color;
    Measures exact;  // of the solid the mesh approximates, at scale 1
};

const Shape& shape(ShapeId id) {
    static std::map<ShapeId, Shape> cache;
    if (auto found = cache.find(id); found != cache.end()) return found->second;
    const glm::vec3 eggColor{0.95f, 0.75f, 0.3f};  // not multiples of 1/255, so PLY has to round
    auto revolution = [&](const char* name, const core::Profile& profile, core::Spacing spacing) {
        core::RevolutionOptions o;
        o.stacks = 256;
        o.slices = 256;
        o.normals = core::NormalMode::Smooth;
        o.spacing = spacing;
        o.color = eggColor;
        return Shape{name, core::makeRevolution(profile, o), eggColor, profileIntegrals(profile)};
    };
    const core::Profile ellipsoid = core::ellipsoidProfile(1.3, 0.7), egg = core::hugelschafferProfile(2.6, 1.9, 0.15);
    Shape s;
    switch (id) {
        case ShapeId::EllipsoidCosine: s = revolution("ellipsoid_cosine", ellipsoid, core::Spacing::Cosine); break;
        case ShapeId::EllipsoidUniform: s = revolution("ellipsoid_uniform", ellipsoid, core::Spacing::Uniform); break;
        case ShapeId::EggCosine: s = revolution("egg_cosine", egg, core::Spacing::Cosine); break;
        case ShapeId::EggUniform: s = revolution("egg_uniform", egg, core::Spacing::Uniform); break;
        case ShapeId::Cube: {
            const glm::vec3 cubeColor{0.2f, 0.4f, 0.9f};
            s = Shape{"cube", core::makeCube(cubeColor), cubeColor, {8.0, 24.0}};
            break;
        }
    }
    return cache.emplace(id, std::move(s)).first->second;
}

// The reference itself, against the prolate spheroid's closed forms.
TEST(MeshFileReference, ProfileIntegralsMatchTheSpheroidsClosedForm) {
    const double a = 1.3, b = 0.7, e = std::sqrt(1.0 - b * b / (a * a));
    const Measures m = profileIntegrals(core::ellipsoidProfile(a, b));
    EXPECT_NEAR(m.volume, 4.0 / 3.0 * std::numbers::pi * a * b * b, 1e-9);
    EXPECT_NEAR(m.area, 2.0 * std::numbers::pi * b * b * (1.0 + a / (b * e) * std::asin(e)), 1e-9);
}

// ---- what assimp reads -----------------------------------------------------------------------

// The one mesh of the file as assimp reads it, as a core::Mesh so that the shared checks apply;
// colour (1, 1, 1) and normal (0, 0, 0) where the file has none.
core::Mesh readWithAssimp(const fs::path& path, unsigned flags) {
    Assimp::Importer importer;
    // Validation only looks (indices in range, no empty arrays); it changes nothing.
    const aiScene* scene = importer.ReadFile(path.string(), flags | aiProcess_ValidateDataStructure);
    core::Mesh mesh;
    if (!scene) {
        ADD_FAILURE() << "assimp cannot read " << path << ": " << importer.GetErrorString();
        return mesh;
    }
    if (scene->mNumMeshes != 1) {
        ADD_FAILURE() << path << " has " << scene->mNumMeshes << " meshes, not 1";
        return mesh;
    }
    const aiMesh* m = scene->mMeshes[0];
    for (unsigned i = 0; i < m->mNumVertices; ++i) {
        core::Vertex v{};
        v.position = {m->mVertices[i].x, m->mVertices[i].y, m->mVertices[i].z};
        v.color = m->HasVertexColors(0) ? glm::vec3(m->mColors[0][i].r, m->mColors[0][i].g, m->mColors[0][i].b)
                                        : glm::vec3(1.0f);
        if (m->HasNormals()) v.normal = {m->mNormals[i].x, m->mNormals[i].y, m->mNormals[i].z};
        mesh.vertices.push_back(v);
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
        if (m->mFaces[f].mNumIndices != 3) {
            ADD_FAILURE() << "face " << f << " has " << m->mFaces[f].mNumIndices << " corners";
            continue;
        }
        mesh.indices.insert(mesh.indices.end(), m->mFaces[f].mIndices, m->mFaces[f].mIndices + 3);
    }
    return mesh;
}

struct RoundTrip {
    MeshFormat format;
    ShapeId shape;
    double scale;
};

void PrintTo(const RoundTrip& p, std::ostream* os) {
    *os << io::meshFormatExtension(p.format) << " " << shape(p.shape).name << " x" << p.scale;
}

std::string roundTripName(const ::testing::TestParamInfo<RoundTrip>& info) {
    const RoundTrip& p = info.param;
    return std::string(io::meshFormatExtension(p.format).substr(1)) + "_" + shape(p.shape).name + "_x" +
           std::to_string(int(p.scale));
}

std::vector<RoundTrip> roundTrips() {
    std::vector<RoundTrip> all;
    for (MeshFormat f : ALL_FORMATS) {
        for (ShapeId s : ALL_SHAPES) all.push_back({f, s, 1.0});
        // As for printing: 10 units to the millimetre (volume x 1000, area x 100).
        all.push_back({f, ShapeId::EggCosine, 10.0});
        all.push_back({f, ShapeId::Cube, 10.0});
    }
    return all;
}

class MeshFileRoundTrip : public ::testing::TestWithParam<RoundTrip> {
protected:
    fs::path write() {
        const RoundTrip& p = GetParam();
        const fs::path file = mDir.path() / ("mesh" + std::string(io::meshFormatExtension(p.format)));
        io::writeMesh(file, shape(p.shape).mesh, p.format, {p.scale});
        return file;
    }
    glm::vec3 scaled(const core::Vertex& v) const { return glm::vec3(glm::dvec3(v.position) * GetParam().scale); }

    TempDir mDir;
};

TEST_P(MeshFileRoundTrip, AssimpReadsTheSameClosedSolid) {
    const RoundTrip& p = GetParam();
    const Shape& s = shape(p.shape);
    const fs::path file = write();
    // assimp splits OBJ into one vertex per face corner; joining identical vertices gives the
    // file's own (position, surface, normal, colour) vertices back. The others keep their indices
    // (STL has none: one vertex per corner).
    const core::Mesh back = readWithAssimp(file, p.format == MeshFormat::Obj ? unsigned(aiProcess_JoinIdenticalVertices) : 0u);

    ASSERT_EQ(back.triangleCount(), s.mesh.triangleCount());
    if (p.format == MeshFormat::Stl) {
        EXPECT_EQ(back.vertices.size(), 3 * s.mesh.triangleCount());
    } else if (p.format == MeshFormat::Obj) {
        // assimp builds OBJ vertices from the face corners, so a vertex no face uses is gone
        // (the solids' seam copy at each pole: the pole fans stop one column short).
        std::vector<bool> used(s.mesh.vertices.size());
        for (std::uint32_t i : s.mesh.indices) used[i] = true;
        EXPECT_EQ(back.vertices.size(), std::size_t(std::count(used.begin(), used.end(), true)));
    } else {
        EXPECT_EQ(back.vertices.size(), s.mesh.vertices.size());
    }
    EXPECT_TRUE(test::allFiniteAndUnitNormals(back, 1e-5f));  // STL's normals are its facet normals
    EXPECT_TRUE(test::outwardCounterClockwise(back));
    EXPECT_TRUE(test::closedSurface(back));

    // The mesh is within 0.5% of the exact solid (256 x 256 misses it by about 0.01%)...
    const Measures m = measure(back);
    const double volume = s.exact.volume * std::pow(p.scale, 3), area = s.exact.area * std::pow(p.scale, 2);
    EXPECT_NEAR(m.volume, volume, 0.005 * volume);
    EXPECT_NEAR(m.area, area, 0.005 * area);
    // ...and, far closer, exactly the mesh that was written (float positions, sums in double).
    const Measures written = measure(s.mesh);
    EXPECT_NEAR(m.volume, written.volume * std::pow(p.scale, 3), 1e-6 * volume);
    EXPECT_NEAR(m.area, written.area * std::pow(p.scale, 2), 1e-6 * area);

    if (p.format != MeshFormat::Stl) {
        // PLY keeps 8 bits a channel, rounded; the others keep the float.
        const float tolerance = p.format == MeshFormat::Ply ? 0.5f / 255.0f + 1e-6f : 1e-6f;
        for (std::size_t i = 0; i < back.vertices.size(); ++i)
            for (int k = 0; k < 3; ++k)
                ASSERT_NEAR(back.vertices[i].color[k], s.color[k], tolerance) << "vertex " << i << " channel " << k;
    }
}

// ---- each format's own bytes -----------------------------------------------------------------

void checkObj(const fs::path& file, const core::Mesh& mesh, double scale) {
    tinyobj::ObjReader reader;
    tinyobj::ObjReaderConfig config;
    config.triangulate = false;
    ASSERT_TRUE(reader.ParseFromFile(file.string(), config)) << reader.Error();
    const tinyobj::attrib_t& a = reader.GetAttrib();
    const std::size_t n = mesh.vertices.size();
    ASSERT_EQ(a.vertices.size(), 3 * n);
    ASSERT_EQ(a.colors.size(), 3 * n);
    ASSERT_EQ(a.normals.size(), 3 * n);
    ASSERT_EQ(a.texcoords.size(), 2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const core::Vertex& v = mesh.vertices[i];
        const glm::vec3 p(glm::dvec3(v.position) * scale);
        // tinyobjloader's own number parser may miss the nearest float by an ulp or so.
        for (int k = 0; k < 3; ++k) {
            ASSERT_NEAR(a.vertices[3 * i + k], p[k], 1e-6f * std::max(1.0f, std::abs(p[k]))) << "vertex " << i;
            ASSERT_NEAR(a.normals[3 * i + k], v.normal[k], 1e-6f) << "vertex " << i;
            ASSERT_NEAR(a.colors[3 * i + k], v.color[k], 1e-6f) << "vertex " << i;
        }
        ASSERT_NEAR(a.texcoords[2 * i], v.surface.x, 1e-6f) << "vertex " << i;
        ASSERT_NEAR(a.texcoords[2 * i + 1], v.surface.y, 1e-6f) << "vertex " << i;
    }
    ASSERT_EQ(reader.GetShapes().size(), 1u);
    const tinyobj::mesh_t& m = reader.GetShapes()[0].mesh;
    ASSERT_EQ(m.indices.size(), mesh.indices.size());
    for (std::size_t f = 0; f < m.num_face_vertices.size(); ++f) ASSERT_EQ(m.num_face_vertices[f], 3u);
    for (std::size_t i = 0; i < m.indices.size(); ++i) {
        const tinyobj::index_t& index = m.indices[i];
        ASSERT_EQ(index.vertex_index, int(mesh.indices[i])) << "corner " << i;
        ASSERT_EQ(index.normal_index, index.vertex_index) << "corner " << i;
        ASSERT_EQ(index.texcoord_index, index.vertex_index) << "corner " << i;
    }
}

void checkPly(const fs::path& file, const core::Mesh& mesh, double scale) {
    const std::vector<char> bytes = readBytes(file);
    const std::string_view all(bytes.data(), bytes.size());
    const std::size_t end = all.find("end_header\n");
    ASSERT_NE(end, std::string_view::npos);
    const std::size_t body = end + std::string_view("end_header\n").size();
    std::vector<std::string> lines;
    std::istringstream header{std::string(all.substr(0, body))};
    for (std::string line; std::getline(header, line);)
        if (line.rfind("comment", 0) != 0) lines.push_back(line);
    const std::vector<std::string> expected = {"ply",
                                               "format binary_little_endian 1.0",
                                               "element vertex " + std::to_string(mesh.vertices.size()),
                                               "property float x",
                                               "property float y",
                                               "property float z",
                                               "property float nx",
                                               "property float ny",
                                               "property float nz",
                                               "property uchar red",
                                               "property uchar green",
                                               "property uchar blue",
                                               "element face " + std::to_string(mesh.triangleCount()),
                                               "property list uchar uint vertex_indices",
                                               "end_header"};
    EXPECT_EQ(lines, expected);
    constexpr std::size_t VERTEX_BYTES = 6 * 4 + 3, FACE_BYTES = 1 + 3 * 4;
    ASSERT_EQ(bytes.size(), body + VERTEX_BYTES * mesh.vertices.size() + FACE_BYTES * mesh.triangleCount());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const core::Vertex& v = mesh.vertices[i];
        const std::size_t o = body + VERTEX_BYTES * i;
        const glm::vec3 p(glm::dvec3(v.position) * scale);
        for (int k = 0; k < 3; ++k) {
            ASSERT_EQ(at<float>(bytes, o + 4 * k), p[k]) << "vertex " << i;
            ASSERT_EQ(at<float>(bytes, o + 12 + 4 * k), v.normal[k]) << "vertex " << i;
            ASSERT_EQ(at<std::uint8_t>(bytes, o + 24 + k), std::lround(v.color[k] * 255.0f)) << "vertex " << i;
        }
    }
    const std::size_t faces = body + VERTEX_BYTES * mesh.vertices.size();
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const std::size_t o = faces + FACE_BYTES * t;
        ASSERT_EQ(at<std::uint8_t>(bytes, o), 3u) << "face " << t;
        for (int k = 0; k < 3; ++k) ASSERT_EQ(at<std::uint32_t>(bytes, o + 1 + 4 * k), mesh.indices[3 * t + k]);
    }
}

void checkStl(const fs::path& file, const core::Mesh& mesh, double scale) {
    const std::vector<char> bytes = readBytes(file);
    constexpr std::size_t FACET_BYTES = 50;
    ASSERT_EQ(bytes.size(), 84 + FACET_BYTES * mesh.triangleCount());
    // A header starting with "solid" makes readers take the file for ASCII STL.
    EXPECT_NE(std::string_view(bytes.data(), 5), "solid");
    EXPECT_EQ(std::string_view(bytes.data(), 19), "lightlab binary STL");
    ASSERT_EQ(at<std::uint32_t>(bytes, 80), mesh.triangleCount());
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const std::size_t o = 84 + FACET_BYTES * t;
        glm::vec3 corner[3];
        for (int c = 0; c < 3; ++c) {
            const glm::vec3 expected(glm::dvec3(mesh.vertices[mesh.indices[3 * t + c]].position) * scale);
            for (int k = 0; k < 3; ++k) corner[c][k] = at<float>(bytes, o + 12 * (c + 1) + 4 * k);
            ASSERT_EQ(corner[c], expected) << "facet " << t << " corner " << c;
        }
        const glm::vec3 normal(at<float>(bytes, o), at<float>(bytes, o + 4), at<float>(bytes, o + 8));
        const glm::dvec3 winding = glm::normalize(glm::cross(glm::dvec3(corner[1]) - glm::dvec3(corner[0]),
                                                             glm::dvec3(corner[2]) - glm::dvec3(corner[0])));
        // The unit winding normal, rounded to float.
        ASSERT_LT(glm::length(glm::dvec3(normal) - winding), 1e-7) << "facet " << t;
        ASSERT_EQ(at<std::uint16_t>(bytes, o + 48), 0u) << "facet " << t;
    }
}

// glTF 2.0 (https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html): the GLB container, the
// JSON's structure rules, and every value of the BIN chunk.
void checkGlb(const fs::path& file, const core::Mesh& mesh, double scale) {
    using nlohmann::json;
    const std::vector<char> bytes = readBytes(file);
    ASSERT_GE(bytes.size(), 12u + 8u + 8u);
    ASSERT_EQ(at<std::uint32_t>(bytes, 0), 0x46546C67u);  // "glTF"
    ASSERT_EQ(at<std::uint32_t>(bytes, 4), 2u);
    ASSERT_EQ(at<std::uint32_t>(bytes, 8), bytes.size());

    const std::uint32_t jsonLength = at<std::uint32_t>(bytes, 12);
    ASSERT_EQ(at<std::uint32_t>(bytes, 16), 0x4E4F534Au);  // "JSON"
    ASSERT_EQ(jsonLength % 4, 0u);
    ASSERT_LE(20u + jsonLength + 8u, bytes.size());
    const std::string jsonText(bytes.data() + 20, jsonLength);
    // Padding is spaces: the text ends with '}' then at most 3 of them.
    const std::size_t close = jsonText.find_last_not_of(' ');
    ASSERT_NE(close, std::string::npos);
    EXPECT_EQ(jsonText[close], '}');
    EXPECT_LE(jsonLength - (close + 1), 3u);

    const std::size_t binStart = 20 + jsonLength + 8;
    ASSERT_EQ(binStart % 4, 0u);
    const std::uint32_t binLength = at<std::uint32_t>(bytes, 20 + jsonLength);
    ASSERT_EQ(at<std::uint32_t>(bytes, 24 + jsonLength), 0x004E4942u);  // "BIN\0"
    ASSERT_EQ(binLength % 4, 0u);
    ASSERT_EQ(binStart + binLength, bytes.size());  // no chunk after BIN
    const std::vector<char> bin(bytes.begin() + std::ptrdiff_t(binStart), bytes.end());

    const json gltf = json::parse(jsonText);
    EXPECT_EQ(gltf["asset"]["version"], "2.0");
    EXPECT_EQ(gltf["asset"]["generator"], "lightlab");

    ASSERT_EQ(gltf["buffers"].size(), 1u);
    const json& buffer = gltf["buffers"][0];
    EXPECT_FALSE(buffer.contains("uri"));  // the GLB's own BIN chunk
    const std::uint64_t bufferLength = buffer["byteLength"];
    ASSERT_LE(bufferLength, binLength);
    ASSERT_LE(binLength - bufferLength, 3u);  // BIN may only add the padding
    for (std::size_t i = binStart + bufferLength; i < bytes.size(); ++i) EXPECT_EQ(bytes[i], 0) << "BIN padding";

    for (const json& view : gltf["bufferViews"]) {
        ASSERT_EQ(view["buffer"], 0);
        const std::uint64_t offset = view.value("byteOffset", 0), length = view["byteLength"];
        EXPECT_LE(offset + length, bufferLength);
        if (view.contains("byteStride")) {
            const int stride = view["byteStride"];
            EXPECT_EQ(stride % 4, 0);
            EXPECT_GE(stride, 4);
            EXPECT_LE(stride, 252);
        }
    }

    // Reads accessor `index` (float or uint32 components) with all the accessor rules checked.
    const auto componentSize = [](int type) { return type == 5126 || type == 5125 ? 4 : type == 5123 ? 2 : 1; };
    const auto components = [](const std::string& type) { return type == "SCALAR" ? 1 : type == "VEC3" ? 3 : 0; };
    auto read = [&](int index, int componentType, const std::string& type, std::size_t count) {
        std::vector<std::uint32_t> words;
        const json& a = gltf["accessors"][index];
        EXPECT_EQ(a["componentType"], componentType);
        EXPECT_EQ(a["type"], type);
        EXPECT_EQ(a["count"], count);
        const json& view = gltf["bufferViews"][int(a["bufferView"])];
        const std::size_t size = std::size_t(componentSize(componentType)), element = size * components(type);
        const std::size_t viewOffset = view.value("byteOffset", 0), offset = a.value("byteOffset", 0);
        const std::size_t stride = view.value("byteStride", element);
        EXPECT_EQ(offset % size, 0u) << "accessor " << index;
        EXPECT_EQ((viewOffset + offset) % size, 0u) << "accessor " << index;
        EXPECT_LE(element, stride) << "accessor " << index;
        EXPECT_LE(offset + (count - 1) * stride + element, std::size_t(view["byteLength"])) << "accessor " << index;
        if (::testing::Test::HasFailure()) return words;
        for (std::size_t i = 0; i < count; ++i)
            for (std::size_t k = 0; k < element / 4; ++k)
                words.push_back(at<std::uint32_t>(bin, viewOffset + offset + i * stride + 4 * k));
        return words;
    };
    auto asFloats = [](const std::vector<std::uint32_t>& words) {
        std::vector<float> floats(words.size());
        std::memcpy(floats.data(), words.data(), words.size() * 4);
        return floats;
    };

    ASSERT_EQ(gltf["scenes"][int(gltf["scene"])]["nodes"], json::array({0}));
    ASSERT_EQ(gltf["nodes"][0]["mesh"], 0);
    ASSERT_EQ(gltf["meshes"].size(), 1u);
    ASSERT_EQ(gltf["meshes"][0]["primitives"].size(), 1u);
    const json& primitive = gltf["meshes"][0]["primitives"][0];
    EXPECT_EQ(primitive.value("mode", 4), 4);  // triangles
    const json& material = gltf["materials"][int(primitive["material"])]["pbrMetallicRoughness"];
    EXPECT_EQ(material["baseColorFactor"], json::array({1, 1, 1, 1}));
    EXPECT_EQ(material["metallicFactor"], 0);
    EXPECT_EQ(material["roughnessFactor"], 1);

    const std::size_t n = mesh.vertices.size();
    const json& attributes = primitive["attributes"];
    const std::vector<float> positions = asFloats(read(attributes["POSITION"], 5126, "VEC3", n));
    const std::vector<float> normals = asFloats(read(attributes["NORMAL"], 5126, "VEC3", n));
    const std::vector<float> colors = asFloats(read(attributes["COLOR_0"], 5126, "VEC3", n));
    const std::vector<std::uint32_t> indices = read(primitive["indices"], 5125, "SCALAR", mesh.indices.size());
    ASSERT_FALSE(::testing::Test::HasFailure());
    // Vertex data and indices each in a view with the right target; indices without a stride.
    EXPECT_EQ(gltf["bufferViews"][int(gltf["accessors"][int(attributes["POSITION"])]["bufferView"])]["target"], 34962);
    const json& indexView = gltf["bufferViews"][int(gltf["accessors"][int(primitive["indices"])]["bufferView"])];
    EXPECT_EQ(indexView["target"], 34963);
    EXPECT_FALSE(indexView.contains("byteStride"));

    glm::vec3 min(INFINITY), max(-INFINITY);
    for (std::size_t i = 0; i < n; ++i) {
        const core::Vertex& v = mesh.vertices[i];
        const glm::vec3 p(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
        const glm::vec3 normal(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
        ASSERT_EQ(p, glm::vec3(glm::dvec3(v.position) * scale)) << "vertex " << i;
        ASSERT_EQ(normal, v.normal) << "vertex " << i;
        ASSERT_NEAR(glm::length(normal), 1.0f, 1e-5f) << "vertex " << i;
        ASSERT_EQ(glm::vec3(colors[3 * i], colors[3 * i + 1], colors[3 * i + 2]), v.color) << "vertex " << i;
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    // POSITION's bounds are required, and must be those of the data (read as double, then float).
    const json& position = gltf["accessors"][int(attributes["POSITION"])];
    ASSERT_EQ(position["min"].size(), 3u);
    ASSERT_EQ(position["max"].size(), 3u);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(float(double(position["min"][k])), min[k]) << "axis " << k;
        EXPECT_EQ(float(double(position["max"][k])), max[k]) << "axis " << k;
    }
    for (std::size_t i = 0; i < indices.size(); ++i) {
        ASSERT_LT(indices[i], n) << "index " << i;
        ASSERT_EQ(indices[i], mesh.indices[i]) << "index " << i;
    }
}

TEST_P(MeshFileRoundTrip, BytesHoldTheMeshAsSpecified) {
    const RoundTrip& p = GetParam();
    const fs::path file = write();
    const core::Mesh& mesh = shape(p.shape).mesh;
    switch (p.format) {
        case MeshFormat::Obj: checkObj(file, mesh, p.scale); break;
        case MeshFormat::Ply: checkPly(file, mesh, p.scale); break;
        case MeshFormat::Stl: checkStl(file, mesh, p.scale); break;
        case MeshFormat::Glb: checkGlb(file, mesh, p.scale); break;
    }
}

INSTANTIATE_TEST_SUITE_P(AllFormats, MeshFileRoundTrip, ::testing::ValuesIn(roundTrips()), roundTripName);

// ---- errors and names ------------------------------------------------------------------------

class MeshFileErrors : public ::testing::TestWithParam<MeshFormat> {
protected:
    fs::path in(const fs::path& relative) const {
        return mDir.path() / (relative.string() + std::string(io::meshFormatExtension(GetParam())));
    }
    TempDir mDir;
};

TEST_P(MeshFileErrors, MissingFolderThrowsNamingTheFileAndLeavesNothing) {
    const fs::path target = in("missing/egg");
    try {
        io::writeMesh(target, shape(ShapeId::Cube).mesh, GetParam());
        ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(mDir.path() / "missing"));
    EXPECT_TRUE(fs::is_empty(mDir.path()));
}

TEST_P(MeshFileErrors, LinesThrowInvalidArgumentAndLeaveTheOldFile) {
    const fs::path target = in("egg");
    io::writeMesh(target, shape(ShapeId::Cube).mesh, GetParam());
    const std::vector<char> before = readBytes(target);
    EXPECT_THROW(io::writeMesh(target, core::makeAxes(1.0f), GetParam()), std::invalid_argument);
    EXPECT_EQ(readBytes(target), before);
    EXPECT_EQ(std::distance(fs::directory_iterator(mDir.path()), fs::directory_iterator()), 1);  // no temporary left
}

TEST_P(MeshFileErrors, BadIndicesAndScalesThrowInvalidArgument) {
    core::Mesh broken = shape(ShapeId::Cube).mesh;
    broken.indices.back() = std::uint32_t(broken.vertices.size());
    EXPECT_THROW(io::writeMesh(in("past_the_end"), broken, GetParam()), std::invalid_argument);
    broken.indices.pop_back();
    EXPECT_THROW(io::writeMesh(in("partial_triangle"), broken, GetParam()), std::invalid_argument);
    for (double scale : {0.0, -1.0, double(NAN), double(INFINITY)})
        EXPECT_THROW(io::writeMesh(in("scaled"), shape(ShapeId::Cube).mesh, GetParam(), {scale}), std::invalid_argument)
            << "scale " << scale;
    EXPECT_TRUE(fs::is_empty(mDir.path()));
}

TEST_P(MeshFileErrors, EmptyMeshIsAValidFileExceptInGlb) {
    const fs::path target = in("empty");
    if (GetParam() == MeshFormat::Glb) {
        EXPECT_THROW(io::writeMesh(target, core::Mesh{}, GetParam()), std::invalid_argument);
        EXPECT_TRUE(fs::is_empty(mDir.path()));
    } else {
        io::writeMesh(target, core::Mesh{}, GetParam());
        EXPECT_TRUE(fs::exists(target));
    }
}

INSTANTIATE_TEST_SUITE_P(AllFormats, MeshFileErrors, ::testing::ValuesIn(ALL_FORMATS),
                         [](const ::testing::TestParamInfo<MeshFormat>& info) {
                             return std::string(io::meshFormatExtension(info.param).substr(1));
                         });

TEST(MeshFormat, FromPathIsCaseInsensitiveAndKnowsOnlyFourFormats) {
    EXPECT_EQ(io::meshFormatFromPath(".OBJ"), MeshFormat::Obj);
    EXPECT_EQ(io::meshFormatFromPath("egg.OBJ"), MeshFormat::Obj);
    EXPECT_EQ(io::meshFormatFromPath("out/Egg.Ply"), MeshFormat::Ply);
    EXPECT_EQ(io::meshFormatFromPath("/tmp/x.stl"), MeshFormat::Stl);
    EXPECT_EQ(io::meshFormatFromPath("x.GLB"), MeshFormat::Glb);
    EXPECT_EQ(io::meshFormatFromPath("x.fbx"), std::nullopt);
    EXPECT_EQ(io::meshFormatFromPath("x"), std::nullopt);
    EXPECT_EQ(io::meshFormatFromPath("obj"), std::nullopt);
    EXPECT_EQ(io::meshFormatFromPath("x.obj.bak"), std::nullopt);
    EXPECT_EQ(io::meshFormatFromPath("x.obj/"), std::nullopt);  // a folder
    EXPECT_EQ(io::meshFormatFromPath("x.gltf"), std::nullopt);  // the text glTF is not written
    for (MeshFormat f : ALL_FORMATS) EXPECT_EQ(io::meshFormatFromPath("egg" + std::string(io::meshFormatExtension(f))), f);
}


}  // namespace
