// Animations read back by an independent reader: Pillow (python3-pil, scripts/deps.sh) in
// /usr/bin/python3 reports each file's format, size, frame count, loop count and per-frame
// durations, and writes every frame out as RGBA, composited as a browser shows it; the frames are
// then compared with the ones written. GIF: within a small error (exact where the frames have
// few colours), alpha 0 or 255; WebP: every pixel exact. Also: a writer destroyed without
// finish() leaves nothing, a frame of another size and a folder that cannot be written throw.
#include "core/Image.h"
#include "core/Text.h"
#include "io/Animation.h"
#include "support/Process.h"

#include "support/TempDir.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <unistd.h>
#include <vector>

using namespace lightlab;
using io::AnimationFormat;
using io::AnimationWriter;
namespace fs = std::filesystem;

namespace {

constexpr int W = 96, H = 64, FRAMES = 6;

using test::TempDir;

void put(core::Image& image, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) {
    std::uint8_t* p = image.pixels.data() + (std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 4;
    p[0] = r;
    p[1] = g;
    p[2] = b;
    p[3] = a;
}

// Opaque frames: a two-dimensional gradient (6144 colours, more than a GIF palette holds) with a
// red square moving right and down, and a patch whose colour changes each frame. A few pixels of
// alpha 0 and 100 in a corner, which an opaque animation must write as alpha 255 with their colour.
core::Image opaqueFrame(int f) {
    core::Image image(W, H);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) put(image, x, y, std::uint8_t(30 + 2 * x), std::uint8_t(40 + 2 * y), 120, 255);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) put(image, 8 + 12 * f + x, 20 + 4 * f + y, 230, 40, 40, 255);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            put(image, 80 + x, 4 + y, std::uint8_t(40 * f), 200, std::uint8_t(255 - 40 * f), 255);
    put(image, 0, 0, 10, 200, 30, 0);
    put(image, 1, 0, 200, 10, 30, 100);
    return image;
}

// Transparent frames: nothing (alpha 0, colours left under it) but a shaded disc that moves right,
// so that pixels it covered become transparent again, and two strips of alpha 100 (transparent in
// a GIF) and 200 (opaque in a GIF) moving with it.
core::Image transparentFrame(int f) {
    core::Image image(W, H);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            put(image, x, y, std::uint8_t(x), std::uint8_t(y), 77, 0);
            const int cx = 20 + 10 * f, cy = 32;
            const int dx = x - cx, dy = y - cy;
            if (dx * dx + dy * dy <= 14 * 14)
                put(image, x, y, std::uint8_t(120 + 4 * dx), std::uint8_t(110 - 3 * dy), std::uint8_t(60 + 2 * f), 255);
            else if (y >= 50 && y < 54 && dx >= -14 && dx <= 14)
                put(image, x, y, 250, 250, 20, 100);
            else if (y >= 56 && y < 60 && dx >= -14 && dx <= 14)
                put(image, x, y, 20, 250, 250, 200);
        }
    return image;
}

// Frames of four colours: a checkerboard of three with a moving square of the fourth.
core::Image fewColoursFrame(int f) {
    core::Image image(W, H);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const bool square = x >= 4 + 10 * f && x < 20 + 10 * f && y >= 30 && y < 46;
            const int cell = (x / 8 + y / 8) % 3;
            if (square)
                put(image, x, y, 255, 255, 255, 255);
            else if (cell == 0)
                put(image, x, y, 0, 0, 0, 255);
            else if (cell == 1)
                put(image, x, y, 200, 30, 90, 255);
            else
                put(image, x, y, 30, 160, 250, 255);
        }
    return image;
}

std::vector<core::Image> frames(core::Image (*make)(int), int count = FRAMES) {
    std::vector<core::Image> v;
    for (int f = 0; f < count; ++f) v.push_back(make(f));
    return v;
}

void write(const fs::path& file, const std::vector<core::Image>& images, double fps, bool alpha) {
    const AnimationFormat format = *io::animationFormatFromPath(file);
    AnimationWriter writer(file, format, images.at(0).width, images.at(0).height, fps, alpha);
    for (const core::Image& image : images) writer.add(image);
    writer.finish();
}

// What Pillow reads.
struct ReadBack {
    std::string format;
    int width = 0, height = 0;
    std::optional<int> loop;
    std::vector<int> durations;  // ms
    std::vector<core::Image> frames;
};

