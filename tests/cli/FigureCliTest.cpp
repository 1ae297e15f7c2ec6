// `lightlab render`'s figures through the real binary, read back by independent readers
// (stb_image for PNG, Pillow for GIF and WebP): a transparent background, the vectors of the
// equations at a pixel and the lights' gizmos drawn over the picture, and turntables whose every
// frame is `render --rotate-y` at its angle.
#include "support/BinaryTest.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <set>
#include <stb/stb_image.h>
#include <string>
#include <tuple>
#include <vector>

namespace {

// A PNG read back as 8-bit RGBA (whatever its channels), rows top to bottom.
struct Picture {
    int width = 0, height = 0, channels = 0;
    std::vector<unsigned char> rgba;
    std::array<int, 4> at(int x, int y) const {
        const unsigned char* p = rgba.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
        return {p[0], p[1], p[2], p[3]};
    }
};

Picture load(const std::filesystem::path& path) {
    Picture p;
    unsigned char* pixels = stbi_load(path.c_str(), &p.width, &p.height, &p.channels, 4);
    if (!pixels) return p;
    p.rgba.assign(pixels, pixels + std::size_t(p.width) * std::size_t(p.height) * 4);
    stbi_image_free(pixels);
    return p;
}

class FigureCli : public lightlab::test::BinaryTest {};

}  // namespace

TEST_F(FigureCli, TransparentBackgroundIsClearWhereNothingIsDrawnAndEdgesKeepTheirColour) {
    const auto r = lightlab({"render", "--background", "transparent", "--samples", "4", "--no-axes", "--rotate-y", "30",
                             "-o", "clear.png"});
    ASSERT_EQ(r.status, 0) << r.err;
    const Picture p = load(mDir / "clear.png");
    ASSERT_EQ(p.channels, 4) << "a PNG with an alpha channel";
    EXPECT_EQ(p.at(0, 0)[3], 0);
    EXPECT_EQ(p.at(p.width - 1, p.height - 1)[3], 0);
    EXPECT_EQ(p.at(p.width / 2, p.height / 2)[3], 255);  // the cube
    int clear = 0, opaque = 0, partial = 0;
    for (int y = 1; y < p.height - 1; ++y)
        for (int x = 1; x < p.width - 1; ++x) {
            const auto c = p.at(x, y);
            if (c[3] == 0) {
                EXPECT_EQ(c[0] + c[1] + c[2], 0) << x << "," << y;
                ++clear;
            } else if (c[3] == 255) {
                ++opaque;
            } else {
                ++partial;
                // Straight alpha: a silhouette pixel half covered has the face's colour, not a
                // colour darkened by its coverage (the green of the cube's faces is >= 127 here).
                if (c[3] >= 64) {
                    EXPECT_GE(c[1], 110) << "edge pixel " << x << "," << y << " alpha " << c[3];
                }
            }
        }
    EXPECT_GT(clear, 300000);
    EXPECT_GT(opaque, 30000);
    EXPECT_GT(partial, 300) << "multisampled silhouettes blend into the clear background";
    // Without samples, nothing is partly clear.
    ASSERT_EQ(lightlab({"render", "--background", "transparent", "-o", "hard.png"}).status, 0);
    const Picture hard = load(mDir / "hard.png");
    std::set<int> alphas;
    for (std::size_t i = 3; i < hard.rgba.size(); i += 4) alphas.insert(hard.rgba[i]);
    EXPECT_EQ(alphas, (std::set<int>{0, 255}));
}

