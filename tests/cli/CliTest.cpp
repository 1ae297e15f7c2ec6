// The command line through the real binary: bad input exits 2 with one line naming the option and
// leaves no file; good input writes files that independent readers (stb_image, tinyobjloader) open.
#include "support/BinaryTest.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <stb/stb_image.h>
#include <tiny_obj_loader.h>

namespace fs = std::filesystem;
using lightlab::test::run;

namespace {

class Cli : public lightlab::test::BinaryTest {};

struct BadInput {
    std::vector<std::string> args;
    std::string mentions;  // the option the message must name
    std::string polish;    // what the Polish message says, where the file gives it ("pl")
};

// The case's arguments in a test's name and message, not its bytes.
[[maybe_unused]] void PrintTo(const BadInput& c, std::ostream* out) {
    for (const std::string& a : c.args) *out << (&a == c.args.data() ? "" : " ") << a;
}

class CliBadInput : public Cli, public ::testing::WithParamInterface<BadInput> {};

}  // namespace

TEST_P(CliBadInput, ExitsTwoWithOneLineAndNoFile) {
    const BadInput& c = GetParam();
    std::vector<std::string> args = c.args;
    const lightlab::test::Result r = lightlab(args);
    EXPECT_EQ(r.status, 2) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line
    EXPECT_NE(r.err.find(c.mentions), std::string::npos) << r.err;
    EXPECT_EQ(r.err.rfind("lightlab: ", 0), 0u) << r.err;
    EXPECT_EQ(filesLeft(), 0u) << "a failed run left a file";
}

// The same in Polish (--lang pl): one line, exit 2, no file, the option named, the values the
// English message quotes quoted too, and the words translated.
TEST_P(CliBadInput, InPolishToo) {
    const BadInput& c = GetParam();
    const lightlab::test::Result english = lightlab(c.args);
    std::vector<std::string> args = c.args;
    args.insert(args.begin(), {"--lang", "pl"});
    const lightlab::test::Result r = lightlab(args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("lightlab: ", 0), 0u) << r.err;
    EXPECT_NE(r.err, english.err) << "not translated: " << r.err;
    const std::string option = c.mentions.substr(0, c.mentions.find(' '));
    if (option.rfind("-", 0) == 0) {
        EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
    }
    // The values it echoes: 'x' after a space, a bracket or a sign, before one (not "light 0's").
    const std::string& e = english.err;
    const auto opens = [&](std::size_t i) { return i == 0 || std::string_view(" (=,").find(e[i - 1]) != std::string_view::npos; };
    const auto closes = [&](std::size_t i) { return i + 1 >= e.size() || std::string_view(" \n),;:.?").find(e[i + 1]) != std::string_view::npos; };
    for (std::size_t open = e.find('\''); open != std::string::npos; open = e.find('\'', open + 1)) {
        if (!opens(open)) continue;
        std::size_t close = e.find('\'', open + 1);
        while (close != std::string::npos && !closes(close)) close = e.find('\'', close + 1);
        if (close == std::string::npos) break;
        const std::string value = e.substr(open, close - open + 1);
        EXPECT_NE(r.err.find(value), std::string::npos) << value << " is not in " << r.err;
        open = close;
    }
    if (!c.polish.empty()) {
        EXPECT_NE(r.err.find(c.polish), std::string::npos) << r.err;
    }
    EXPECT_EQ(filesLeft(), 0u) << "a failed run left a file";
}

// The bad inputs and what their messages must name: tests/cli/bad-input.json, which the web
// page's test (tests/web/web_test.py) reads too, as query parameters.
std::vector<BadInput> badInputs() {
    std::ifstream in(LIGHTLAB_SOURCE_DIR "/tests/cli/bad-input.json");
    std::vector<BadInput> out;
    for (const auto& entry : nlohmann::json::parse(in))
        out.push_back({entry.at("args").get<std::vector<std::string>>(), entry.at("mentions").get<std::string>(),
                       entry.value("pl", std::string())});
    return out;
}

