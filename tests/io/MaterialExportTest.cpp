// MATERIALS.md's colours in the mesh files: an OBJ's .mtl beside it and a GLB's material, read back
// by assimp (an independent reader), and the GLB's JSON as glTF 2.0 writes a material.
#include "core/Shapes.h"
#include "io/MeshFile.h"

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

using namespace lightlab;
namespace fs = std::filesystem;

namespace {

io::MeshMaterial gold() {
    io::MeshMaterial m;
    m.name = "gold";
    m.ambient = {0.24725f, 0.1995f, 0.0745f};
    m.diffuse = {0.75164f, 0.60648f, 0.22648f};
    m.specular = {0.628281f, 0.555802f, 0.366065f};
    m.emission = {0.1f, 0.05f, 0.0f};
    m.shininess = 51.2f;
    return m;
}

void expectColour(const aiMaterial* m, const char* key, unsigned type, unsigned index, glm::vec3 wanted) {
    aiColor3D c;
    ASSERT_EQ(m->Get(key, type, index, c), AI_SUCCESS) << key;
    EXPECT_NEAR(c.r, wanted.r, 1e-6f) << key;
    EXPECT_NEAR(c.g, wanted.g, 1e-6f) << key;
    EXPECT_NEAR(c.b, wanted.b, 1e-6f) << key;
}

}  // namespace