constexpr const char* READER = R"(
import json, sys
from PIL import Image
path, out = sys.argv[1], sys.argv[2]
with Image.open(path) as im:
    count = getattr(im, "n_frames", 1)
    info = {"format": im.format, "size": list(im.size), "loop": im.info.get("loop"), "durations": []}
    for i in range(count):
        im.seek(i)
        im.load()  # Pillow's WebP reader sets the frame's duration only as it loads it
        info["durations"].append(im.info.get("duration"))
        with open("%s/frame%d.rgba" % (out, i), "wb") as f:
            f.write(im.convert("RGBA").tobytes())
print(json.dumps(info))
)";

ReadBack readBack(const fs::path& file) {
    ReadBack back;
    const fs::path out = file.parent_path() / "read";
    fs::create_directories(out);
    const test::Result r =
        test::run("/usr/bin/python3", {"-c", READER, file.string(), out.string()}, file.parent_path());
    if (r.status != 0) {
        ADD_FAILURE() << "Pillow could not read " << file << " (python3-pil: scripts/deps.sh installs it): " << r.err;
        return back;
    }
    const nlohmann::json info = nlohmann::json::parse(r.out);
    back.format = info["format"].get<std::string>();
    back.width = info["size"][0].get<int>();
    back.height = info["size"][1].get<int>();
    if (!info["loop"].is_null()) back.loop = info["loop"].get<int>();
    for (const auto& d : info["durations"])
        back.durations.push_back(d.is_null() ? -1 : int(std::lround(d.get<double>())));
    for (std::size_t i = 0; i < back.durations.size(); ++i) {
        std::ifstream in(out / ("frame" + std::to_string(i) + ".rgba"), std::ios::binary);
        core::Image image(back.width, back.height);
        in.read(reinterpret_cast<char*>(image.pixels.data()), std::streamsize(image.pixels.size()));
        EXPECT_EQ(in.gcount(), std::streamsize(image.pixels.size())) << "frame " << i;
        back.frames.push_back(std::move(image));
    }
    fs::remove_all(out);
    return back;
}

// The colour channels' differences over the pixels where `where(source alpha)` holds.
struct Difference {
    int max = 0;
    double mean = 0;
    std::size_t pixels = 0;
};

template <typename Where>
Difference colourDifference(const core::Image& source, const core::Image& read, Where where) {
    Difference d;
    double sum = 0;
    for (std::size_t i = 0; i + 3 < source.pixels.size(); i += 4) {
        if (!where(source.pixels[i + 3])) continue;
        ++d.pixels;
        for (std::size_t c = 0; c < 3; ++c) {
            const int e = std::abs(int(source.pixels[i + c]) - int(read.pixels[i + c]));
            d.max = std::max(d.max, e);
            sum += e;
        }
    }
    d.mean = d.pixels ? sum / double(d.pixels * 3) : 0;
    return d;
}

// How many pixels have an alpha other than `alpha` where `where(source alpha)` holds.
template <typename Where>
std::size_t alphaOtherThan(const core::Image& source, const core::Image& read, int alpha, Where where) {
    std::size_t n = 0;
    for (std::size_t i = 3; i < source.pixels.size(); i += 4)
        if (where(source.pixels[i]) && read.pixels[i] != alpha) ++n;
    return n;
}

bool always(std::uint8_t) { return true; }

void expectFrames(const ReadBack& back, const std::vector<core::Image>& source, int duration) {
    EXPECT_EQ(back.width, source.at(0).width);
    EXPECT_EQ(back.height, source.at(0).height);
    ASSERT_EQ(back.frames.size(), source.size());
    EXPECT_EQ(back.loop, 0) << "loops forever";
    for (std::size_t f = 0; f < back.durations.size(); ++f) EXPECT_EQ(back.durations[f], duration) << "frame " << f;
}

