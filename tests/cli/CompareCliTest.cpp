// --compare through the real binary: each half of the picture is, below the label band, exactly a
// picture of half the width with that side's value (read back with stb_image); the band differs;
// bad comparisons are one line and exit 2, with no picture.
#include "support/BinaryTest.h"

#include <fstream>
#include <gtest/gtest.h>
#include <stb_image.h>
#include <string>
#include <vector>

namespace {

struct Picture {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
    // The pixels of columns [x0, x0 + w) in rows [y0, height).
    std::vector<unsigned char> block(int x0, int w, int y0) const {
        std::vector<unsigned char> out;
        for (int y = y0; y < height; ++y)
            out.insert(out.end(), rgb.begin() + (std::ptrdiff_t(y) * width + x0) * 3,
                       rgb.begin() + (std::ptrdiff_t(y) * width + x0 + w) * 3);
        return out;
    }
};

class CompareCli : public lightlab::test::BinaryTest {
protected:
    Picture render(std::vector<std::string> args, int width) {
        args.insert(args.begin(), "render");
        args.insert(args.end(), {"--width", std::to_string(width), "--height", "150", "-o", "p.png"});
        const auto r = lightlab(args);
        EXPECT_EQ(r.status, 0) << r.err;
        Picture p;
        int n = 0;
        unsigned char* data = stbi_load((mDir / "p.png").c_str(), &p.width, &p.height, &n, 3);
        if (!data) return p;
        p.rgb.assign(data, data + std::size_t(p.width) * std::size_t(p.height) * 3);
        stbi_image_free(data);
        return p;
    }
};

constexpr int BAND = 19;  // the label band of a 150-pixel-high picture: 13-pixel text, 3 above and below

TEST_F(CompareCli, EachHalfIsThePictureOfItsValueBelowTheLabels) {
    struct Case {
        std::vector<std::string> scene;
        std::string name, a, b;
    };
    const std::vector<Case> cases = {
        {{"--stage", "specular", "--object", "ellipsoid", "--stacks", "8", "--slices", "8", "--normals", "smooth"},
         "shading", "vertex", "fragment"},
        {{"--stage", "specular"}, "specular-model", "phong", "blinn-phong"},
        {{"--stage", "ellipsoid"}, "normals", "flat", "smooth"},
        {{"--stage", "ellipsoid", "--normals", "smooth"}, "gamma", "1", "2.2"},
        {{"--stage", "point"}, "attenuation", "1,0,0", "1,0,1.5"},  // values with commas of their own
    };
    for (const Case& c : cases)
        for (int width : {200, 201}) {  // an odd width: the right half is one pixel wider
            std::vector<std::string> args = c.scene;
            args.insert(args.end(), {"--compare", c.name + "=" + c.a + "," + c.b});
            const Picture both = render(args, width);
            ASSERT_EQ(both.width, width);
            for (bool right : {false, true}) {
                std::vector<std::string> single = c.scene;
                single.insert(single.end(), {"--" + c.name, right ? c.b : c.a});
                const int half = right ? width - width / 2 : width / 2;
                const Picture alone = render(single, half);
                EXPECT_EQ(both.block(right ? width / 2 : 0, half, BAND), alone.block(0, half, BAND))
                    << c.name << (right ? " right " : " left ") << "half of " << width;
                EXPECT_NE(both.block(right ? width / 2 : 0, half, 0), alone.block(0, half, 0))
                    << c.name << ": no label band";
            }
        }
}

// A scene file keeps the comparison (`compare = "NAME=A|B"`): --save-scene then --scene draws the
// same split picture; a bad one in a file is named with its place.
TEST_F(CompareCli, ASceneFileKeepsTheComparison) {
    const Picture both = render({"--stage", "point", "--compare", "attenuation=1,0,0,1,0,1.5", "--save-scene", "s.toml"}, 200);
    ASSERT_EQ(both.width, 200);
    EXPECT_NE(lightlab::test::slurp(mDir / "s.toml").find("compare = \"attenuation=1,0,0|1,0,1.5\""), std::string::npos);
    const Picture again = render({"--scene", "s.toml"}, 200);
    EXPECT_EQ(again.rgb, both.rgb);
    std::ofstream(mDir / "bad.toml") << "stage = \"specular\"\ncompare = \"shading=pixel,vertex\"\n";
    const auto r = lightlab({"render", "--scene", "bad.toml", "-o", "bad.png"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("bad.toml:2:1: compare must be shading=A,B"), std::string::npos) << r.err;
    const auto e = lightlab({"export", "--scene", "s.toml", "-o", "s.obj"});
    EXPECT_EQ(e.status, 0) << e.err;
    EXPECT_NE(e.err.find("compare changes nothing here"), std::string::npos) << e.err;
}

TEST_F(CompareCli, BadComparisonsAreOneLine) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"shading", "--compare must be NAME=A,B"},
        {"glow=1,2", "--compare knows no parameter 'glow'"},
        {"shadng=vertex,fragment", "--compare knows no parameter 'shadng' (did you mean shading?)"},
        {"shading=vertex", "--compare must be shading=A,B with A and B values of --shading"},
        {"gamma=1,9", "--compare must be gamma=A,B"},
        {"terms=ambient,diffuse,specular", "--compare is ambiguous"},
        {"pattern=hutsul,lemko", "--compare cannot compare pattern"},
        {"egg-shift=0.1,1.4", "--compare egg-shift=1.4: must be a number in [0, L/2) = [0, 1.3)"},
    };
    for (const auto& [value, message] : cases) {
        const auto r = lightlab({"render", "--compare", value, "-o", "bad.png"});
        EXPECT_EQ(r.status, 2) << value;
        EXPECT_NE(r.err.find(message), std::string::npos) << value << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(std::filesystem::exists(mDir / "bad.png"));
    }
    const auto terms = lightlab({"render", "--compare", "terms=ambient|diffuse,specular", "-o", "t.png"});
    EXPECT_EQ(terms.status, 0) << terms.err;  // '|' settles it
    const auto probe = lightlab({"probe", "--compare", "gamma=1,2"});
    EXPECT_EQ(probe.status, 2);
}

}  // namespace
