// `lightlab check` through the real binary: every mistake drawn with --mistake at random states
// is named, a correct picture is called right, and so are the pictures of a second renderer
// written independently of lightlab (tests/cli/independent_cube.py: numpy ray casting), at fields
// of view, sizes and backgrounds lightlab cannot draw itself; noise and a pixel's shift do not
// change the diagnosis; pictures that are not of the scene are said to be so; a whole window's
// screenshot and one upside down are found; --json, -o and the exit status.
#include "support/BinaryTest.h"

#include <array>
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#include <string>
#include <vector>

namespace {

using Args = std::vector<std::string>;

struct Picture {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
};

Picture load(const std::filesystem::path& path) {
    Picture p;
    int channels = 0;
    unsigned char* pixels = stbi_load(path.c_str(), &p.width, &p.height, &channels, 3);
    if (!pixels) return p;
    p.rgb.assign(pixels, pixels + std::size_t(p.width) * std::size_t(p.height) * 3);
    stbi_image_free(pixels);
    return p;
}

void save(const std::filesystem::path& path, const Picture& p) {
    ASSERT_TRUE(stbi_write_png(path.c_str(), p.width, p.height, 3, p.rgb.data(), p.width * 3)) << path;
}

// The share of pixels where two pictures differ by more than 6/255 in a channel.
double differing(const Picture& a, const Picture& b) {
    if (a.rgb.size() != b.rgb.size() || a.rgb.empty()) return 1.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.rgb.size(); i += 3)
        n += std::abs(a.rgb[i] - b.rgb[i]) > 6 || std::abs(a.rgb[i + 1] - b.rgb[i + 1]) > 6 ||
             std::abs(a.rgb[i + 2] - b.rgb[i + 2]) > 6;
    return double(n) / double(a.rgb.size() / 3);
}

