// The window's frame (app::WindowFrame) on the headless context, 10,000 frames of a turning
// cube under three kinds of light, with the panel open, the lights' gizmos and a probe: after the
// first 100 frames neither the process's resident memory nor the number of live GL objects grows.
#include "app/WindowFrame.h"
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

}  // namespace

TEST(WindowFrame, TenThousandFramesKeepMemoryAndGlObjectsAfterTheFirstHundred) {
    platform::EglContext context;
    constexpr int W = 160, H = 120;
    app::WindowFrame frame(std::nullopt, 1.0f);
    render::Framebuffer target(W, H);
    core::SceneState s;
    core::applyStage(s, core::Stage::Lights);  // a directional, a point and a spot light: every gizmo
    s.object = core::ObjectKind::Cube;          // light to draw: 10,000 frames in seconds
    s.width = W;
    s.height = H;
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