TEST_F(FigureCli, ShowVectorsDrawsTheArrowsAtThePixelAndPrintsWhatProbePrintsThere) {
    const std::vector<std::string> scene{"--stage", "specular", "--rotate-y", "30", "--light-dir", "-1,-1,-0.5"};
    std::vector<std::string> args{"render"};
    args.insert(args.end(), scene.begin(), scene.end());
    for (const char* a : {"--show-vectors", "400,250", "-o", "vectors.png"}) args.emplace_back(a);
    const auto r = lightlab(args);
    ASSERT_EQ(r.status, 0) << r.err;
    std::vector<std::string> probeArgs{"probe"};
    probeArgs.insert(probeArgs.end(), scene.begin(), scene.end());
    probeArgs.emplace_back("--at");
    probeArgs.emplace_back("400,250");
    const auto probe = lightlab(probeArgs);
    ASSERT_EQ(probe.status, 0) << probe.err;
    // The render's first line says where it wrote; the rest is exactly the probe's.
    ASSERT_NE(r.out.find('\n'), std::string::npos);
    EXPECT_EQ(r.out.substr(r.out.find('\n') + 1), probe.out);
    EXPECT_NE(probe.out.find("pixel (400, 250)"), std::string::npos) << probe.out;

    args = {"render"};
    args.insert(args.end(), scene.begin(), scene.end());
    args.emplace_back("-o");
    args.emplace_back("plain.png");
    ASSERT_EQ(lightlab(args).status, 0);
    const Picture figure = load(mDir / "vectors.png"), plain = load(mDir / "plain.png");
    // n yellow, v cyan, r magenta and l the light's white, within 60 pixels of the probed point,
    // where the plain picture has none of them.
    const std::array<std::array<int, 3>, 4> colours{{{255, 255, 0}, {0, 255, 255}, {255, 0, 255}, {255, 255, 255}}};
    for (const auto& want : colours) {
        int inFigure = 0, inPlain = 0;
        for (int y = 190; y <= 310; ++y)
            for (int x = 340; x <= 460; ++x) {
                const auto f = figure.at(x, y), p = plain.at(x, y);
                inFigure += f[0] == want[0] && f[1] == want[1] && f[2] == want[2];
                inPlain += p[0] == want[0] && p[1] == want[1] && p[2] == want[2];
            }
        EXPECT_GT(inFigure, 8) << want[0] << "," << want[1] << "," << want[2];
        EXPECT_EQ(inPlain, 0) << want[0] << "," << want[1] << "," << want[2];
    }
    // Off the point, the figure is the picture.
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 100; ++x) ASSERT_EQ(figure.at(x, y), plain.at(x, y)) << x << "," << y;
}

TEST_F(FigureCli, GizmosDrawTheLightsInTheirColour) {
    // On grey, so that the black outline shows against the background too.
    ASSERT_EQ(lightlab({"render", "--stage", "point", "--light-color", "1,0.5,0", "--background", "0.3,0.3,0.3", "--gizmos",
                        "-o", "g.png"})
                  .status,
              0);
    ASSERT_EQ(lightlab({"render", "--stage", "point", "--light-color", "1,0.5,0", "--background", "0.3,0.3,0.3", "-o", "p.png"})
                  .status,
              0);
    const Picture g = load(mDir / "g.png"), p = load(mDir / "p.png");
    int coloured = 0, outline = 0;
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x)
            if (g.at(x, y) != p.at(x, y)) {
                // The light's colour (0.5 is 127 or 128 in 8 bits), or the lines' black outline.
                const auto c = g.at(x, y);
                const bool light = c[0] == 255 && std::abs(c[1] - 128) <= 1 && c[2] == 0, black = c[0] + c[1] + c[2] == 0;
                EXPECT_TRUE(light || black) << x << "," << y << ": " << c[0] << "," << c[1] << "," << c[2];
                coloured += light;
                outline += black;
            }
    EXPECT_GT(coloured, 50);
    EXPECT_GT(outline, coloured / 2) << "the outline is a pixel wider on each side";
}

