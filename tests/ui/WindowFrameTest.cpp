// The window's frame (app::WindowFrame) on the headless context, 10,000 frames of a turning
// cube under three kinds of light, with the panel open, the lights' gizmos and a probe: after the
// first 100 frames neither the process's resident memory nor the number of live GL objects grows.
#include "app/VectorLabels.h"
#include "app/WindowFrame.h"
#include "core/Gizmos.h"
#include "core/Lighting.h"
#include "platform/EglContext.h"
#include "support/GlObjects.h"

#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>

using namespace lightlab;

namespace {

long residentKilobytes() {
    std::ifstream statm("/proc/self/statm");
    long size = 0, resident = 0;
    statm >> size >> resident;
    return resident * 4;  // pages of 4 KiB
}

// A stage's state at the frame's size.
core::SceneState sized(core::Stage stage, int width, int height) {
    core::SceneState s;
    core::applyStage(s, stage);
    s.width = width;
    s.height = height;
    return s;
}

}  // namespace

TEST(WindowFrame, TenThousandFramesKeepMemoryAndGlObjectsAfterTheFirstHundred) {
    platform::EglContext context;
    constexpr int W = 160, H = 120;
    app::WindowFrame frame(std::nullopt, 1.0f);
    render::Framebuffer target(W, H);
    core::SceneState s = sized(core::Stage::Lights, W, H);  // a directional, a point and a spot light: every gizmo
    s.object = core::ObjectKind::Cube;                       // light to draw: 10,000 frames in seconds
    frame.picture(s, W, H, target.id());
    const std::string text = frame.click(s, W, H, W / 2, H / 2);
    ASSERT_TRUE(frame.probed()) << text;
    long memory = 0;
    int objects = 0, fewest = 1 << 30, most = 0;
    for (int i = 0; i < 10000; ++i) {
        s.rotateY += 0.5f;  // the probe turns with the egg, the panel's numbers change
        frame.picture(s, W, H, target.id());
        frame.followProbe(s, W, H);
        frame.overlay(s, W, H);
        if (i % 100 == 0 || !frame.reusePanel(-1, -1)) frame.panel(s, W, H);  // a fresh panel often too
        if (i % 50 == 0) glFinish();
        if (i % 100 == 0 && i >= 100) {  // counted at the same point of a frame each time
            glFinish();
            const int live = test::liveGlObjects();
            if (i == 100) {
                memory = residentKilobytes();
                objects = live;
            }
            fewest = std::min(fewest, live);
            most = std::max(most, live);
        }
    }
    glFinish();
    EXPECT_EQ(fewest, objects) << "live GL objects after 100 frames, and the fewest after";
    EXPECT_EQ(most, objects) << "live GL objects after 100 frames, and the most after";
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer keeps freed memory in quarantine (256 MiB by default), so resident memory
    // grows without a leak there: the release build checks it; LeakSanitizer is off for GL tests.
    (void)memory;
#else
    EXPECT_LT(residentKilobytes() - memory, 2048) << "resident memory grew from " << memory << " KiB";
#endif
    EXPECT_TRUE(frame.probed());
}

// Side by side, each half is a picture of its own: the light's arrow is drawn in both, seen by
// that half's camera (the same place in each half, under the labels), and a probe pinned in the
// right half casts its ray through the right half's camera and draws its arrows there alone.
TEST(WindowFrame, AComparisonsLinesAndProbeAreEachHalfsOwn) {
    platform::EglContext context;
    constexpr int W = 400, H = 200;
    app::WindowFrame frame(core::parseComparison("shading=vertex,fragment"), 1.0f);
    render::Framebuffer target(W, H);
    core::SceneState s = sized(core::Stage::Specular, W, H);
    s.object = core::ObjectKind::Ellipsoid;
    s.lights[0].color = glm::vec3(1, 0, 1);  // magenta: no lit pixel is exactly its colour
    const auto magenta = [&](int x0, int x1) {
        target.bind();
        const core::Image image = render::readPixels(W, H);
        std::vector<int> columns;
        for (int y = 0; y < H; ++y)
            for (int x = x0; x < x1; ++x) {
                const std::uint8_t* p = &image.pixels[4 * (std::size_t(y) * W + std::size_t(x))];
                if (p[0] == 255 && p[1] == 0 && p[2] == 255) columns.push_back(x - x0);
            }
        return columns;
    };
    frame.picture(s, W, H, target.id());
    EXPECT_TRUE(magenta(0, W).empty()) << "the picture itself has the light's colour";
    frame.overlay(s, W, H);
    const std::vector<int> left = magenta(0, W / 2), right = magenta(W / 2, W);
    ASSERT_GT(left.size(), 10u) << "no light arrow in the left half";
    EXPECT_EQ(left, right) << "the right half's arrow is not where the left half's is";

    const std::string text = frame.click(s, W, H, 3 * W / 4, H / 2);
    ASSERT_TRUE(frame.probed()) << text;
    EXPECT_EQ(text.rfind("the right half, shading=fragment (the window's pixel 300, 100):\n", 0), 0u) << text;
    EXPECT_NE(text.find("pixel (100, 100) of 200 x 200"), std::string::npos) << text;
    EXPECT_EQ(text.find("misses"), std::string::npos) << text;
    frame.picture(s, W, H, target.id());
    frame.overlay(s, W, H);
    target.bind();
    const core::Image image = render::readPixels(W, H);
    int leftArrows = 0, rightArrows = 0;  // n is yellow: the probe's, on the lit ellipsoid
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const std::uint8_t* p = &image.pixels[4 * (std::size_t(y) * W + std::size_t(x))];
            if (p[0] == 255 && p[1] == 255 && p[2] == 0) ++(x < W / 2 ? leftArrows : rightArrows);
        }
    EXPECT_EQ(leftArrows, 0);
    EXPECT_GT(rightArrows, 5);
}