TEST(MaterialExport, ObjWritesItsMtlBesideAndAssimpReadsIt) {
    const fs::path dir = fs::temp_directory_path() / ("lightlab-mtl-" + std::to_string(getpid()));
    fs::create_directories(dir);
    const io::MeshMaterial material = gold();
    io::MeshFileOptions options;
    options.material = &material;
    io::writeMesh(dir / "egg.obj", core::makeCube({1, 1, 1}), io::MeshFormat::Obj, options);
    ASSERT_TRUE(fs::exists(dir / "egg.mtl"));
    EXPECT_EQ(io::materialLibraryPath(dir / "egg.obj"), dir / "egg.mtl");

    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile((dir / "egg.obj").string(), 0);
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    ASSERT_GE(scene->mNumMeshes, 1u);
    const aiMaterial* m = scene->mMaterials[scene->mMeshes[0]->mMaterialIndex];
    aiString name;
    ASSERT_EQ(m->Get(AI_MATKEY_NAME, name), AI_SUCCESS);
    EXPECT_STREQ(name.C_Str(), "gold");
    expectColour(m, AI_MATKEY_COLOR_AMBIENT, material.ambient);
    expectColour(m, AI_MATKEY_COLOR_DIFFUSE, material.diffuse);
    expectColour(m, AI_MATKEY_COLOR_SPECULAR, material.specular);
    expectColour(m, AI_MATKEY_COLOR_EMISSIVE, material.emission);
    float shininess = 0.0f;
    ASSERT_EQ(m->Get(AI_MATKEY_SHININESS, shininess), AI_SUCCESS);
    EXPECT_FLOAT_EQ(shininess, 51.2f);

    // Without a material: no mtllib, no .mtl.
    io::writeMesh(dir / "plain.obj", core::makeCube({1, 1, 1}), io::MeshFormat::Obj);
    EXPECT_FALSE(fs::exists(dir / "plain.mtl"));
    std::ifstream plain(dir / "plain.obj");
    const std::string text((std::istreambuf_iterator<char>(plain)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.find("mtllib"), std::string::npos);
    fs::remove_all(dir);
}

TEST(MaterialExport, GlbCarriesTheColoursInItsMaterial) {
    const fs::path file = fs::temp_directory_path() / ("lightlab-material-" + std::to_string(getpid()) + ".glb");
    const io::MeshMaterial material = gold();
    io::MeshFileOptions options;
    options.material = &material;
    io::writeMesh(file, core::makeCube({0, 1, 0}), io::MeshFormat::Glb, options);

    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::uint32_t jsonLength = 0;
    std::memcpy(&jsonLength, bytes.data() + 12, 4);
    const nlohmann::json gltf = nlohmann::json::parse(std::string(bytes.data() + 20, jsonLength));
    const auto& m = gltf["materials"][0];
    EXPECT_EQ(m["name"], "gold");
    for (int k = 0; k < 3; ++k) {
        EXPECT_FLOAT_EQ(float(m["pbrMetallicRoughness"]["baseColorFactor"][k]), material.diffuse[k]);
        EXPECT_FLOAT_EQ(float(m["emissiveFactor"][k]), material.emission[k]);
        EXPECT_FLOAT_EQ(float(m["extensions"]["KHR_materials_specular"]["specularColorFactor"][k]), material.specular[k]);
    }
    EXPECT_EQ(m["pbrMetallicRoughness"]["baseColorFactor"][3], 1);
    EXPECT_EQ(gltf["extensionsUsed"][0], "KHR_materials_specular");

    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(file.string(), 0);
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    const aiMaterial* read = scene->mMaterials[scene->mMeshes[0]->mMaterialIndex];
    aiColor4D base;
    ASSERT_EQ(read->Get(AI_MATKEY_BASE_COLOR, base), AI_SUCCESS);
    EXPECT_NEAR(base.r, material.diffuse.r, 1e-6f);
    EXPECT_NEAR(base.b, material.diffuse.b, 1e-6f);
    expectColour(read, AI_MATKEY_COLOR_EMISSIVE, material.emission);
    // The vertex colours are white: the material's factor is the diffuse colour, not C_m times it.
    ASSERT_TRUE(scene->mMeshes[0]->HasVertexColors(0));
    EXPECT_EQ(scene->mMeshes[0]->mColors[0][0].g, 1.0f);
    EXPECT_EQ(scene->mMeshes[0]->mColors[0][0].r, 1.0f);
    fs::remove(file);
}

TEST(MaterialExport, MapsAreWrittenBesideTheObjAndInsideTheGlb) {
    const fs::path dir = fs::temp_directory_path() / ("lightlab-maps-" + std::to_string(getpid()));
    fs::create_directories(dir);
    core::Image grid(4, 2);
    for (std::size_t i = 0; i < grid.pixels.size(); ++i) grid.pixels[i] = std::uint8_t(i * 7);
    io::MeshMaterial material = gold();
    material.diffuseMap = &grid;
    material.specularMap = &grid;
    material.repeat = {2.0f, 3.0f};
    io::MeshFileOptions options;
    options.material = &material;
    const core::Mesh cube = core::makeCube({1, 1, 1});
    io::writeMesh(dir / "cube.obj", cube, io::MeshFormat::Obj, options);
    EXPECT_TRUE(fs::exists(dir / "cube-diffuse.png"));
    EXPECT_TRUE(fs::exists(dir / "cube-specular.png"));
    EXPECT_FALSE(fs::exists(dir / "cube-emission.png"));

    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile((dir / "cube.obj").string(), 0);
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    const aiMaterial* m = scene->mMaterials[scene->mMeshes[0]->mMaterialIndex];
    aiString path;
    ASSERT_EQ(m->GetTexture(aiTextureType_DIFFUSE, 0, &path), AI_SUCCESS);
    EXPECT_STREQ(path.C_Str(), "cube-diffuse.png");
    ASSERT_EQ(m->GetTexture(aiTextureType_SPECULAR, 0, &path), AI_SUCCESS);
    EXPECT_STREQ(path.C_Str(), "cube-specular.png");
    // OBJ's v points up: vt = (u * repeat_u, 1 - v * repeat_v) of MATERIALS.md's coordinates.
    const aiMesh* read = scene->mMeshes[0];
    ASSERT_TRUE(read->HasTextureCoords(0));
    for (unsigned i = 0; i < read->mNumVertices; ++i) {
        const aiVector3D p = read->mVertices[i];
        const aiVector3D n = read->mNormals[i];
        const glm::vec2 uv = core::cubeTextureCoordinates({p.x, p.y, p.z}, {n.x, n.y, n.z});
        EXPECT_NEAR(read->mTextureCoords[0][i].x, 2.0f * uv.x, 1e-6f) << i;
        EXPECT_NEAR(read->mTextureCoords[0][i].y, 1.0f - 3.0f * uv.y, 1e-6f) << i;
    }

    // The GLB: the diffuse map as the base colour texture, its sampler mipmapped and repeating.
    options.texture = &grid;
    io::writeMesh(dir / "cube.glb", cube, io::MeshFormat::Glb, options);
    Assimp::Importer glbImporter;
    const aiScene* glb = glbImporter.ReadFile((dir / "cube.glb").string(), 0);
    ASSERT_NE(glb, nullptr) << glbImporter.GetErrorString();
    EXPECT_EQ(glb->mNumTextures, 1u);
    ASSERT_TRUE(glb->mMeshes[0]->HasTextureCoords(0));
    std::ifstream in(dir / "cube.glb", std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::uint32_t jsonLength = 0;
    std::memcpy(&jsonLength, bytes.data() + 12, 4);
    const nlohmann::json gltf = nlohmann::json::parse(std::string(bytes.data() + 20, jsonLength));
    EXPECT_EQ(gltf["samplers"][0]["minFilter"], 9987);
    EXPECT_EQ(gltf["samplers"][0]["wrapT"], 10497);
    fs::remove_all(dir);
}