TEST(AnimationFormat, FromTheExtension) {
    EXPECT_EQ(io::animationFormatFromPath("spin.gif"), AnimationFormat::Gif);
    EXPECT_EQ(io::animationFormatFromPath("out/Spin.GIF"), AnimationFormat::Gif);
    EXPECT_EQ(io::animationFormatFromPath("spin.webp"), AnimationFormat::WebP);
    EXPECT_EQ(io::animationFormatFromPath("spin.WebP"), AnimationFormat::WebP);
    EXPECT_EQ(io::animationFormatFromPath(".gif"), AnimationFormat::Gif);
    EXPECT_EQ(io::animationFormatFromPath("spin.png"), std::nullopt);
    EXPECT_EQ(io::animationFormatFromPath("spin.gif.png"), std::nullopt);
    EXPECT_EQ(io::animationFormatFromPath("gif"), std::nullopt);
    EXPECT_EQ(io::animationFormatFromPath("frames.gif/spin"), std::nullopt);
}

TEST(GifAnimation, ReadsBackWithinASmallError) {
    const TempDir dir;
    const fs::path file = dir.path() / "spin.gif";
    const std::vector<core::Image> source = frames(opaqueFrame);
    write(file, source, 25, false);
    const ReadBack back = readBack(file);
    EXPECT_EQ(back.format, "GIF");
    expectFrames(back, source, 40);
    for (std::size_t f = 0; f < back.frames.size(); ++f) {
        const Difference d = colourDifference(source[f], back.frames[f], always);
        EXPECT_LE(d.max, 12) << "frame " << f;
        EXPECT_LE(d.mean, 3.0) << "frame " << f;
        EXPECT_EQ(alphaOtherThan(source[f], back.frames[f], 255, always), 0u) << "frame " << f << ": opaque";
    }
}

TEST(GifAnimation, FewColoursAreExact) {
    const TempDir dir;
    const fs::path file = dir.path() / "board.gif";
    const std::vector<core::Image> source = frames(fewColoursFrame);
    write(file, source, 25, false);
    const ReadBack back = readBack(file);
    expectFrames(back, source, 40);
    for (std::size_t f = 0; f < back.frames.size(); ++f)
        EXPECT_EQ(colourDifference(source[f], back.frames[f], always).max, 0) << "frame " << f;
}

TEST(GifAnimation, TransparentPixelsStayTransparent) {
    const TempDir dir;
    const fs::path file = dir.path() / "spin.gif";
    const std::vector<core::Image> source = frames(transparentFrame);
    write(file, source, 25, true);
    const ReadBack back = readBack(file);
    expectFrames(back, source, 40);
    const auto transparent = [](std::uint8_t a) { return a < 128; };
    const auto opaque = [](std::uint8_t a) { return a >= 128; };
    for (std::size_t f = 0; f < back.frames.size(); ++f) {
        // Frame by frame: where the disc was a frame before and is no more, the GIF must have cleared it.
        EXPECT_EQ(alphaOtherThan(source[f], back.frames[f], 0, transparent), 0u) << "frame " << f;
        EXPECT_EQ(alphaOtherThan(source[f], back.frames[f], 255, opaque), 0u) << "frame " << f;
        const Difference d = colourDifference(source[f], back.frames[f], opaque);
        EXPECT_GT(d.pixels, 500u);
        EXPECT_LE(d.max, 12) << "frame " << f;
        EXPECT_LE(d.mean, 3.0) << "frame " << f;
    }
}

TEST(GifAnimation, StillFramesAreAllThere) {
    const TempDir dir;
    const fs::path file = dir.path() / "still.gif";
    const std::vector<core::Image> source(3, fewColoursFrame(2));
    write(file, source, 25, false);
    const ReadBack back = readBack(file);
    expectFrames(back, source, 40);
    for (std::size_t f = 0; f < back.frames.size(); ++f)
        EXPECT_EQ(colourDifference(source[f], back.frames[f], always).max, 0) << "frame " << f;
}

