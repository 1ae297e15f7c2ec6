// The measured eggs through the binary: `lightlab eggs` (its columns, search, sort and CSV), and
// `export --real-size` read back by assimp at the species' average length in millimetres.
#include "core/Species.h"
#include "support/BinaryTest.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>
#include <sstream>

namespace {

class Eggs : public lightlab::test::BinaryTest {};

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) out.push_back(f);
    return out;
}

}  // namespace

TEST_F(Eggs, SearchPrintsTheMatchingRowsWithEveryColumn) {
    const auto r = lightlab({"eggs", "--search", "uria"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), 4u) << r.out;  // the header, Uria aalge, Uria lomvia, the count
    for (const char* column : {"name", "family", "length mm", "breadth mm", "asymmetry", "ellipticity", "eggs", "volume cm3"})
        EXPECT_NE(out[0].find(column), std::string::npos) << column;
    EXPECT_EQ(out[1].rfind("Uria aalge", 0), 0u) << out[1];
    const lightlab::core::Species& uria = *lightlab::core::findSpecies("Uria aalge");
    for (const char* value : {"Alcidae", "81.7", "0.4502", "0.6791", "33"}) EXPECT_NE(out[1].find(value), std::string::npos) << value;
    char volume[32];
    std::snprintf(volume, sizeof volume, "%.2f", uria.volumeCm3());
    EXPECT_NE(out[1].find(volume), std::string::npos) << out[1];
    EXPECT_EQ(out[2].rfind("Uria lomvia", 0), 0u);
    EXPECT_EQ(out[3].rfind("2 of 1400 species", 0), 0u) << out[3];
    // A search is by name, museum name, family or order, without case.
    EXPECT_EQ(lines(lightlab({"eggs", "--search", "STRUTHIONIDAE"}).out).size(), 3u);
    // Nothing found: exit 1, one line with the nearest names.
    const auto none = lightlab({"eggs", "--search", "uriaa"});
    EXPECT_EQ(none.status, 1);
    EXPECT_NE(none.err.find("no species of the table matches 'uriaa' (the nearest names: Uria aalge"), std::string::npos)
        << none.err;
}

TEST_F(Eggs, EveryColumnSortsAndCsvHasEveryRow) {
    const auto all = lightlab({"eggs", "--format", "csv"});
    ASSERT_EQ(all.status, 0) << all.err;
    const auto rows = lines(all.out);
    ASSERT_EQ(rows.size(), 1401u);
    EXPECT_EQ(rows[0], "name,museum_name,order,family,length_mm,breadth_mm,asymmetry,ellipticity,eggs,volume_cm3");
    const std::vector<std::pair<std::string, int>> columns = {{"name", 0},      {"family", 3},      {"length", 4},
                                                              {"breadth", 5},   {"asymmetry", 6},   {"ellipticity", 7},
                                                              {"eggs", 8},      {"volume", 9}};
    for (const auto& [column, index] : columns) {
        const auto r = lightlab({"eggs", "--sort", column, "--format", "csv"});
        ASSERT_EQ(r.status, 0) << r.err;
        const auto sorted = lines(r.out);
        ASSERT_EQ(sorted.size(), 1401u) << column;
        for (std::size_t i = 2; i < sorted.size(); ++i) {
            const std::string a = fields(sorted[i - 1])[std::size_t(index)], b = fields(sorted[i])[std::size_t(index)];
            if (index <= 3) {
                std::string la = a, lb = b;
                for (char& c : la) c = char(std::tolower(static_cast<unsigned char>(c)));
                for (char& c : lb) c = char(std::tolower(static_cast<unsigned char>(c)));
                ASSERT_LE(index == 3 ? a : la, index == 3 ? b : lb) << column << " row " << i;
            } else {
                ASSERT_LE(std::strtod(a.c_str(), nullptr), std::strtod(b.c_str(), nullptr)) << column << " row " << i;
            }
        }
    }
}

TEST_F(Eggs, RealSizeExportIsTheSpeciesLengthInMillimetres) {
    const auto r = lightlab({"export", "--object", "universal-egg", "--egg-preset", "hen", "--real-size", "-o", "hen.stl"});
    ASSERT_EQ(r.status, 0) << r.err;
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile((mDir / "hen.stl").string(), aiProcess_JoinIdenticalVertices);
    ASSERT_TRUE(scene && scene->mNumMeshes == 1) << importer.GetErrorString();
    const aiMesh* mesh = scene->mMeshes[0];
    float lo = 1e9f, hi = -1e9f, across = 0.0f;
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
        lo = std::min(lo, mesh->mVertices[i].x);
        hi = std::max(hi, mesh->mVertices[i].x);
        across = std::max(across, 2.0f * std::hypot(mesh->mVertices[i].y, mesh->mVertices[i].z));
    }
    const lightlab::core::Species& hen = *lightlab::core::findSpecies("Gallus gallus");
    EXPECT_NEAR(hi - lo, hen.lengthMm(), 1e-3);  // 54.19 mm, the table's 5.4190 cm
    EXPECT_NEAR(across, hen.breadthMm(), 0.01 * hen.breadthMm());
    // --egg-species and another length: still the species' length.
    const auto r2 = lightlab({"export", "--object", "pisanka", "--egg-species", "uria aalge", "--egg-length", "1",
                              "--real-size", "-o", "uria.stl"});
    ASSERT_EQ(r2.status, 0) << r2.err;
    const aiScene* uria = importer.ReadFile((mDir / "uria.stl").string(), 0);
    ASSERT_TRUE(uria) << importer.GetErrorString();
    lo = 1e9f, hi = -1e9f;
    for (unsigned i = 0; i < uria->mMeshes[0]->mNumVertices; ++i) {
        lo = std::min(lo, uria->mMeshes[0]->mVertices[i].x);
        hi = std::max(hi, uria->mMeshes[0]->mVertices[i].x);
    }
    EXPECT_NEAR(hi - lo, 81.741, 1e-3);
}
