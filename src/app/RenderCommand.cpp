// `lightlab render`: a picture, a figure or a turntable, headless.
#include "app/CommandSupport.h"
#include "app/Commands.h"
#include "app/Headless.h"
#include "core/Crop.h"
#include "core/Lighting.h"
#include "core/Revolution.h"
#include "core/Text.h"
#include "core/Translate.h"
#include "io/Animation.h"
#include "io/AtomicFile.h"
#include "io/Png.h"
#include "io/SceneFile.h"
#include "platform/MemoryLimit.h"

#include <array>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace lightlab::app {
namespace {

// A number as a stream writes it (std::cout << v), for a message.
template <class T>
std::string streamed(T v) {
    std::ostringstream text;
    text << v;
    return text.str();
}

// The parts of a "wrote" line's parentheses, joined by ", ".
std::string joined(const std::vector<std::string>& parts) {
    std::string out;
    for (const std::string& part : parts)
        if (!part.empty()) out.append(out.empty() ? "" : ", ").append(part);
    return out;
}

// A turntable that cannot fit in memory is refused before its first frame: a GIF keeps every frame
// until its colours are counted, WebP's encoder a few frames and what it has encoded.
void checkTurntableMemory(const CommandLine& c) {
    const std::uint64_t frame = std::uint64_t(c.state.width) * std::uint64_t(c.state.height) * 4;
    const bool gif = *io::animationFormatFromPath(c.output) == io::AnimationFormat::Gif;
    const std::uint64_t needed = gif ? frame * std::uint64_t(c.turntable) + frame : frame * 4 + frame / 2 * std::uint64_t(c.turntable);
    const std::uint64_t free = platform::memoryAvailable();
    const std::uint64_t forGl = std::uint64_t(256) << 20;  // the driver's own and the framebuffers'
    if (needed + forGl <= free) return;
    const std::string format =
        gif ? core::trn("out of memory: %d frame of %s x %s into a GIF need about %s, and about %s are free; give fewer "
                        "--turntable frames or a smaller --width and --height, or write .webp (encoded frame by frame)",
                        "out of memory: %d frames of %s x %s into a GIF need about %s, and about %s are free; give fewer "
                        "--turntable frames or a smaller --width and --height, or write .webp (encoded frame by frame)",
                        c.turntable)
            : core::trn("out of memory: %d frame of %s x %s into WebP need about %s, and about %s are free; give fewer "
                        "--turntable frames or a smaller --width and --height",
                        "out of memory: %d frames of %s x %s into WebP need about %s, and about %s are free; give fewer "
                        "--turntable frames or a smaller --width and --height",
                        c.turntable);
    throw std::runtime_error(core::fill(format, {std::to_string(c.state.width), std::to_string(c.state.height), megabytes(needed),
                                                 megabytes(free > forGl ? free - forGl : 0)}));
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
            progress.report(std::size_t(i + 1), core::fill(core::tr("turntable frame %s of %s (finding the crop)"),
                                                           {std::to_string(i + 1), std::to_string(c.turntable)}));
        }
        rect = cropRect(drawn, frame, *c.crop);
    }
    const io::AnimationFormat format = *io::animationFormatFromPath(c.output);  // checked with the options
    io::AnimationWriter writer(c.output, format, rect.width, rect.height, c.fps, frame.transparentBackground);
    for (int i = 0; i < c.turntable; ++i) {
        core::Image image = draw(i);
        writer.add(c.crop ? core::cropped(image, rect, backgroundPixel(frame)) : image);
        progress.report(std::size_t(c.turntable) * (passes - 1) + std::size_t(i + 1),
                        core::fill(core::tr("turntable frame %s of %s"), {std::to_string(i + 1), std::to_string(c.turntable)}));
    }
    writer.finish();
    return rect;
}