// Presentation mode: the probe's arrows thick (n, straight up from the cube's top face, at least 3
// pixels of yellow across where it is 1 outside the mode) and each vector's name drawn in its
// colour on a black box where placeVectorLabels puts it; the interface's scale makes the text
// 1/40 of the height.
TEST(WindowFrame, PresentationModeDrawsThickArrowsAndLabelsTheVectors) {
    platform::EglContext context;
    constexpr int W = 400, H = 300;
    app::WindowFrame frame(std::nullopt, 1.0f);
    render::Framebuffer target(W, H);
    const core::SceneState s = sized(core::Stage::Specular, W, H);
    frame.picture(s, W, H, target.id());
    const std::string text = frame.click(s, W, H, W / 2, H / 3);  // the top face
    ASSERT_TRUE(frame.probed()) << text;
    // n's shaft, straight up from the probed point, below its head and its label: its widest
    // yellow row.
    const auto widestYellow = [&](const core::Image& image) {
        int widest = 0;
        for (int y = H / 3 - 14; y <= H / 3 - 4; ++y) {
            int yellow = 0;
            for (int x = W / 2 - 6; x <= W / 2 + 6; ++x) {
                const std::uint8_t* p = &image.pixels[4 * (std::size_t(y) * W + std::size_t(x))];
                yellow += p[0] == 255 && p[1] == 255 && p[2] == 0;
            }
            widest = std::max(widest, yellow);
        }
        return widest;
    };
    const auto draw = [&](bool presenting) {
        frame.setPresenting(presenting);
        frame.picture(s, W, H, target.id());
        frame.overlay(s, W, H);
        target.bind();
        return render::readPixels(W, H);
    };
    // readPixels gives rows top to bottom, as the labels' boxes count them.
    const core::Image plain = draw(false), presented = draw(true);
    EXPECT_LE(widestYellow(plain), 2) << "outside presentation mode the window's arrows are a figure's, 2 pixels";
    EXPECT_GE(widestYellow(presented), 3);
    const int scale = 2;
    const auto labels = app::placeVectorLabels(s, W, H, core::probeVectors(s, *frame.probeHit()), scale);
    ASSERT_EQ(labels.size(), 4u);  // n, l, v, r
    int found = 0;
    for (const app::VectorLabel& l : labels) {
        const auto at = [&](int x, int y) { return &presented.pixels[4 * (std::size_t(y) * W + std::size_t(x))]; };
        const int x0 = l.box.x - scale, y0 = l.box.y - scale;
        if (x0 < 0 || y0 < 0 || x0 + l.box.z + 2 * scale > W || y0 + l.box.w + 2 * scale > H) continue;
        ++found;
        EXPECT_EQ(at(x0, y0)[0] + at(x0, y0)[1] + at(x0, y0)[2], 0) << l.name << ": the box's corner is black";
        int coloured = 0;
        const std::array<std::uint8_t, 3> c{core::toUnorm8(l.color.r), core::toUnorm8(l.color.g), core::toUnorm8(l.color.b)};
        for (int y = y0; y < y0 + l.box.w + 2 * scale; ++y)
            for (int x = x0; x < x0 + l.box.z + 2 * scale; ++x) coloured += at(x, y)[0] == c[0] && at(x, y)[1] == c[1] && at(x, y)[2] == c[2];
        EXPECT_GT(coloured, 8) << l.name << " is not written in its colour";
    }
    EXPECT_GE(found, 3);
    EXPECT_NEAR(frame.interfaceScale(1080) * 13.0f, 1080.0f / 40.0f, 0.01f);
    EXPECT_FLOAT_EQ(frame.interfaceScale(300), 1.0f) << "never below the monitor's scale";
    frame.setPresenting(false);
    EXPECT_FLOAT_EQ(frame.interfaceScale(1080), 1.0f);
    frame.scaleInterface(true);
    EXPECT_FLOAT_EQ(frame.interfaceScale(1080), 1.25f);
}