std::string text(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

std::string joined(const Args& a) {
    std::string s;
    for (const std::string& x : a) s += x + " ";
    return s;
}

const Args MISTAKES = {"normal-matrix", "light-sign",     "eye-space", "no-renormalize", "abs-max",
                       "no-ambient",    "ambient-only",   "inward-normals", "radians",   "rotation-order",
                       "gamma",         "reflect-sign",   "back-specular",  "eye-origin"};

// A random state of the scene where `mistake` can show: the options of the scene (which check is
// given too) and those of the picture (size, field of view, background: which check must find).
struct RandomScene {
    Args scene, picture;
};

RandomScene randomScene(std::mt19937& rng, const std::string& mistake) {
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const auto pick = [&](const Args& from) { return from[std::uniform_int_distribution<std::size_t>(0, from.size() - 1)(rng)]; };
    const bool specular = mistake == "reflect-sign" || mistake == "back-specular" || mistake == "eye-origin";
    RandomScene r;
    const std::string stage = mistake == "no-renormalize" ? "ellipsoid" : specular ? pick({"specular", "point"})
                                                                                   : pick({"diffuse", "ellipsoid", "specular"});
    const auto angle = [&] { return text(std::round(uniform(10, 60)) * (uniform(0, 1) < 0.5 ? -1 : 1)); };
    r.scene = {"--stage", stage, "--rotate-x", angle(), "--rotate-y", angle(), "--ambient", text(std::round(uniform(10, 70)) / 100)};
    if (mistake == "no-renormalize") r.scene.insert(r.scene.end(), {"--normals", "smooth", "--slices", text(int(uniform(6, 12)))});
    if (mistake == "back-specular")  // light from behind: faces turned away from it face the eye
        r.scene.push_back("--light-dir=" + text(uniform(0.3, 1)) + "," + text(uniform(-0.5, 0.5)) + "," + text(uniform(0.3, 1)));
    else if (stage != "point" && uniform(0, 1) < 0.7)
        r.scene.push_back("--light-dir=" + text(uniform(-1, 1)) + "," + text(uniform(-1, -0.2)) + "," + text(uniform(-1, 1)));
    if (specular)
        r.scene.insert(r.scene.end(), {"--shininess", pick({"1", "2", "4", "8"}), "--specular", text(std::round(uniform(50, 100)) / 100)});
    if (uniform(0, 1) < 0.5)
        r.scene.insert(r.scene.end(), {"--light-color", text(uniform(0.5, 1)) + "," + text(uniform(0.5, 1)) + "," + text(uniform(0.5, 1))});
    const std::string size = pick({"800x600", "640x480", "480x480"});
    r.picture = {"--width", size.substr(0, 3), "--height", size.substr(4), "--zoom", pick({"1", "1.25"}), "--background",
                 pick({"0,0,0", "0.2,0.3,0.3", "1,1,1"})};
    return r;
}

class CheckCli : public lightlab::test::BinaryTest {
protected:
    // check's JSON objects, one a screenshot.
    std::vector<nlohmann::json> check(const Args& args, int* status = nullptr) {
        Args all{"check", "--json"};
        all.insert(all.end(), args.begin(), args.end());
        const auto r = lightlab(all);
        if (status) *status = r.status;
        std::vector<nlohmann::json> out;
        std::istringstream lines(r.out);
        for (std::string line; std::getline(lines, line);) out.push_back(nlohmann::json::parse(line));
        EXPECT_TRUE(r.status == 0 || r.status == 1 || status) << r.err;
        return out;
    }
    bool render(const Args& args, const std::string& file) {
        Args all{"render"};
        all.insert(all.end(), args.begin(), args.end());
        all.insert(all.end(), {"-o", file});
        return lightlab(all).status == 0;
    }
    // Pictures of the independent renderer, each its command line (with -o).
    void independent(const std::vector<Args>& jobs) {
        std::ofstream in(mDir / "jobs.jsonl");
        for (const Args& job : jobs) in << nlohmann::json(job).dump() << "\n";
        in.close();
        const auto r = lightlab::test::run(
            "/bin/sh", {"-c", "/usr/bin/python3 " LIGHTLAB_SOURCE_DIR "/tests/cli/independent_batch.py < jobs.jsonl"}, mDir);
        ASSERT_EQ(r.status, 0) << r.err;
    }
};

bool names(const nlohmann::json& j, const std::string& mistake) {
    if (j["mistake"] == mistake) return true;
    for (const auto& m : j["also_fits"])
        if (m == mistake) return true;
    return false;
}

}  // namespace

TEST_F(CheckCli, EveryMistakeDrawnWithMistakeIsNamedAndTheCorrectPictureIsRight) {
    std::mt19937 rng(12);
    for (const std::string& mistake : MISTAKES) {
        RandomScene s;
        bool visible = false;
        for (int attempt = 0; attempt < 20 && !visible; ++attempt) {
            s = randomScene(rng, mistake);
            Args both = s.scene;
            both.insert(both.end(), s.picture.begin(), s.picture.end());
            ASSERT_TRUE(render(both, "right.png"));
            both.insert(both.end(), {"--mistake", mistake});
            ASSERT_TRUE(render(both, "wrong.png"));
            visible = differing(load(mDir / "right.png"), load(mDir / "wrong.png")) > 0.01;
        }
        ASSERT_TRUE(visible) << mistake << ": no state of 20 shows it";
        Args args{"right.png", "wrong.png"};
        args.insert(args.end(), s.scene.begin(), s.scene.end());
        int status = 0;
        const auto j = check(args, &status);
        ASSERT_EQ(j.size(), 2u) << mistake;
        const std::string state = mistake + " at " + joined(s.scene) + joined(s.picture);
        EXPECT_EQ(status, 1) << state;
        EXPECT_TRUE(j[0]["correct"]) << state << "\n" << j[0].dump();
        EXPECT_EQ(j[0]["mistake"], nullptr) << state;
        EXPECT_FALSE(j[1]["correct"]) << state;
        EXPECT_TRUE(names(j[1], mistake)) << state << "\n" << j[1].dump();
        EXPECT_GE(j[1]["mistake_within"].get<double>(), 0.9) << state;
        // What it found: the picture's background and field of view.
        const double zoom = std::stod(s.picture[5]);
        const double fovy = zoom == 1 ? 45.0 : 2 * std::atan(std::tan(22.5 * M_PI / 180) / zoom) * 180 / M_PI;
        for (const auto& one : j) {
            EXPECT_NEAR(one["fovy"].get<double>(), fovy, 0.3) << state;
            EXPECT_EQ(one["flipped"], false) << state;
            const double b = std::stod(s.picture[7]) * 255;
            EXPECT_NEAR(one["background"][0].get<double>(), std::round(b), 1) << state;
            EXPECT_EQ(one["size"][0].get<int>(), std::stoi(s.picture[1])) << state;
        }
    }
}