TEST(GifAnimation, DelaysAreWholeCentisecondsThatKeepTheRateOnAverage) {
    const TempDir dir;
    // Frame i starts at round(i * 100 / fps) cs: 24 fps alternates 4 and 5 cs, 25 cs for 6 frames,
    // exactly 24 fps; 100 fps: 1 cs, raised to 2 (browsers slow 0 and 1 down); 7 fps: 14.29 cs
    // a frame, 14 and 15.
    const struct {
        double fps;
        std::vector<int> ms;
        const char* said;
    } cases[] = {
        {24.0, {40, 40, 50, 40, 40, 40}, "24 fps on average (frames of 40 and 50 ms: a GIF counts in hundredths of a second)"},
        {25.0, {40, 40, 40}, "25 fps"},
        {100.0, {20, 20}, "50 fps (100 asked: a GIF's frame lasts 20 ms at least)"},
        {7.0, {140, 150}, "6.897 fps (7 asked; frames of 140 and 150 ms: a GIF counts in hundredths of a second)"},
    };
    for (const auto& c : cases) {
        const fs::path file = dir.path() / ("at" + std::to_string(int(c.fps)) + ".gif");
        write(file, frames(fewColoursFrame, int(c.ms.size())), c.fps, false);
        EXPECT_EQ(readBack(file).durations, c.ms) << c.fps << " fps";
        EXPECT_EQ(frameDurations(AnimationFormat::Gif, c.fps, c.ms.size()), c.ms) << c.fps << " fps";
        EXPECT_EQ(frameRateText(AnimationFormat::Gif, c.fps, c.ms.size()), c.said);
    }
    EXPECT_EQ(frameRateText(AnimationFormat::WebP, 24.0, 3), "24 fps on average (frames of 41 and 42 ms: WebP counts in milliseconds)");
    EXPECT_EQ(frameRateText(AnimationFormat::WebP, 25.0, 36), "25 fps");
}

// More colours than the quantiser keeps exactly (about 196 000 over the frames): it pools them and
// the result is still close, as close as 256 colours for six full planes of colours can be.
TEST(GifAnimation, ManyColoursAreQuantisedClosely) {
    const TempDir dir;
    const fs::path file = dir.path() / "many.gif";
    std::vector<core::Image> source;
    for (int f = 0; f < FRAMES; ++f) {
        core::Image image(256, 128);
        for (int y = 0; y < 128; ++y)
            for (int x = 0; x < 256; ++x)
                put(image, x, y, std::uint8_t(x), std::uint8_t(2 * y), std::uint8_t(40 * f + x % 3), 255);
        source.push_back(std::move(image));
    }
    write(file, source, 25, false);
    const ReadBack back = readBack(file);
    expectFrames(back, source, 40);
    for (std::size_t f = 0; f < back.frames.size(); ++f) {
        const Difference d = colourDifference(source[f], back.frames[f], always);
        EXPECT_LE(d.max, 40) << "frame " << f;
        EXPECT_LE(d.mean, 10.0) << "frame " << f;
    }
}

TEST(WebpAnimation, ReadsBackExactly) {
    const TempDir dir;
    const fs::path file = dir.path() / "spin.webp";
    const std::vector<core::Image> source = frames(opaqueFrame);
    write(file, source, 25, false);
    const ReadBack back = readBack(file);
    EXPECT_EQ(back.format, "WEBP");
    expectFrames(back, source, 40);
    for (std::size_t f = 0; f < back.frames.size(); ++f) {
        EXPECT_EQ(colourDifference(source[f], back.frames[f], always).max, 0) << "frame " << f;
        EXPECT_EQ(alphaOtherThan(source[f], back.frames[f], 255, always), 0u) << "frame " << f << ": opaque";
    }
}

TEST(WebpAnimation, KeepsAlphaExactly) {
    const TempDir dir;
    const fs::path file = dir.path() / "spin.webp";
    const std::vector<core::Image> source = frames(transparentFrame);
    write(file, source, 25, true);
    const ReadBack back = readBack(file);
    expectFrames(back, source, 40);
    for (std::size_t f = 0; f < back.frames.size(); ++f) {
        for (const int alpha : {0, 100, 200, 255}) {
            const auto with = [alpha](std::uint8_t a) { return a == alpha; };
            EXPECT_EQ(alphaOtherThan(source[f], back.frames[f], alpha, with), 0u)
                << "frame " << f << ", alpha " << alpha;
        }
        const Difference d = colourDifference(source[f], back.frames[f], [](std::uint8_t a) { return a > 0; });
        EXPECT_GT(d.pixels, 500u);
        EXPECT_EQ(d.max, 0) << "frame " << f;
    }
}

TEST(WebpAnimation, FramesStartAtRoundedMilliseconds) {
    const TempDir dir;
    const fs::path file = dir.path() / "at24.webp";
    const std::vector<core::Image> source = frames(opaqueFrame);
    write(file, source, 24, false);
    const ReadBack back = readBack(file);
    ASSERT_EQ(back.durations.size(), source.size());
    for (std::size_t f = 0; f < source.size(); ++f)  // 42, 41, 42, 42, 41, 42: 250 ms for the six
        EXPECT_EQ(back.durations[f], std::lround((f + 1) * 1000 / 24.0) - std::lround(f * 1000 / 24.0))
            << "frame " << f;
}