namespace {

// An animation read back by Pillow against reference PNGs.
nlohmann::json readAnimation(const std::filesystem::path& animation, const std::vector<std::filesystem::path>& frames) {
    std::vector<std::string> args{std::string(LIGHTLAB_SOURCE_DIR) + "/tests/cli/read_animation.py", animation.string()};
    for (const auto& f : frames) args.push_back(f.string());
    const auto r = lightlab::test::run("/usr/bin/python3", args, animation.parent_path());
    EXPECT_EQ(r.status, 0) << r.err;
    return r.status == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

}  // namespace

TEST_F(FigureCli, TurntableFramesAreTheRendersAtTheirAngles) {
    const std::vector<std::string> scene{"--stage", "pisanka", "--width", "160", "--height", "120", "--rotate-y", "10"};
    std::vector<std::filesystem::path> frames;
    for (int i = 0; i < 8; ++i) {
        const std::string name = "frame" + std::to_string(i) + ".png";
        std::vector<std::string> args{"render"};
        args.insert(args.end(), scene.begin(), scene.end());
        for (const std::string& a : {std::string("--rotate-y"), std::to_string(10 + 45 * i), std::string("-o"), name})
            args.push_back(a);
        ASSERT_EQ(lightlab(args).status, 0);
        frames.push_back(mDir / name);
    }
    for (const char* name : {"spin.gif", "spin.webp"}) {
        std::vector<std::string> args{"render"};
        args.insert(args.end(), scene.begin(), scene.end());
        for (const char* a : {"--turntable", "8", "--fps", "20", "-o", name}) args.emplace_back(a);
        const auto r = lightlab(args);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.err.find("frame 8 of 8"), std::string::npos) << "a progress line: " << r.err;
        const nlohmann::json got = readAnimation(mDir / name, frames);
        ASSERT_EQ(got["frames"], 8) << got.dump();
        EXPECT_EQ(got["size"], nlohmann::json::array({160, 120}));
        EXPECT_EQ(got["loop"], 0) << "loops forever";
        for (int i = 0; i < 8; ++i) {
            EXPECT_EQ(got["durations"][i], 50) << name << " frame " << i << ": 20 fps";
            if (std::string(name) == "spin.webp") {
                EXPECT_EQ(got["max"][i], 0) << "lossless: frame " << i;
            } else {
                EXPECT_LT(got["mean"][i].get<double>(), 2.5) << "the palette's error, frame " << i;
                EXPECT_LE(got["max"][i].get<int>(), 48) << "frame " << i;
            }
        }
    }
    // Frames of another angle do not match: the comparison can fail.
    std::vector<std::filesystem::path> shifted(frames.begin() + 1, frames.end());
    shifted.push_back(frames.front());
    const nlohmann::json wrong = readAnimation(mDir / "spin.webp", shifted);
    EXPECT_GT(wrong["max"][0].get<int>(), 100);
}