INSTANTIATE_TEST_SUITE_P(
    Options, CliBadInput,
    ::testing::ValuesIn(badInputs()),
    [](const ::testing::TestParamInfo<BadInput>& info) {
        std::string name = std::to_string(info.index);
        for (const std::string& a : info.param.args)
            for (char ch : a) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
        return name;
    });

TEST_F(Cli, RenderWritesAPngOfTheAskedSize) {
    const auto r = lightlab({"render", "--width", "64", "--height", "48", "-o", "small.png"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find((mDir / "small.png").string()), std::string::npos) << r.out;  // it says where
    EXPECT_NE(r.out.find("64 x 48, stage diffuse, "), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("? / ?"), std::string::npos) << r.out;  // and which driver drew it
    int w = 0, h = 0, n = 0;
    unsigned char* pixels = stbi_load((mDir / "small.png").c_str(), &w, &h, &n, 3);
    ASSERT_NE(pixels, nullptr);
    EXPECT_EQ(w, 64);
    EXPECT_EQ(h, 48);
    EXPECT_EQ(pixels[0] + pixels[1] + pixels[2], 0);  // black background in the corner
    // The centre of the picture is the cube's green, from the lighting: no red, no blue.
    const unsigned char* centre = pixels + (24 * 64 + 32) * 3;
    EXPECT_EQ(centre[0], 0);
    EXPECT_GT(centre[1], 100);
    EXPECT_EQ(centre[2], 0);
    stbi_image_free(pixels);
    EXPECT_EQ(filesLeft(), 1u);  // no temporary file left beside it
}

TEST_F(Cli, RenderIntoAMissingFolderFailsAtOnceWithWhatToDo) {
    const auto r = lightlab({"render", "-o", "no/such/folder/x.png"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("-o: the folder 'no/such/folder' does not exist: create it first"), std::string::npos) << r.err;
    EXPECT_EQ(filesLeft(), 0u);
}

TEST_F(Cli, FailedRenderKeepsTheOldFile) {
    // A file that exists is replaced only by a complete new one.
    ASSERT_EQ(lightlab({"render", "--width", "32", "--height", "32", "-o", "keep.png"}).status, 0);
    const auto before = fs::file_size(mDir / "keep.png");
    EXPECT_EQ(lightlab({"render", "--width", "0", "-o", "keep.png"}).status, 2);
    EXPECT_EQ(fs::file_size(mDir / "keep.png"), before);
}

TEST_F(Cli, ExportWritesAnObjThatTinyobjloaderReads) {
    const auto r = lightlab({"export", "--object", "ellipsoid", "--stacks", "20", "--slices", "12", "--normals", "smooth",
                             "-o", "egg.obj"});
    ASSERT_EQ(r.status, 0) << r.err;
    tinyobj::ObjReader reader;
    ASSERT_TRUE(reader.ParseFromFile((mDir / "egg.obj").string())) << reader.Error();
    const auto& attrib = reader.GetAttrib();
    ASSERT_EQ(reader.GetShapes().size(), 1u);
    const auto& shape = reader.GetShapes()[0];
    EXPECT_EQ(attrib.vertices.size() / 3, std::size_t(21 * 13));
    EXPECT_EQ(attrib.normals.size() / 3, std::size_t(21 * 13));
    EXPECT_EQ(attrib.colors.size() / 3, std::size_t(21 * 13));
    EXPECT_EQ(shape.mesh.num_face_vertices.size(), std::size_t(2 * 12 * 19));
    for (std::size_t i = 0; i < attrib.normals.size(); i += 3) {
        const double len = std::hypot(attrib.normals[i], attrib.normals[i + 1], attrib.normals[i + 2]);
        ASSERT_NEAR(len, 1.0, 1e-6);
    }
    for (std::size_t i = 0; i < attrib.vertices.size(); i += 3) {
        const double x = attrib.vertices[i], y = attrib.vertices[i + 1], z = attrib.vertices[i + 2];
        ASSERT_NEAR(x * x / (1.3 * 1.3) + (y * y + z * z) / (0.7 * 0.7), 1.0, 1e-5);  // on MakeEgg's ellipsoid
    }
}

TEST_F(Cli, ExportWritesEveryFormatByItsExtension) {
    // 20 stacks x 16 slices: 2 * 16 * 19 = 608 triangles; binary STL is 84 + 50 bytes a triangle.
    for (const char* name : {"egg.obj", "egg.ply", "egg.stl", "egg.glb", "EGG.STL"}) {
        const auto r = lightlab({"export", "--object", "pisanka", "--pattern", "hutsul", "--stacks", "20", "--slices", "16",
                                 "--scale", "10", "-o", name});
        ASSERT_EQ(r.status, 0) << name << ": " << r.err;
        EXPECT_NE(r.out.find("608 triangles, scaled by 10"), std::string::npos) << r.out;
        ASSERT_TRUE(fs::exists(mDir / name)) << name;
        if (std::string(name).ends_with(".stl") || std::string(name).ends_with(".STL")) {
            EXPECT_EQ(fs::file_size(mDir / name), 84u + 50u * 608u);
        }
    }
    EXPECT_EQ(filesLeft(), 5u);  // and no temporary files
}

TEST_F(Cli, ExportOfTheCubeHasTwelveTriangles) {
    const auto r = lightlab({"export", "-o", "cube.obj"});
    ASSERT_EQ(r.status, 0) << r.err;
    tinyobj::ObjReader reader;
    ASSERT_TRUE(reader.ParseFromFile((mDir / "cube.obj").string()));
    EXPECT_EQ(reader.GetShapes()[0].mesh.num_face_vertices.size(), 12u);
    EXPECT_EQ(reader.GetAttrib().vertices.size() / 3, 24u);
}

TEST_F(Cli, ProbeExplainsAPixelAndAgreesWithTheRender) {
    const auto r = lightlab({"probe", "--rotate-y", "30", "--at", "400,250", "--no-axes"});
    ASSERT_EQ(r.status, 0) << r.err;
    // The cube's top face, straight under the light: A_d = 1, C_f = (0, 1.5, 0) clamped to green.
    EXPECT_NE(r.out.find("world (normal matrix) (0.000, 1.000, 0.000)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("A_d               max(0, dot(n, -L)) = 1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("reference, 8-bit  (0, 255, 0)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("rendered          (0, 255, 0)  (within 3/255 of the reference)"), std::string::npos) << r.out;
    EXPECT_EQ(filesLeft(), 0u);  // it writes nothing
    const auto miss = lightlab({"probe", "--at", "5,5"});
    ASSERT_EQ(miss.status, 0);
    EXPECT_NE(miss.out.find("misses the object"), std::string::npos) << miss.out;
}

TEST_F(Cli, HelpAndVersionExitZero) {
    const auto help = lightlab({"--help"});
    EXPECT_EQ(help.status, 0);
    for (const char* option : {"--stage", "--object", "--ambient", "--light-color", "--light-dir", "--object-color",
                               "--rotate-x", "--rotate-y", "--egg-a", "--egg-b", "--stacks", "--slices", "--normals",
                               "--two-sided", "--no-axes", "--width", "--height", "--zoom", "--pattern", "--egg-preset", "--at",
                               "render", "export", "probe"})
        EXPECT_NE(help.out.find(option), std::string::npos) << option;
    EXPECT_EQ(lightlab({"--version"}).status, 0);
}

TEST_F(Cli, WindowWithoutADisplayExitsOneWithAHint) {
    // No DISPLAY in the child: the window cannot open, and the message says what to do instead.
    const char* display = std::getenv("DISPLAY");
    const std::string saved = display ? display : "";
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    const auto r = lightlab({"view"});
    if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("lightlab render"), std::string::npos) << r.err;
}