TEST(AnimationWriter, LeavesNoFileWithoutFinish) {
    const TempDir dir;
    for (const char* name : {"spin.gif", "spin.webp"}) {
        const fs::path file = dir.path() / name;
        {
            AnimationWriter writer(file, *io::animationFormatFromPath(file), W, H, 25, false);
            for (const core::Image& image : frames(opaqueFrame)) writer.add(image);
        }
        EXPECT_FALSE(fs::exists(file));
    }
    EXPECT_TRUE(fs::is_empty(dir.path())) << "no temporary file either";
}

TEST(AnimationWriter, AFrameOfAnotherSizeThrows) {
    const TempDir dir;
    for (const char* name : {"spin.gif", "spin.webp"}) {
        const fs::path file = dir.path() / name;
        AnimationWriter writer(file, *io::animationFormatFromPath(file), W, H, 25, false);
        writer.add(opaqueFrame(0));
        try {
            writer.add(core::Image(W + 1, H));
            ADD_FAILURE() << name << ": a frame of another size was taken";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("97 x 64"), std::string::npos) << e.what();
        }
        core::Image cut = opaqueFrame(1);
        cut.pixels.resize(cut.pixels.size() - 4);
        EXPECT_THROW(writer.add(cut), std::invalid_argument) << name << ": too few pixels";
        // The frames that were right are still written.
        writer.finish();
        EXPECT_EQ(readBack(file).frames.size(), 1u) << name;
    }
}

TEST(AnimationWriter, AFolderThatCannotBeWrittenIsNamed) {
    const TempDir dir;
    const fs::path missing = dir.path() / "no-such-folder";
    const fs::path file = dir.path() / "a-file";
    std::ofstream(file) << "x";
    const fs::path folder = dir.path() / "folder.gif";
    fs::create_directory(folder);
    for (const fs::path& path : {missing / "spin.gif", missing / "spin.webp", file / "spin.gif", folder}) {
        try {
            AnimationWriter writer(path, *io::animationFormatFromPath(path), W, H, 25, false);
            writer.add(opaqueFrame(0));
            writer.finish();
            ADD_FAILURE() << path << " was written";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("cannot write " + core::quoted(path.string())), std::string::npos)
                << e.what();
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        }
    }
    EXPECT_FALSE(fs::exists(missing));
    EXPECT_TRUE(fs::is_empty(folder));
}

TEST(AnimationWriter, NoFramesIsAnErrorAndWritesNothing) {
    const TempDir dir;
    for (const char* name : {"spin.gif", "spin.webp"}) {
        const fs::path file = dir.path() / name;
        AnimationWriter writer(file, *io::animationFormatFromPath(file), W, H, 25, false);
        EXPECT_THROW(writer.finish(), std::runtime_error) << name;
        EXPECT_FALSE(fs::exists(file)) << name;
        EXPECT_THROW(writer.add(opaqueFrame(0)), std::logic_error) << name << ": after finish()";
        EXPECT_THROW(writer.finish(), std::logic_error) << name << ": finished twice";
    }
}

TEST(AnimationWriter, BadSizesAndRatesThrow) {
    const TempDir dir;
    const fs::path gif = dir.path() / "spin.gif", webp = dir.path() / "spin.webp";
    EXPECT_THROW(AnimationWriter(gif, AnimationFormat::Gif, 0, H, 25, false), std::invalid_argument);
    EXPECT_THROW(AnimationWriter(gif, AnimationFormat::Gif, W, H, 0, false), std::invalid_argument);
    EXPECT_THROW(AnimationWriter(gif, AnimationFormat::Gif, W, H, std::nan(""), false), std::invalid_argument);
    EXPECT_THROW(AnimationWriter(gif, AnimationFormat::Gif, 70000, H, 25, false), std::runtime_error);
    EXPECT_THROW(AnimationWriter(webp, AnimationFormat::WebP, 17000, H, 25, false), std::runtime_error);
    EXPECT_TRUE(fs::is_empty(dir.path()));
}

}  // namespace