// --dpi writes the resolution (pHYs) that Pillow reads back, --print-size picks the pixels from
// the printed size; without them nothing is written; bad values are one line and exit 2.
TEST_F(FigureCli, DpiIsWrittenAndPrintSizePicksThePixels) {
    const auto dpiOf = [&](const std::string& name) {
        const auto r = lightlab::test::run(
            "/usr/bin/python3",
            {"-c", "import sys\nfrom PIL import Image\nim = Image.open(sys.argv[1])\n"
                   "print(im.size[0], im.size[1], round(im.info['dpi'][0], 2) if 'dpi' in im.info else 'none')",
             (mDir / name).string()},
            mDir);
        EXPECT_EQ(r.status, 0) << r.err;
        return r.out;
    };
    auto r = lightlab({"render", "--dpi", "300", "-o", "a.png"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("800 x 600, 300 dpi: 67.7 x 50.8 mm printed"), std::string::npos) << r.out;
    EXPECT_EQ(dpiOf("a.png"), "800 600 300.0\n");
    r = lightlab({"render", "--print-size", "100x75mm", "--dpi", "254", "-o", "b.png"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(dpiOf("b.png"), "1000 750 254.0\n");
    r = lightlab({"render", "--print-size", "4x3in", "-o", "c.png"});  // 300 dpi by default
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(dpiOf("c.png"), "1200 900 300.0\n");
    r = lightlab({"render", "-o", "d.png"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(dpiOf("d.png"), "800 600 none\n");
    for (const std::vector<std::string>& bad :
         {std::vector<std::string>{"--dpi", "0"}, {"--dpi", "many"}, {"--print-size", "100x75"}, {"--print-size", "x75mm"},
          {"--print-size", "1x1in", "--dpi", "10"}, {"--print-size", "100x100in"}, {"--print-size", "4x3in", "--width", "300"}}) {
        std::vector<std::string> args{"render", "-o", "bad.png"};
        args.insert(args.end(), bad.begin(), bad.end());
        r = lightlab(args);
        EXPECT_EQ(r.status, 2) << bad[1];
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find(bad[0]), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(mDir / "bad.png")) << bad[1];
    }
}

namespace {
// The pixels of row y that are not the background's colour, and the first of them's colour.
int drawnInRow(const Picture& p, int y, std::array<int, 4> background, std::array<int, 4>* first = nullptr) {
    int n = 0;
    for (int x = 0; x < p.width; ++x)
        if (p.at(x, y) != background) {
            if (n++ == 0 && first) *first = p.at(x, y);
        }
    return n;
}
constexpr std::array<int, 4> WHITE{255, 255, 255, 255}, BLACK{0, 0, 0, 255};
}  // namespace

// The axes' width: 1 pixel (the exact picture) by default, --line-width's where given, and wider
// by default on a picture tall enough to print; the +Y axis alone crosses a row above the cube,
// in a green that stays visible on white.
TEST_F(FigureCli, LineWidthSetsTheAxesWidthAndTheGreenAxisStaysDarkOnWhite) {
    for (const auto& [args, rows, width] :
         {std::tuple{std::vector<std::string>{}, 600, 1}, std::tuple{std::vector<std::string>{"--line-width", "5"}, 600, 5},
          std::tuple{std::vector<std::string>{"--height", "2250", "--width", "3000"}, 2250, 3}}) {
        std::vector<std::string> all{"render", "--background", "1,1,1", "-o", "axes.png"};
        all.insert(all.end(), args.begin(), args.end());
        const auto r = lightlab(all);
        ASSERT_EQ(r.status, 0) << r.err;
        const Picture p = load(mDir / "axes.png");
        ASSERT_EQ(p.height, rows);
        std::array<int, 4> colour{};
        EXPECT_EQ(drawnInRow(p, rows * 130 / 600, WHITE, &colour), width) << "rows " << rows;
        EXPECT_EQ(colour, (std::array<int, 4>{0, 140, 0, 255})) << "the green axis on white";
    }
    // On black the axes keep their pure colours, and the default picture its one-pixel lines.
    ASSERT_EQ(lightlab({"render", "-o", "black.png"}).status, 0);
    std::array<int, 4> colour{};
    EXPECT_EQ(drawnInRow(load(mDir / "black.png"), 130, BLACK, &colour), 1);
    EXPECT_EQ(colour, (std::array<int, 4>{0, 255, 0, 255}));
}

// --crop leaves exactly the margin asked on every side: the first drawn row and column from each
// edge is the margin's width in; a turntable's frames are all cut to one rectangle that holds
// what each frame draws.
TEST_F(FigureCli, CropLeavesTheMarginAskedOnEverySide) {
    const auto margins = [](const Picture& p, std::array<int, 4> bg) {
        std::array<int, 4> m{-1, -1, -1, -1};  // left, top, right, bottom
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x)
                if (p.at(x, y) != bg) {
                    m[0] = m[0] < 0 ? x : std::min(m[0], x);
                    m[1] = m[1] < 0 ? y : std::min(m[1], y);
                    m[2] = m[2] < 0 ? p.width - 1 - x : std::min(m[2], p.width - 1 - x);
                    m[3] = p.height - 1 - y;
                }
        return m;
    };
    for (const std::string margin : {"0", "16", "300"}) {
        const auto r = lightlab({"render", "--stage", "pisanka", "--samples", "4", "--crop", margin, "-o", "crop.png"});
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.out.find("cropped from 800 x 600"), std::string::npos) << r.out;
        const Picture p = load(mDir / "crop.png");
        const int m = std::stoi(margin);
        EXPECT_EQ(margins(p, BLACK), (std::array<int, 4>{m, m, m, m})) << "--crop " << margin;
        EXPECT_LT(p.width, 800 + 2 * m);
    }
    // A transparent background: cut to what has alpha.
    ASSERT_EQ(lightlab({"render", "--background", "transparent", "--crop", "8", "-o", "clear.png"}).status, 0);
    EXPECT_EQ(margins(load(mDir / "clear.png"), (std::array<int, 4>{0, 0, 0, 0})), (std::array<int, 4>{8, 8, 8, 8}));
    // The turntable: one size, each side reached by some frame, none cut.
    const auto r = lightlab({"render", "--stage", "ellipsoid", "--rotate-x", "30", "--width", "200", "--height", "150",
                             "--turntable", "6", "--crop", "4", "-o", "spin.webp"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::vector<std::filesystem::path> none;
    const nlohmann::json got = readAnimation(mDir / "spin.webp", none);
    ASSERT_EQ(got["frames"], 6) << got.dump();
    EXPECT_LT(got["size"][0].get<int>(), 200);
    EXPECT_NE(r.out.find("frames of " + std::to_string(got["size"][0].get<int>()) + " x " +
                         std::to_string(got["size"][1].get<int>())),
              std::string::npos)
        << r.out;
}

// The vectors' length is --vector-length: the n arrow of a probe on the cube's top face, drawn
// straight up, is about twice as many rows long at 1.2 as at 0.6; bad values of the new options
// are one line, exit 2, no file.
TEST_F(FigureCli, VectorLengthAndTheNewOptionsBadValues) {
    const auto rowsOfYellow = [&](const std::string& length) {
        const auto r = lightlab({"render", "--stage", "specular", "--no-axes", "--show-vectors", "400,200", "--vector-length",
                                 length, "-o", "v.png"});
        EXPECT_EQ(r.status, 0) << r.err;
        const Picture p = load(mDir / "v.png");
        int top = p.height, bottom = -1;
        for (int y = 0; y < p.height; ++y)
            for (int x = 380; x < 420; ++x)
                if (p.at(x, y) == (std::array<int, 4>{255, 255, 0, 255})) top = std::min(top, y), bottom = std::max(bottom, y);
        return bottom - top;
    };
    const int shortArrow = rowsOfYellow("0.6"), longArrow = rowsOfYellow("1.2");
    EXPECT_GT(shortArrow, 10);
    EXPECT_NEAR(double(longArrow) / shortArrow, 2.0, 0.35) << shortArrow << " and " << longArrow << " rows";
    for (const std::vector<std::string>& bad :
         {std::vector<std::string>{"--line-width", "-1"}, {"--line-width", "65"}, {"--line-width", "thick"},
          {"--crop", "-1"}, {"--crop", "1001"}, {"--crop", "2.5"}, {"--vector-length", "0"}, {"--vector-length", "6"}}) {
        std::vector<std::string> args{"render", "-o", "bad.png"};
        args.insert(args.end(), bad.begin(), bad.end());
        const auto r = lightlab(args);
        EXPECT_EQ(r.status, 2) << bad[0] << " " << bad[1];
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find(bad[0]), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(mDir / "bad.png"));
    }
}

TEST_F(FigureCli, TransparentTurntableKeepsItsAlpha) {
    const auto r = lightlab({"render", "--width", "120", "--height", "90", "--background", "transparent", "--turntable", "4",
                             "-o", "clear.webp"});
    ASSERT_EQ(r.status, 0) << r.err;
    ASSERT_EQ(lightlab({"render", "--width", "120", "--height", "90", "--background", "transparent", "-o", "f0.png"}).status, 0);
    const nlohmann::json got = readAnimation(mDir / "clear.webp", {mDir / "f0.png"});
    ASSERT_EQ(got["frames"], 4);
    EXPECT_EQ(got["max"][0], 0);
    EXPECT_EQ(got["alpha_flips"][0], 0);
    ASSERT_EQ(lightlab({"render", "--width", "120", "--height", "90", "--background", "transparent", "--turntable", "4",
                        "-o", "clear.gif"})
                  .status,
              0);
    const nlohmann::json gif = readAnimation(mDir / "clear.gif", {mDir / "f0.png"});
    EXPECT_EQ(gif["alpha_flips"][0], 0) << "clear where the PNG is clear, opaque where it is opaque";
}
