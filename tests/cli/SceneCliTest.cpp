// Scene files through the real binary: --save-scene then --scene draws the same picture for every
// stage; options given with --scene override it (a stage brings its own lights, a preset its egg);
// a bad scene file is one line, exit 2, and no picture.
#include "support/BinaryTest.h"

#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace {

using lightlab::test::slurp;

class SceneCli : public lightlab::test::BinaryTest {
protected:
    std::string render(std::vector<std::string> args, const std::string& out) {
        args.insert(args.begin(), "render");
        args.insert(args.end(), {"--width", "160", "--height", "120", "-o", out});
        const auto r = lightlab(args);
        EXPECT_EQ(r.status, 0) << r.err;
        return slurp(mDir / out);
    }
    void write(const std::string& name, const std::string& text) { std::ofstream(mDir / name) << text; }
};

TEST_F(SceneCli, ASavedSceneDrawsThePictureAgain) {
    const std::vector<std::vector<std::string>> scenes = {
        {"--stage", "specular", "--rotate-x", "15", "--rotate-y", "25"},
        {"--stage", "point", "--attenuation", "1,0,1.5"},
        {"--stage", "spot", "--spot-angles", "8,30", "--gamma", "2.2"},
        {"--stage", "lights", "--shading", "vertex", "--specular-model", "blinn-phong", "--eye", "6,4,5"},
        {"--stage", "pisanka", "--pattern", "hutsul", "--egg-preset", "pear", "--terms", "diffuse,specular"},
        {"--object", "ellipsoid", "--egg-a", "0.9", "--normals", "smooth", "--background", "1,1,1", "--two-sided"},
    };
    for (const auto& options : scenes) {
        std::vector<std::string> save = options;
        save.insert(save.end(), {"--save-scene", "scene.toml"});
        const std::string picture = render(save, "a.png");
        ASSERT_FALSE(picture.empty());
        EXPECT_EQ(render({"--scene", "scene.toml"}, "b.png"), picture) << options[1] << "\n" << slurp(mDir / "scene.toml");
    }
}

TEST_F(SceneCli, OptionsOverrideTheScene) {
    render({"--stage", "lights", "--save-scene", "lights.toml"}, "a.png");
    // One option changes one thing...
    EXPECT_EQ(render({"--scene", "lights.toml", "--rotate-y", "40"}, "b.png"),
              render({"--stage", "lights", "--rotate-y", "40"}, "c.png"));
    // ... and a stage given brings its own lights, as without the file.
    EXPECT_EQ(render({"--scene", "lights.toml", "--stage", "spot"}, "d.png"), render({"--stage", "spot"}, "e.png"));
    // An egg preset brings its sizes; another length scales it.
    render({"--object", "universal-egg", "--egg-preset", "hen", "--save-scene", "hen.toml"}, "f.png");
    EXPECT_EQ(render({"--scene", "hen.toml", "--egg-length", "1.5"}, "g.png"),
              render({"--object", "universal-egg", "--egg-preset", "hen", "--egg-length", "1.5"}, "h.png"));
    EXPECT_EQ(render({"--scene", "hen.toml", "--egg-preset", "ostrich"}, "i.png"),
              render({"--object", "universal-egg", "--egg-preset", "ostrich"}, "j.png"));
}

TEST_F(SceneCli, ABadSceneIsOneLineExitTwoAndNoPicture) {
    write("bad.toml", "stage = \"spot\"\n[[light]]\ntype = \"point\"\ncolor = [1, 0, 0]\n");
    const auto r = lightlab({"render", "--scene", "bad.toml", "-o", "x.png"});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "lightlab: bad.toml:2:1: light 0 (point): 'position' is missing: a point light needs it (P_i (point "
                     "and spot, required))\n");
    EXPECT_FALSE(std::filesystem::exists(mDir / "x.png"));
    // A byte-order mark is no error; a float where an integer belongs is.
    write("bom.toml", "\xEF\xBB\xBFwidth = 64\n");
    EXPECT_EQ(lightlab({"render", "--scene", "bom.toml", "-o", "x.png"}).status, 0);
    write("float.toml", "stacks = 50.0\n");
    const auto f = lightlab({"render", "--scene", "float.toml", "-o", "y.png"});
    EXPECT_EQ(f.status, 2);
    EXPECT_EQ(f.err, "lightlab: float.toml:1:10: stacks must be an integer in [3, 4096], got 50\n");
    // A value that is no float of its range once stored: refused, not drawn as 0.
    const auto e = lightlab({"render", "--eye", "1e-50,0,0", "-o", "z.png"});
    EXPECT_EQ(e.status, 2);
    EXPECT_NE(e.err.find("--eye must be X,Y,Z, three numbers in [-50, 50], not all zero"), std::string::npos) << e.err;
    // --save-scene is checked with the options, before anything is drawn.
    std::filesystem::create_directory(mDir / "dir.toml");
    const auto s = lightlab({"render", "--save-scene", "dir.toml", "-o", "w.png"});
    EXPECT_EQ(s.status, 2);
    EXPECT_FALSE(std::filesystem::exists(mDir / "w.png"));
}

}  // namespace