// "cropped from 800 x 600 at 194,106 with a margin of 8" where --crop cut the picture, else nothing.
std::string croppedText(const CommandLine& c, const core::PixelRect& r) {
    if (!c.crop) return {};
    return core::fill(core::tr("cropped from %s x %s at %s,%s with a margin of %s"),
                      {std::to_string(c.state.width), std::to_string(c.state.height), std::to_string(r.x), std::to_string(r.y),
                       std::to_string(*c.crop)});
}

// "300 dpi: 67.7 x 50.8 mm printed" where a resolution is written, else nothing.
std::string printedSize(int width, int height, double dpi) {
    if (dpi <= 0.0) return {};
    char number[3][32];
    std::snprintf(number[0], sizeof number[0], "%g", dpi);
    std::snprintf(number[1], sizeof number[1], "%.1f", width / dpi * 25.4);
    std::snprintf(number[2], sizeof number[2], "%.1f", height / dpi * 25.4);
    return core::fill(core::tr("%s dpi: %s x %s mm printed"), {number[0], number[1], number[2]});
}
}  // namespace

int runRender(const CommandLine& c) {
    const core::SceneState& state = c.state;
    if (state.effectiveObject() != core::ObjectKind::Cube) {
        const std::size_t triangles = core::revolutionTriangleCount(state.effectiveStacks(), state.effectiveSlices());
        if (triangles > 2'000'000)  // seconds of work: say so before it starts
            std::cerr << "lightlab: "
                      << core::trn("building and drawing %d triangle ...", "building and drawing %d triangles ...",
                                   static_cast<long long>(triangles))
                      << std::endl;
    }
    if (c.turntable > 0) checkTurntableMemory(c);
    Headless headless(state, c.compare.has_value());
    const std::string driver = render::Renderer::contextDescription();
    if (c.turntable > 0) {
        const core::PixelRect rect = writeTurntable(headless, c);
        const std::string rate = io::frameRateText(io::animationFormatFromPath(c.output).value_or(io::AnimationFormat::Gif), c.fps,
                                                   std::size_t(c.turntable));
        const std::string frames = core::fill(core::trn("%d frame of %s x %s at %s", "%d frames of %s x %s at %s", c.turntable),
                                              {std::to_string(rect.width), std::to_string(rect.height), rate});
        const std::string turn = core::fill(core::tr("rot_y from %s degrees in steps of %s"),
                                            {streamed(state.rotateY), streamed(360.0 / c.turntable)});
        const std::string stage = core::fill(core::tr("stage %s"), {core::stageName(state.stage)});
        std::cout << "lightlab: "
                  << core::fill(core::tr("wrote %s (%s)"),
                                {absolute(c.output), joined({frames, croppedText(c, rect), turn, stage, driver})})
                  << std::endl;
    } else {
        core::Image picture = headless.draw(state, c.compare, {c.vectorsAt, c.gizmos});
        if (state.transparentBackground) core::unpremultiply(picture);
        core::PixelRect rect{0, 0, state.width, state.height};
        if (c.crop) {
            rect = cropRect(core::drawnBounds(picture, backgroundPixel(state)), state, *c.crop);
            picture = core::cropped(picture, rect, backgroundPixel(state));
        }
        io::writePng(c.output, picture, state.transparentBackground, c.dpi);
        const std::string size = std::to_string(rect.width).append(" x ").append(std::to_string(rect.height));
        const std::string stage = core::fill(core::tr("stage %s"), {core::stageName(state.stage)});
        std::cout << "lightlab: "
                  << core::fill(core::tr("wrote %s (%s)"),
                                {absolute(c.output),
                                 joined({size, croppedText(c, rect), printedSize(rect.width, rect.height, c.dpi), stage, driver})})
                  << std::endl;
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
        std::cout << "lightlab: "
                  << core::fill(core::tr("wrote %s (the scene: lightlab render --scene %s draws this picture again)"),
                                {absolute(c.saveScene), core::escaped(c.saveScene)})
                  << std::endl;
    }
    return 0;
}

}  // namespace lightlab::app