TEST_F(CheckCli, ASecondRendererOfItsOwnIsDiagnosedTooAtAnyFieldOfViewSizeAndBackground) {
    // The cube of the independent renderer (no axes), correct and with each mistake it knows.
    std::mt19937 rng(7);
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    Args mistakes = MISTAKES;
    mistakes.erase(std::find(mistakes.begin(), mistakes.end(), "no-renormalize"));  // the cube is flat
    struct Case {
        std::string mistake;
        Args scene, common;
        double fovy;
        bool flip;
    };
    std::vector<Case> cases;
    std::vector<Args> jobs;
    for (std::size_t i = 0; i < mistakes.size(); ++i) {
        Case c;
        c.mistake = mistakes[i];
        const bool specular = c.mistake == "reflect-sign" || c.mistake == "back-specular" || c.mistake == "eye-origin";
        const std::string rx = text(std::round(uniform(15, 55)) * (i % 2 ? -1 : 1)), ry = text(std::round(uniform(15, 55)));
        const std::string ambient = text(std::round(uniform(15, 60)) / 100);
        const std::string dir = c.mistake == "back-specular" ? "0.8,0.1,0.7"
                                                             : text(uniform(-1, 1)) + "," + text(uniform(-1, -0.3)) + "," + text(uniform(-1, 1));
        c.common = {"--rotate-x", rx, "--rotate-y", ry, "--ambient", ambient, "--light-dir=" + dir};
        if (specular) c.common.insert(c.common.end(), {"--specular", "0.8", "--shininess", "2"});
        c.scene = c.common;
        c.scene.insert(c.scene.end(), {"--object", "cube", "--no-axes"});
        c.fovy = std::round(uniform(30, 90) * 10) / 10;
        c.flip = i % 4 == 3;
        const std::string w = text(int(uniform(400, 800))), h = text(int(uniform(320, 600)));
        const std::string bg = i % 3 == 0 ? "0,0,0" : i % 3 == 1 ? "0.2,0.3,0.3" : "1,1,1";
        Args job = c.common;
        job.insert(job.end(), {"--width", w, "--height", h, "--fovy", text(c.fovy), "--background", bg});
        if (c.flip) job.push_back("--flip");
        Args right = job, wrong = job;
        right.insert(right.end(), {"-o", (mDir / ("right-" + c.mistake + ".png")).string()});
        wrong.insert(wrong.end(), {"--mistake", c.mistake, "-o", (mDir / ("wrong-" + c.mistake + ".png")).string()});
        jobs.push_back(right);
        jobs.push_back(wrong);
        cases.push_back(c);
    }
    // radians the other way: converted twice.
    independent(jobs);
    int named = 0, shown = 0;
    for (const Case& c : cases) {
        const bool visible = differing(load(mDir / ("right-" + c.mistake + ".png")), load(mDir / ("wrong-" + c.mistake + ".png"))) > 0.01;
        Args args{"right-" + c.mistake + ".png", "wrong-" + c.mistake + ".png"};
        args.insert(args.end(), c.scene.begin(), c.scene.end());
        const auto j = check(args);
        ASSERT_EQ(j.size(), 2u);
        const std::string state = c.mistake + " at " + joined(c.scene) + " fovy " + text(c.fovy) + (c.flip ? " flipped" : "");
        EXPECT_TRUE(j[0]["correct"]) << state << "\n" << j[0].dump();
        EXPECT_NEAR(j[0]["fovy"].get<double>(), c.fovy, 0.4) << state;
        EXPECT_EQ(j[0]["flipped"], c.flip) << state;
        if (!visible) continue;
        ++shown;
        named += names(j[1], c.mistake);
        EXPECT_TRUE(names(j[1], c.mistake)) << state << "\n" << j[1].dump();
    }
    EXPECT_GE(shown, 11) << "the random states show most mistakes";
}

