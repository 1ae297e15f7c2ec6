// `lightlab render`: a picture, a figure or a turntable, headless.
#include "app/CommandSupport.h"
#include "app/Commands.h"
#include "app/Headless.h"
#include "core/Crop.h"
#include "core/Lighting.h"
#include "core/Revolution.h"
#include "core/Text.h"
#include "io/Animation.h"
#include "io/AtomicFile.h"
#include "io/Png.h"
#include "io/SceneFile.h"
#include "platform/MemoryLimit.h"

#include <array>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>

namespace lightlab::app {
namespace {

// A turntable that cannot fit in memory is refused before its first frame: a GIF keeps every frame
// until its colours are counted, WebP's encoder a few frames and what it has encoded.
void checkTurntableMemory(const CommandLine& c) {
    const std::uint64_t frame = std::uint64_t(c.state.width) * std::uint64_t(c.state.height) * 4;
    const bool gif = *io::animationFormatFromPath(c.output) == io::AnimationFormat::Gif;
    const std::uint64_t needed = gif ? frame * std::uint64_t(c.turntable) + frame : frame * 4 + frame / 2 * std::uint64_t(c.turntable);
    const std::uint64_t free = platform::memoryAvailable();
    const std::uint64_t forGl = std::uint64_t(256) << 20;  // the driver's own and the framebuffers'
    if (needed + forGl <= free) return;
    throw std::runtime_error("out of memory: " + std::to_string(c.turntable) + " frames of " + std::to_string(c.state.width) +
                             " x " + std::to_string(c.state.height) + " into " + (gif ? "a GIF" : "WebP") + " need about " +
                             megabytes(needed) + ", and about " + megabytes(free > forGl ? free - forGl : 0) +
                             " are free; give fewer --turntable frames or a smaller --width and --height" +
                             (gif ? ", or write .webp (encoded frame by frame)" : ""));
}

// --turntable: N frames, rot_y turning 360/N degrees a frame from the state's, each the picture
// `render --rotate-y` gives at its angle, into a GIF or WebP; a progress line on stderr.
// The background's RGBA as the picture holds it (alpha 0 where it is transparent).
std::array<std::uint8_t, 4> backgroundPixel(const core::SceneState& s) {
    if (s.transparentBackground) return {0, 0, 0, 0};
    return {core::toUnorm8(s.background.r), core::toUnorm8(s.background.g), core::toUnorm8(s.background.b), 255};
}

// --crop: what is drawn in the picture, with the margin; the whole picture where nothing is.
core::PixelRect cropRect(const std::optional<core::PixelRect>& drawn, const core::SceneState& s, int margin) {
    return drawn ? core::withMargin(*drawn, margin) : core::PixelRect{0, 0, s.width, s.height};
}

// --turntable: N frames, rot_y turning 360/N degrees a frame from the state's, each the picture
// `render --rotate-y` gives at its angle, into a GIF or WebP; a progress line on stderr. With
// --crop, a first pass finds what every frame draws, and each is cut to that one rectangle.
// Returns the rectangle of the picture that the frames hold.
core::PixelRect writeTurntable(Headless& headless, const CommandLine& c) {
    core::SceneState frame = c.state;
    const auto draw = [&](int i) {
        frame.rotateY = float(double(c.state.rotateY) + 360.0 * i / c.turntable);
        core::Image image = headless.draw(frame, c.compare, {std::nullopt, c.gizmos});
        if (frame.transparentBackground) core::unpremultiply(image);
        return image;
    };
    const std::size_t passes = c.crop ? 2 : 1;
    const ProgressLine progress(std::size_t(c.turntable) * passes, 4);
    core::PixelRect rect{0, 0, frame.width, frame.height};
    if (c.crop) {
        std::optional<core::PixelRect> drawn;
        for (int i = 0; i < c.turntable; ++i) {
            if (auto r = core::drawnBounds(draw(i), backgroundPixel(frame))) drawn = drawn ? core::united(*drawn, *r) : *r;
            progress.report(std::size_t(i + 1), "turntable frame " + std::to_string(i + 1) + " of " +
                                                    std::to_string(c.turntable) + " (finding the crop)");
        }
        rect = cropRect(drawn, frame, *c.crop);
    }
    const io::AnimationFormat format = *io::animationFormatFromPath(c.output);  // checked with the options
    io::AnimationWriter writer(c.output, format, rect.width, rect.height, c.fps, frame.transparentBackground);
    for (int i = 0; i < c.turntable; ++i) {
        core::Image image = draw(i);
        writer.add(c.crop ? core::cropped(image, rect, backgroundPixel(frame)) : image);
        progress.report(std::size_t(c.turntable) * (passes - 1) + std::size_t(i + 1),
                        "turntable frame " + std::to_string(i + 1) + " of " + std::to_string(c.turntable));
    }
    writer.finish();
    return rect;
}

// ", cropped from 800 x 600 at 194,106" where --crop cut the picture.
std::string croppedText(const CommandLine& c, const core::PixelRect& r) {
    if (!c.crop) return {};
    return ", cropped from " + std::to_string(c.state.width) + " x " + std::to_string(c.state.height) + " at " +
           std::to_string(r.x) + "," + std::to_string(r.y) + " with a margin of " + std::to_string(*c.crop);
}

// ", 300 dpi: 67.7 x 50.8 mm printed" where a resolution is written, else nothing.
std::string printedSize(int width, int height, double dpi) {
    if (dpi <= 0.0) return {};
    char text[96];
    std::snprintf(text, sizeof text, ", %g dpi: %.1f x %.1f mm printed", dpi, width / dpi * 25.4, height / dpi * 25.4);
    return text;
}
}  // namespace

int runRender(const CommandLine& c) {
    const core::SceneState& state = c.state;
    if (state.effectiveObject() != core::ObjectKind::Cube) {
        const std::size_t triangles = core::revolutionTriangleCount(state.effectiveStacks(), state.effectiveSlices());
        if (triangles > 2'000'000)  // seconds of work: say so before it starts
            std::cerr << "lightlab: building and drawing " << triangles << " triangles ..." << std::endl;
    }
    if (c.turntable > 0) checkTurntableMemory(c);
    Headless headless(state, c.compare.has_value());
    const std::string driver = render::Renderer::contextDescription();
    if (c.turntable > 0) {
        const core::PixelRect rect = writeTurntable(headless, c);
        std::cout << "lightlab: wrote " << absolute(c.output) << " (" << c.turntable << " frames of " << rect.width << " x "
                  << rect.height << " at "
                  << io::frameRateText(io::animationFormatFromPath(c.output).value_or(io::AnimationFormat::Gif), c.fps,
                                       std::size_t(c.turntable))
                  << croppedText(c, rect) << ", rot_y from " << state.rotateY << " degrees in steps of "
                  << 360.0 / c.turntable << ", stage " << core::stageName(state.stage) << ", " << driver << ")" << std::endl;
    } else {
        core::Image picture = headless.draw(state, c.compare, {c.vectorsAt, c.gizmos});
        if (state.transparentBackground) core::unpremultiply(picture);
        core::PixelRect rect{0, 0, state.width, state.height};
        if (c.crop) {
            rect = cropRect(core::drawnBounds(picture, backgroundPixel(state)), state, *c.crop);
            picture = core::cropped(picture, rect, backgroundPixel(state));
        }
        io::writePng(c.output, picture, state.transparentBackground, c.dpi);
        std::cout << "lightlab: wrote " << absolute(c.output) << " (" << rect.width << " x " << rect.height
                  << croppedText(c, rect) << printedSize(rect.width, rect.height, c.dpi) << ", stage "
                  << core::stageName(state.stage) << ", " << driver << ")" << std::endl;
        if (c.vectorsAt) {
            // The terms at the pixel, as `lightlab probe --at X,Y` prints them (on the picture
            // without the lines).
            const auto [x, y] = *c.vectorsAt;
            const auto px = headless.draw(state).at(x, y);
            writeProbe(std::cout, state, headless.mesh(state), x, y, glm::vec3(px[0], px[1], px[2]));
            std::cout << std::flush;
        }
    }
    if (!c.saveScene.empty()) {
        writeTextFile(c.saveScene, io::writeScene(state, io::folderOf(c.saveScene), c.compare ? &*c.compare : nullptr));
        std::cout << "lightlab: wrote " << absolute(c.saveScene) << " (the scene: lightlab render --scene "
                  << core::escaped(c.saveScene) << " draws this picture again)" << std::endl;
    }
    return 0;
}

}  // namespace lightlab::app