TEST_F(CheckCli, NoiseAndAShiftOfAPixelDoNotChangeTheDiagnosis) {
    const Args scene{"--stage", "specular", "--rotate-x", "25", "--rotate-y", "-35", "--ambient", "0.3"};
    Args wrong = scene;
    wrong.insert(wrong.end(), {"--mistake", "normal-matrix", "--background", "0.2,0.3,0.3"});
    ASSERT_TRUE(render(wrong, "wrong.png"));
    Args right = scene;
    right.insert(right.end(), {"--background", "0.2,0.3,0.3"});
    ASSERT_TRUE(render(right, "right.png"));
    std::mt19937 rng(3);
    for (const std::string name : {"wrong", "right"}) {
        const Picture p = load(mDir / (name + ".png"));
        Picture noisy = p, moved = p, down = p;
        for (unsigned char& c : noisy.rgb) c = (unsigned char)std::clamp(int(c) + int(rng() % 5) - 2, 0, 255);
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x)
                for (int c = 0; c < 3; ++c) {
                    const std::size_t i = (std::size_t(y) * std::size_t(p.width) + std::size_t(x)) * 3 + std::size_t(c);
                    moved.rgb[i] = x > 0 ? p.rgb[i - 3] : p.rgb[i];                               // one right
                    down.rgb[i] = y > 0 ? p.rgb[i - std::size_t(p.width) * 3] : p.rgb[i];         // one down
                }
        save(mDir / (name + "-noisy.png"), noisy);
        save(mDir / (name + "-moved.png"), moved);
        save(mDir / (name + "-down.png"), down);
    }
    Args args{"wrong-noisy.png", "wrong-moved.png", "wrong-down.png", "right-noisy.png", "right-moved.png", "right-down.png"};
    args.insert(args.end(), scene.begin(), scene.end());
    const auto j = check(args);
    ASSERT_EQ(j.size(), 6u);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(names(j[std::size_t(i)], "normal-matrix")) << j[std::size_t(i)].dump();
    for (int i = 3; i < 6; ++i) EXPECT_TRUE(j[std::size_t(i)]["correct"]) << j[std::size_t(i)].dump();
    EXPECT_EQ(j[1]["shift"], nlohmann::json::parse("[1,0]"));
    EXPECT_EQ(j[2]["shift"], nlohmann::json::parse("[0,1]"));
    EXPECT_NEAR(j[3]["background"][1].get<double>(), 77, 1);
}

TEST_F(CheckCli, PicturesThatAreNotOfTheSceneAreSaidToBeSo) {
    Picture noise{800, 600, std::vector<unsigned char>(800 * 600 * 3)};
    std::mt19937 rng(5);
    for (unsigned char& c : noise.rgb) c = (unsigned char)(rng() & 255);
    save(mDir / "noise.png", noise);
    Picture gradient = noise;  // a sky-like photograph: smooth in both directions
    for (int y = 0; y < 600; ++y)
        for (int x = 0; x < 800; ++x) {
            unsigned char* c = &gradient.rgb[(std::size_t(y) * 800 + std::size_t(x)) * 3];
            c[0] = (unsigned char)(40 + x * 150 / 800);
            c[1] = (unsigned char)(90 + y * 120 / 600);
            c[2] = (unsigned char)(200 - (x + y) * 60 / 1400);
        }
    save(mDir / "gradient.png", gradient);
    ASSERT_TRUE(render({"--object", "ellipsoid", "--rotate-y", "30"}, "egg.png"));  // another object
    ASSERT_TRUE(render({"--stage", "pisanka"}, "pisanka.png"));
    int status = 0;
    const auto j = check({"noise.png", "gradient.png", "egg.png", "pisanka.png", "--rotate-y", "30"}, &status);
    EXPECT_EQ(status, 1);
    ASSERT_EQ(j.size(), 4u);
    for (const auto& one : j) {
        EXPECT_EQ(one["verdict"], "not-the-scene") << one.dump();
        EXPECT_EQ(one["mistake"], nullptr) << one.dump();
        EXPECT_FALSE(one["correct"]);
    }
    // In words: one line saying so.
    const auto r = lightlab({"check", "gradient.png"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.out.find("gradient.png: not a picture of this scene: no plain background shows"), std::string::npos) << r.out;
}

TEST_F(CheckCli, AWholeWindowsScreenshotAndOneUpsideDownAreFound) {
    const Args scene{"--rotate-x", "20", "--rotate-y", "30", "--ambient", "0.4"};
    Args wrong = scene;
    wrong.insert(wrong.end(), {"--mistake", "light-sign", "--width", "640", "--height", "480"});
    ASSERT_TRUE(render(wrong, "wrong.png"));
    const Picture p = load(mDir / "wrong.png");
    // A window: a title bar 30 pixels high with some text, a frame of 4 pixels.
    Picture window{p.width + 8, p.height + 34, {}};
    window.rgb.assign(std::size_t(window.width) * std::size_t(window.height) * 3, 70);
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < window.width; ++x)
            if (y > 10 && y < 20 && x > 20 && x < 300 && x % 3 == 0)
                for (int c = 0; c < 3; ++c) window.rgb[(std::size_t(y) * std::size_t(window.width) + std::size_t(x)) * 3 + std::size_t(c)] = 0;
    Picture flipped = p;
    for (int y = 0; y < p.height; ++y) {
        std::copy_n(&p.rgb[std::size_t(y) * std::size_t(p.width) * 3], p.width * 3,
                    &window.rgb[(std::size_t(y + 30) * std::size_t(window.width) + 4) * 3]);
        std::copy_n(&p.rgb[std::size_t(y) * std::size_t(p.width) * 3], p.width * 3,
                    &flipped.rgb[std::size_t(p.height - 1 - y) * std::size_t(p.width) * 3]);
    }
    save(mDir / "window.png", window);
    save(mDir / "flipped.png", flipped);
    // A screenshot of the whole desktop (black, larger than the window) with the window on it.
    Args teal = wrong;
    teal.insert(teal.end(), {"--background", "0.2,0.3,0.3"});
    ASSERT_TRUE(render(teal, "teal.png"));
    const Picture t = load(mDir / "teal.png");
    Picture desktop{1400, 1000, std::vector<unsigned char>(1400 * 1000 * 3, 0)};
    for (int y = 0; y < t.height; ++y)
        std::copy_n(&t.rgb[std::size_t(y) * std::size_t(t.width) * 3], t.width * 3,
                    &desktop.rgb[(std::size_t(y + 130) * 1400 + 204) * 3]);
    save(mDir / "desktop.png", desktop);
    Args args{"window.png", "flipped.png", "desktop.png"};
    args.insert(args.end(), scene.begin(), scene.end());
    const auto j = check(args);
    ASSERT_EQ(j.size(), 3u);
    EXPECT_EQ(j[2]["area"], nlohmann::json::parse("[204,130,640,480]")) << j[2].dump();
    EXPECT_TRUE(names(j[2], "light-sign")) << j[2].dump();
    EXPECT_EQ(j[0]["area"], nlohmann::json::parse("[4,30,640,480]")) << j[0].dump();
    EXPECT_TRUE(names(j[0], "light-sign")) << j[0].dump();
    EXPECT_EQ(j[0]["flipped"], false);
    EXPECT_EQ(j[1]["flipped"], true) << j[1].dump();
    EXPECT_TRUE(names(j[1], "light-sign")) << j[1].dump();
}

TEST_F(CheckCli, WordsJsonTheDifferencesPictureAndTheExitStatus) {
    ASSERT_TRUE(render({"--rotate-x", "20", "--rotate-y", "30"}, "right.png"));
    ASSERT_TRUE(render({"--rotate-x", "20", "--rotate-y", "30", "--mistake", "rotation-order"}, "wrong.png"));
    auto r = lightlab({"check", "right.png", "--rotate-x", "20", "--rotate-y", "30"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("right.png: right. "), std::string::npos) << r.out;
    r = lightlab({"check", "wrong.png", "--rotate-x", "20", "--rotate-y", "30", "-o", "diff.png"});
    EXPECT_EQ(r.status, 1) << r.err;
    for (const char* words : {"wrong.png: not right.", "the mistake: rotation-order", "where: sheet 1.1",
                              "change: write rotate(rotate(I, rot_x, X), rot_y, Y)", "differences: diff.png"})
        EXPECT_NE(r.out.find(words), std::string::npos) << words << "\n" << r.out;
    const Picture diff = load(mDir / "diff.png");
    EXPECT_EQ(diff.width, 4 * 800) << "yours, lightlab's, the mistake's and the differences";
    EXPECT_EQ(diff.height, 600);
    // The differences panel is red where the picture is wrong (the object turned otherwise).
    std::size_t red = 0;
    for (int y = 0; y < 600; ++y)
        for (int x = 2400; x < 3200; ++x) {
            const unsigned char* c = &diff.rgb[(std::size_t(y) * 3200 + std::size_t(x)) * 3];
            red += c[0] >= 128 && c[1] < 64;
        }
    EXPECT_GT(red, 2000u);
    // Several screenshots: -o is a folder; 1 where one is wrong; every field of the JSON.
    std::filesystem::create_directory(mDir / "diffs");
    int status = 0;
    const auto j = check({"right.png", "wrong.png", "--rotate-x", "20", "--rotate-y", "30", "-o", "diffs"}, &status);
    EXPECT_EQ(status, 1);
    ASSERT_EQ(j.size(), 2u);
    for (const char* field : {"file", "correct", "mistake", "within", "background", "fovy", "flipped", "size", "area", "shift"})
        EXPECT_TRUE(j[1].contains(field)) << field;
    EXPECT_EQ(j[1]["file"], "wrong.png");
    EXPECT_EQ(j[1]["mistake"], "rotation-order");
    EXPECT_LT(j[1]["within"].get<double>(), 0.95);
    EXPECT_TRUE(std::filesystem::exists(mDir / "diffs" / "wrong-check.png"));
    EXPECT_TRUE(std::filesystem::exists(mDir / "diffs" / "right-check.png"));
    // Usage errors: 2, one line, nothing written.
    for (const Args& bad : {Args{"check"}, Args{"check", "missing.png"}, Args{"check", "right.png", "wrong.png", "-o", "one.png"},
                            Args{"check", "right.png", "--tolerance", "65"}, Args{"check", "right.png", "--fovy", "5"}}) {
        r = lightlab(bad);
        EXPECT_EQ(r.status, 2) << joined(bad) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    std::ofstream(mDir / "text.png") << "not a picture";
    r = lightlab({"check", "--json", "text.png", "right.png", "--rotate-x", "20", "--rotate-y", "30"});
    EXPECT_EQ(r.status, 2) << "a file that is not a PNG";
    EXPECT_NE(r.out.find("\"verdict\":\"error\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"file\":\"right.png\",\"correct\":true"), std::string::npos) << "the others still checked";
}

TEST_F(CheckCli, CloseUpsTinyPicturesAndScreenshotsOfOneNameInTwoFolders) {
    // A close-up at the scene's own --zoom (a field of view below the search's 30 degrees).
    const Args closeUp{"--stage", "pisanka", "--pattern", "hutsul", "--zoom", "2.4", "--rotate-y", "20"};
    Args render1 = closeUp;
    ASSERT_TRUE(render(render1, "close.png"));
    render1.insert(render1.end(), {"--mistake", "light-sign"});
    ASSERT_TRUE(render(render1, "close-wrong.png"));
    Args args{"close.png", "close-wrong.png"};
    args.insert(args.end(), closeUp.begin(), closeUp.end());
    auto j = check(args);
    ASSERT_EQ(j.size(), 2u);
    EXPECT_TRUE(j[0]["correct"]) << j[0].dump();
    EXPECT_NEAR(j[0]["fovy"].get<double>(), 2 * std::atan(std::tan(22.5 * M_PI / 180) / 2.4) * 180 / M_PI, 1e-3);
    EXPECT_TRUE(names(j[1], "light-sign")) << j[1].dump();
    // A picture of 20 x 20 is checked; one of 10 x 10 is said to be too small.
    ASSERT_TRUE(render({"--width", "20", "--height", "20"}, "tiny.png"));
    save(mDir / "tinier.png", Picture{10, 10, std::vector<unsigned char>(300, 0)});
    j = check({"tiny.png", "tinier.png"});
    ASSERT_EQ(j.size(), 2u);
    EXPECT_TRUE(j[0]["correct"]) << j[0].dump();
    EXPECT_EQ(j[1]["verdict"], "not-the-scene");
    EXPECT_NE(j[1]["message"].get<std::string>().find("at least 16 x 16"), std::string::npos) << j[1].dump();
    // Two screenshots called the same in two folders: two differences' pictures.
    std::filesystem::create_directories(mDir / "a");
    std::filesystem::create_directories(mDir / "b");
    std::filesystem::create_directories(mDir / "out");
    std::filesystem::copy_file(mDir / "tiny.png", mDir / "a" / "mine.png");
    std::filesystem::copy_file(mDir / "tiny.png", mDir / "b" / "mine.png");
    j = check({"a/mine.png", "b/mine.png", "-o", "out"});
    ASSERT_EQ(j.size(), 2u);
    EXPECT_NE(j[0]["diff"], j[1]["diff"]);
    EXPECT_TRUE(std::filesystem::exists(mDir / "out" / "mine-check.png"));
    EXPECT_TRUE(std::filesystem::exists(mDir / "out" / "mine-check-2.png"));
}

TEST_F(CheckCli, AFolderOfSubmissionsWithOneSceneFile) {
    // The teacher's scene file, and three students' screenshots of it: right, with a mistake, and
    // one of another scene.
    ASSERT_EQ(lightlab({"render", "--stage", "specular", "--rotate-x", "15", "--rotate-y", "25", "--shininess", "8",
                        "--save-scene", "lab.toml", "-o", "anna.png"}).status, 0);
    ASSERT_TRUE(render({"--scene", "lab.toml", "--mistake", "eye-origin"}, "bartek.png"));
    ASSERT_TRUE(render({"--stage", "pisanka"}, "celina.png"));
    int status = 0;
    const auto j = check({"anna.png", "bartek.png", "celina.png", "--scene", "lab.toml"}, &status);
    EXPECT_EQ(status, 1);
    ASSERT_EQ(j.size(), 3u);
    EXPECT_TRUE(j[0]["correct"]) << j[0].dump();
    EXPECT_TRUE(names(j[1], "eye-origin")) << j[1].dump();
    EXPECT_EQ(j[2]["verdict"], "not-the-scene") << j[2].dump();
    // Every line has the same keys.
    for (const auto& one : j) EXPECT_EQ(one.size(), j[0].size()) << one.dump();
}
