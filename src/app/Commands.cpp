#include "app/Commands.h"

#include "core/Check.h"
#include "core/Input.h"
#include "core/Parameters.h"
#include "core/RayCast.h"
#include "core/Species.h"
#include "core/Text.h"
#include "io/MeshFile.h"
#include "io/AtomicFile.h"
#include "io/Animation.h"
#include "io/PatternFile.h"
#include "io/SceneFile.h"
#include "io/Png.h"
#include "platform/EglContext.h"
#include "platform/GlfwWindow.h"
#include "platform/MemoryLimit.h"
#include "render/Framebuffer.h"
#include "render/GpuMesh.h"
#include "render/Renderer.h"
#include "core/Gizmos.h"
#include "app/CheckRenders.h"
#include "app/CheckReport.h"
#include "app/Outputs.h"
#include "app/EggFigure.h"
#include "app/Explain.h"
#include "app/WindowFrame.h"
#include "ui/ImGuiLayer.h"
#include "ui/Label.h"
#include "ui/Panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unistd.h>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <iostream>
#include <optional>
#include <ostream>
#include <sstream>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

namespace lightlab::app {
namespace {

// A path for a message: absolute, with control characters escaped.
std::string absolute(const std::string& path) {
    return core::escaped(std::filesystem::absolute(path).lexically_normal().string(), core::MESSAGE_LIMIT / 2);
}

std::string megabytes(std::size_t bytes) { return std::to_string((bytes + (1 << 20) - 1) >> 20) + " MiB"; }

// The memory the object's mesh takes (vertices and indices), for messages before and after.
std::size_t meshBytes(const core::SceneState& s) {
    if (s.effectiveObject() == core::ObjectKind::Cube) return 0;
    const std::size_t stacks = std::size_t(s.effectiveStacks()), slices = std::size_t(s.effectiveSlices());
    return (stacks + 1) * (slices + 1) * sizeof(core::Vertex) + core::revolutionTriangleCount(int(stacks), int(slices)) * 12;
}

// Runs `work`; out of memory there becomes one line saying what ran out and what to do.
template <class Work>
auto withMemory(const std::string& what, std::size_t bytes, const std::string& advice, Work work) {
    try {
        return work();
    } catch (const std::bad_alloc&) {
        throw std::runtime_error("out of memory " + what + (bytes ? " (about " + megabytes(bytes) + ")" : "") + "; " +
                                 advice);
    }
}

std::string meshAdvice(const core::SceneState& s) {
    return "try smaller --stacks and --slices (now " + std::to_string(s.effectiveStacks()) + " and " +
           std::to_string(s.effectiveSlices()) + ")";
}

std::string pictureAdvice(const core::SceneState& s) {
    return "try a smaller --width and --height (now " + std::to_string(s.width) + " x " + std::to_string(s.height) + ")";
}

// Where the driver offers fewer samples a pixel than asked: what is drawn instead.
std::string fewerSamples(int asked, int offered) {
    return "lightlab: the driver offers at most " + std::to_string(offered) + " samples a pixel: " +
           std::to_string(asked) + " asked (--samples), " + std::to_string(offered) + " drawn";
}

// What a figure draws over the picture (render's --show-vectors and --gizmos): the window's lines.
struct FigureLines {
    std::optional<std::pair<int, int>> vectorsAt;  // the pixel whose surface point shows its vectors
    bool gizmos = false;
};

// Headless drawing (EGL): one context, renderer and framebuffer for every picture of a command
// (a turntable's frames).
class Headless {
public:
    explicit Headless(const core::SceneState& state, bool comparison = false)
        // A comparison's halves have their samples: they are copied into a plain picture (a copy
        // into a multisampled one is not GL 3.3's).
        : mFramebuffer(state.width, state.height, comparison ? 1 : state.samples) {
        if (!comparison && mFramebuffer.samples() < state.samples)
            std::cerr << fewerSamples(state.samples, mFramebuffer.samples()) << std::endl;
    }
    // The state's picture, as `lightlab render` writes it (the background's alpha 0 where it is
    // transparent, edge pixels multiplied by their coverage); with a figure's lines over it, and
    // the vectors' labels.
    core::Image draw(const core::SceneState& state, const std::optional<core::Comparison>& comparison = std::nullopt,
                     const FigureLines& figure = {}) {
        std::vector<core::ProbeVector> vectors;
        core::Mesh lines = core::lightGizmos(state, figure.gizmos ? core::ALL_LIGHT_GIZMOS : 0);
        if (figure.vectorsAt)
            if (auto hit = core::castPixel(mesh(state), state, figure.vectorsAt->first, figure.vectorsAt->second)) {
                vectors = core::probeVectors(state, *hit);
                core::append(lines, core::probeArrows(state, *hit));
            }
        std::vector<glm::vec3> linePoints;  // where the lines lie: the multisampled region must hold them
        for (const core::Vertex& v : lines.vertices) linePoints.push_back(v.position);
        mFramebuffer.bind();
        withMemory("building and drawing the " + std::string(core::objectName(state.effectiveObject())), meshBytes(state),
                   meshAdvice(state), [&] {
                       drawPicture(mRenderer, state, comparison, state.width, state.height, mHalves, linePoints);
                   });
        // A figure's lines: 2 pixels wide at 600 rows, wider on a taller picture, outlined.
        if (!lines.vertices.empty())
            mRenderer.drawOverlay(render::GpuMesh(lines), state, state.width, state.height,
                                  std::max(2.0f, float(state.height) / 300.0f));
        mFramebuffer.resolve(mRenderer.drawnRegion());
        core::Image image = withMemory("reading the picture back", std::size_t(state.width) * std::size_t(state.height) * 4,
                                       pictureAdvice(state), [&] { return render::readPixels(state.width, state.height); });
        labelVectors(image, state, vectors);
        return image;
    }
    // The object's mesh for a state (built again only when its parameters change).
    const core::Mesh& mesh(const core::SceneState& state) {
        const core::MeshParams params = core::meshParams(state);
        if (!mMesh || !(mMeshParams == params)) {
            mMesh = core::makeObjectMesh(params);
            mMeshParams = params;
        }
        return *mMesh;
    }

private:
    // Each vector's name in its arrow's colour (over a dark shadow) beyond its tip, moved further
    // out where an earlier label is in the way (n, l and r can point the same way).
    static void labelVectors(core::Image& image, const core::SceneState& state, const std::vector<core::ProbeVector>& vectors) {
        const int scale = std::max(1, state.height / 300);
        const glm::mat4 toClip = core::projectionMatrix(state.width, state.height, state.zoom) * core::viewMatrix(state.eye);
        const auto toPixel = [&](glm::vec3 world) -> std::optional<glm::vec2> {
            const glm::vec4 clip = toClip * glm::vec4(world, 1.0f);
            if (clip.w <= 0.0f) return std::nullopt;
            return glm::vec2((clip.x / clip.w + 1.0f) * 0.5f * float(state.width), (1.0f - clip.y / clip.w) * 0.5f * float(state.height));
        };
        std::vector<glm::ivec4> placed;  // x, y, width, height
        for (const core::ProbeVector& v : vectors) {
            const auto tip = toPixel(v.tip()), from = toPixel(v.from);
            if (!tip || !from) continue;
            const int w = ui::labelWidth(v.name, scale), h = ui::labelHeight(scale);
            const glm::vec2 along = glm::length(*tip - *from) > 1.0f ? glm::normalize(*tip - *from) : glm::vec2(0, -1);
            glm::ivec4 box{};
            for (int step = 1; step <= 12; ++step) {
                const glm::vec2 c = *tip + along * (float(step) * 0.6f * float(h)) + glm::vec2(step > 6 ? float(h) : 0.0f, 0.0f);
                box = {int(c.x) - w / 2, int(c.y) - h / 2, w, h};
                const bool free = std::none_of(placed.begin(), placed.end(), [&](const glm::ivec4& o) {
                    return box.x < o.x + o.z + scale && o.x < box.x + box.z + scale && box.y < o.y + o.w && o.y < box.y + box.w;
                });
                if (free) break;
            }
            placed.push_back(box);
            const std::array<std::uint8_t, 3> color{core::toUnorm8(v.color.r), core::toUnorm8(v.color.g), core::toUnorm8(v.color.b)};
            ui::drawLabel(image, box.x + scale, box.y + scale, v.name, scale, 0, 1 << 30, {0, 0, 0});
            ui::drawLabel(image, box.x, box.y, v.name, scale, 0, 1 << 30, color);
        }
    }

    platform::EglContext mContext;  // before any GL object
    render::Renderer mRenderer;
    render::Framebuffer mFramebuffer;
    Halves mHalves;
    std::optional<core::Mesh> mMesh;
    core::MeshParams mMeshParams;
};

// Renders the state headless into an image (what `lightlab render` writes); `driver` gets
// GL_RENDERER / GL_VERSION while the context is still there.
core::Image renderHeadless(const core::SceneState& state, std::string* driver = nullptr,
                           const std::optional<core::Comparison>& comparison = std::nullopt) {
    Headless headless(state, comparison.has_value());
    core::Image image = headless.draw(state, comparison);
    if (driver) *driver = render::Renderer::contextDescription();
    return image;
}

// The next free lightlab-KIND-NNN.EXT in dir; with a FILE given (-o, --scene-out), FILE first,
// then FILE's stem numbered (shot.png, shot-002.png, ...), so that no file overwrites another.
std::string nextNumberedPath(const std::string& dir, const std::string& given, const std::string& kind,
                             const std::string& extension) {
    const std::filesystem::path first = given;
    if (!given.empty() && !std::filesystem::exists(first)) return given;
    for (int n = given.empty() ? 1 : 2;; ++n) {
        char number[16];
        std::snprintf(number, sizeof number, "%03d", n);
        const std::filesystem::path p =
            given.empty() ? std::filesystem::path(dir) / ("lightlab-" + kind + "-" + std::string(number) + extension)
                          : first.parent_path() / (first.stem().string() + "-" + number + first.extension().string());
        if (!std::filesystem::exists(p)) return p.string();
    }
}

// Writes the text to path atomically (a temporary file, then a rename): whole or not at all.
void writeTextFile(const std::string& path, const std::string& text) {
    io::writeFileAtomically(path, [&](std::FILE* file) {
        if (std::fputs(text.c_str(), file) < 0) throw std::runtime_error("cannot write " + absolute(path));
    });
}

// A progress line on stderr for work of `total` steps: overwritten at each step on a terminal,
// else written `reports` times (and at the last step), so that a log is not flooded.
class ProgressLine {
public:
    ProgressLine(std::size_t total, std::size_t reports)
        : mTotal(total), mEvery(std::max<std::size_t>(1, total / reports)), mTerminal(isatty(fileno(stderr))) {}
    // After step `done` (1 to total): "lightlab: " and the text.
    void report(std::size_t done, const std::string& text) const {
        const bool last = done == mTotal;
        if (mTerminal) std::cerr << "\rlightlab: " << text << (last ? "\n" : "") << std::flush;
        else if (done % mEvery == 0 || last) std::cerr << "lightlab: " << text << std::endl;
    }

private:
    std::size_t mTotal, mEvery;
    bool mTerminal;
};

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
void writeTurntable(Headless& headless, const CommandLine& c) {
    core::SceneState frame = c.state;
    const io::AnimationFormat format = *io::animationFormatFromPath(c.output);  // checked with the options
    io::AnimationWriter writer(c.output, format, frame.width, frame.height, c.fps, frame.transparentBackground);
    const ProgressLine progress(std::size_t(c.turntable), 4);
    for (int i = 0; i < c.turntable; ++i) {
        frame.rotateY = float(double(c.state.rotateY) + 360.0 * i / c.turntable);
        core::Image image = headless.draw(frame, c.compare, {std::nullopt, c.gizmos});
        if (frame.transparentBackground) core::unpremultiply(image);
        writer.add(image);
        progress.report(std::size_t(i + 1), "turntable frame " + std::to_string(i + 1) + " of " + std::to_string(c.turntable));
    }
    writer.finish();
}

// The differences' picture of a check, each panel named at its top.
void labelCheckPanels(core::Image& diff, const core::CheckResult& r) {
    const int panels = diff.width / std::max(1, r.found.width);
    const int scale = std::max(1, r.found.height / 300);
    const std::string mistake = "with the mistake " + std::string(core::mistakeName(r.mistake));
    const std::vector<std::string> names =
        panels == 4 ? std::vector<std::string>{"yours", "lightlab's", mistake, "differences from lightlab's"}
                    : std::vector<std::string>{"yours", "lightlab's", "differences from lightlab's"};
    for (int i = 0; i < panels && i < int(names.size()); ++i) {
        const int x = i * r.found.width + 4 * scale, y = 4 * scale;
        ui::drawLabel(diff, x + scale, y + scale, names[std::size_t(i)], scale, i * r.found.width, (i + 1) * r.found.width, {0, 0, 0});
        ui::drawLabel(diff, x, y, names[std::size_t(i)], scale, i * r.found.width, (i + 1) * r.found.width, {255, 255, 255});
    }
}

}  // namespace

int runView(const CommandLine& c) {
    core::SceneState state = c.state;
    platform::GlfwWindow window(state.width, state.height, windowTitle(state));  // before any GL object
    WindowFrame frame(c.compare, c.uiScale > 0.0f ? c.uiScale : window.contentScale());
    platform::GlfwImGui imguiInput(window);
    bool panelShown = c.panel, keysShown = false;
    std::cout << "lightlab: " << render::Renderer::contextDescription() << "\nkeys and mouse:";
    for (const core::KeyHelp& k : core::keyHelp()) std::cout << (&k == core::keyHelp().data() ? " " : ", ") << k.keys << " " << k.does;
    std::cout << std::endl;
    // Each frame: the picture exactly as `lightlab render` draws it, copied into the back buffer
    // (the window's own pixel format must not round differently from the PNG's), then the lines
    // and the panel over it.
    int panelFrames = 0;  // frames still to draw for the panel to settle after an event
    auto drawPanel = [&](int width, int height, bool fresh = false) {
        if (!panelShown && !keysShown) return;
        if (!keysShown && !fresh && !imguiInput.pending()) {
            const auto [x, y] = window.cursor();
            if (frame.reusePanel(x, y)) return;  // the user is elsewhere: the panel as it was drawn
        }
        imguiInput.newFrame();
        if (frame.panel(state, width, height, panelShown, keysShown, fresh)) {
            window.setTitle(windowTitle(state));
            panelFrames = 2;
        }
    };
    auto saveScreenshot = [&](const core::Image& image) {
        const std::string path = nextNumberedPath(c.screenshotDir, c.output, "screenshot", ".png");
        try {
            io::writePng(path, image);
            std::cout << "lightlab: saved screenshot " << absolute(path) << std::endl;
        } catch (const std::exception& e) {
            std::cerr << "lightlab: " << e.what() << std::endl;  // the window goes on
        }
    };
    bool dirty = true;
    int samplesSaid = 1;  // the --samples (or F7's) the driver's fewer samples were last said for
    while (!window.shouldClose()) {
        if (state.samples > render::maxSamples() && state.samples != samplesSaid) {
            std::cerr << fewerSamples(state.samples, render::maxSamples()) << std::endl;
            samplesSaid = state.samples;
        }
        int width = 0, height = 0;
        window.framebufferSize(width, height);
        if (window.takeDamage()) dirty = true;
        if ((dirty || panelFrames > 0) && width > 0 && height > 0) {  // a minimised window has a 0 x 0 framebuffer
            if (panelFrames > 0) --panelFrames;
            frame.picture(state, width, height, 0);
            frame.followProbe(state, width, height);
            frame.overlay(state, width, height);
            drawPanel(width, height);
            window.swapBuffers();
            dirty = false;
        }
        if (panelFrames > 0 || !frame.pictureIsFor(state)) {
            window.pollEvents();  // the panel changed the state or is settling: draw again at once
            dirty = true;
        } else if (panelShown && frame.panelStale()) {
            window.waitEvents(0.1);  // the panel's numbers are behind: draw it again soon
            dirty = true;
        } else {
            window.waitEvents();
        }
        if (window.takeActivity() && panelShown) panelFrames = std::max(panelFrames, 2);  // the panel may answer
        window.framebufferSize(width, height);
        const bool panelHasMouse = panelShown && ui::ImGuiLayer::wantsMouse();
        for (const platform::Pointer& p : window.takePointer()) {
            if (panelHasMouse) continue;  // a drag on the panel is the panel's
            if (p.kind == platform::Pointer::Kind::Click) {
                // Ctrl+click: a probe pinned where the ray meets the object, or none on the background.
                if (width <= 0 || height <= 0 || p.x < 0 || p.x >= width || p.y < 0 || p.y >= height) continue;
                frame.picture(state, width, height, 0);
                std::cout << frame.click(state, width, height, p.x, p.y) << std::flush;
                dirty = true;
                continue;
            }
            const bool changed = p.kind == platform::Pointer::Kind::Wheel ? core::applyWheel(state, p.steps)
                                                                          : core::applyDrag(state, p.drag, p.dx, p.dy, height);
            if (changed) {
                if (p.drag == core::Drag::Turn) window.setTitle(windowTitle(state));
                dirty = true;
            }
        }
        const bool panelHasKeys = panelShown && ui::ImGuiLayer::wantsKeyboard();
        for (core::Key key : window.takeKeys()) {
            if (panelHasKeys) continue;  // typed into a field of the panel
            const auto action = core::actionForKey(key);
            if (!action) continue;
            if (*action == core::Action::Quit) {
                window.close();
            } else if (*action == core::Action::ToggleLightGizmos) {
                unsigned& kinds = frame.panelWidgets().lightGizmos;
                kinds = kinds ? 0 : core::ALL_LIGHT_GIZMOS;
                dirty = true;
            } else if (*action == core::Action::ToggleKeyHelp) {
                keysShown = !keysShown;
                dirty = true;
                panelFrames = 2;
            } else if (*action == core::Action::TogglePanel) {
                panelShown = !panelShown;
                imguiInput.discardKeys();  // this Tab is not the panel's (nor a key held before it)
                dirty = true;
                panelFrames = 2;
            } else if (*action == core::Action::NextPattern) {
                io::nextPatternPreset(state);
                window.setTitle(windowTitle(state));
                dirty = true;
            } else if (*action == core::Action::ToggleFullScreen) {
                window.toggleFullScreen();
                dirty = true;
            } else if (*action == core::Action::SaveScene) {
                // The scene of the picture the window shows: its size is the framebuffer's.
                window.framebufferSize(width, height);
                const core::SceneState saved = shownAt(state, width, height);
                const std::string dir = c.output.empty() ? c.screenshotDir : io::folderOf(c.output).string();
                const std::string path = nextNumberedPath(dir, c.sceneOut, "scene", ".toml");
                try {
                    writeTextFile(path, io::writeScene(saved, io::folderOf(path), c.compare ? &*c.compare : nullptr));
                    std::cout << "lightlab: saved scene " << absolute(path) << " (lightlab render --scene "
                              << core::escaped(path) << " draws this picture)" << std::endl;
                } catch (const std::exception& e) {
                    std::cerr << "lightlab: " << e.what() << std::endl;  // the window goes on
                }
            } else if (*action == core::Action::Screenshot || *action == core::Action::ScreenshotWindow) {
                // Read the back buffer after the copy (F12: what `render` draws) or after the
                // panel too (Shift+F12: the window as it looks), before the swap.
                window.framebufferSize(width, height);
                if (width <= 0 || height <= 0) continue;
                frame.picture(state, width, height, 0);
                if (*action == core::Action::ScreenshotWindow) {
                    frame.overlay(state, width, height);
                    drawPanel(width, height, true);  // the panel as it is now
                }
                glReadBuffer(GL_BACK);
                saveScreenshot(render::readPixels(width, height));
                window.swapBuffers();
            } else if (core::applyAction(state, *action)) {
                window.setTitle(windowTitle(state));
                dirty = true;
            }
        }
        if (!panelShown) imguiInput.discardKeys();  // no field to type into
        if (imguiInput.pending()) panelFrames = std::max(panelFrames, 1);  // a key the panel has yet to see
    }
    return 0;
}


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
        writeTurntable(headless, c);
        std::cout << "lightlab: wrote " << absolute(c.output) << " (" << c.turntable << " frames of " << state.width << " x "
                  << state.height << " at " << c.fps << " fps, rot_y from " << state.rotateY << " degrees in steps of "
                  << 360.0 / c.turntable << ", stage " << core::stageName(state.stage) << ", " << driver << ")" << std::endl;
    } else {
        core::Image picture = headless.draw(state, c.compare, {c.vectorsAt, c.gizmos});
        if (state.transparentBackground) core::unpremultiply(picture);
        io::writePng(c.output, picture, state.transparentBackground);
        std::cout << "lightlab: wrote " << absolute(c.output) << " (" << state.width << " x " << state.height << ", stage "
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

int runExport(const CommandLine& c) {
    const core::MeshParams params = core::meshParams(c.state);
    core::Mesh mesh = withMemory("building the " + std::string(core::objectName(params.object)) + " mesh",
                                 meshBytes(c.state), meshAdvice(c.state), [&] { return core::makeObjectMesh(params); });
    const io::MeshFormat format = *io::meshFormatFromPath(c.output);  // checked with the options
    io::MeshFileOptions options{c.scale, nullptr};
    core::Image texture;
    if (const core::Ornament* ornament = c.state.ornament()) {
        const float length = float(c.state.objectLength());
        if (format == io::MeshFormat::Glb) {
            // A glTF takes the ornament as a texture (and then no vertex colours), crisp at any
            // tessellation: 2048 texels around, 1024 along, finer than the window shows an egg.
            texture = withMemory("baking the ornament's texture", std::size_t(2048) * 1024 * 4,
                                 meshAdvice(c.state) + ", or raise ulimit -v", [&] {
                return core::bakeOrnamentTexture(*ornament, core::objectProfile(params), params.color, length, 2048, 1024);
            });
            options.texture = &texture;
        } else {
            // The other formats: vertex colours, on the same last dye as the picture (--object-color).
            core::Ornament dyed = *ornament;
            dyed.background = params.color;
            core::bakeOrnament(mesh, dyed, length);
        }
    }
    if (mesh.triangleCount() > 1'000'000)  // seconds of work: say so before it starts
        std::cerr << "lightlab: writing " << mesh.triangleCount() << " triangles to " << absolute(c.output) << " ..." << std::endl;
    withMemory("writing " + core::quoted(c.output), 0, meshAdvice(c.state),
               [&] { io::writeMesh(c.output, mesh, format, options); });
    std::cout << "lightlab: wrote " << absolute(c.output) << " (" << core::objectName(params.object) << ", "
              << mesh.vertices.size() << " vertices, " << mesh.triangleCount() << " triangles";
    if (c.scale != 1.0) std::cout << ", scaled by " << c.scale;
    if (options.texture) std::cout << ", the ornament as a " << texture.width << " x " << texture.height << " texture";
    std::cout << ")" << std::endl;
    return 0;
}

int runProbe(const CommandLine& c) {
    const core::Image image = renderHeadless(c.state);
    const auto px = image.at(c.probeX, c.probeY);
    writeProbe(std::cout, c.state, core::makeObjectMesh(core::meshParams(c.state)), c.probeX, c.probeY,
               glm::vec3(px[0], px[1], px[2]));
    std::cout << std::flush;
    return 0;
}

int runCheck(const CommandLine& c) {
    CheckRenders renders;
    const core::CheckRender render = renders.function();
    core::CheckOptions options;
    options.tolerance = c.tolerance;
    options.fovy = c.fovy;
    options.diffImage = !c.output.empty();
    const bool several = c.checkFiles.size() > 1;
    const ProgressLine progress(c.checkFiles.size(), 10);
    int status = 0;
    const std::vector<std::string> diffPaths = differencePaths(c.checkFiles, c.output);
    for (std::size_t i = 0; i < c.checkFiles.size(); ++i) {
        const std::string& file = c.checkFiles[i];
        core::Image picture;
        try {
            picture = io::readPng(file);
        } catch (const std::runtime_error& e) {
            // A file that is not a PNG: said, and the others still checked; the exit status says 2.
            if (c.json) std::cout << checkErrorJson(file, e.what()) << "\n";
            std::cerr << "lightlab: check: " << core::oneLine(e.what()) << std::endl;
            status = 2;
            continue;
        }
        core::CheckResult result = core::checkPicture(picture, c.state, render, options);
        std::string diffPath;
        if (options.diffImage && result.diff.width > 0) {
            diffPath = diffPaths[i];
            labelCheckPanels(result.diff, result);
            io::writePng(diffPath, result.diff);
        }
        std::cout << (c.json ? checkJson(file, result, diffPath) + "\n" : checkReport(file, result, c.tolerance, diffPath, options.diffImage))
                  << std::flush;
        if (result.verdict != core::Verdict::Correct && status == 0) status = 1;
        if (several)
            progress.report(i + 1, "checked " + std::to_string(i + 1) + " of " + std::to_string(c.checkFiles.size()) +
                                       " screenshots (" + std::to_string(renders.drawn()) + " pictures drawn, " +
                                       std::to_string(renders.reused()) + " reused)");
    }
    return status;
}

int runEggs(const CommandLine& c) {
    if (!c.eggsPlot.empty()) {
        std::cerr << "lightlab: drawing 1,400 species and their eggs ..." << std::endl;
        io::writePng(c.eggsPlot, eggMorphospace([](const core::SceneState& s) { return renderHeadless(s); }));
        std::cout << "lightlab: wrote " << absolute(c.eggsPlot) << " (the eggs of 1,400 species by asymmetry and ellipticity)"
                  << std::endl;
        return 0;
    }
    const auto lower = [](std::string t) {
        for (char& ch : t) ch = char(std::tolower(static_cast<unsigned char>(ch)));
        return t;
    };
    const std::string wanted = lower(c.eggsSearch);
    std::vector<const core::Species*> rows;
    for (const core::Species& s : core::speciesTable())
        if (wanted.empty() || lower(s.name + "|" + s.museumName + "|" + s.family + "|" + s.order).find(wanted) != std::string::npos)
            rows.push_back(&s);
    if (rows.empty()) {
        std::string nearest;
        for (const std::string& key : core::nearestSpecies(c.eggsSearch)) nearest.append(nearest.empty() ? "" : ", ").append(key);
        std::cerr << "lightlab: no species of the table matches " << core::quoted(c.eggsSearch) << " (the nearest names: "
                  << nearest << ")" << std::endl;
        return 1;
    }
    // --sort: the name and family alphabetically, the numbers from the smallest.
    const std::string& by = c.eggsSort;
    const auto value = [&](const core::Species* s) -> double {
        if (by == "length") return s->lengthMm();
        if (by == "breadth") return s->breadthMm();
        if (by == "asymmetry") return s->asymmetry;
        if (by == "ellipticity") return s->ellipticity;
        if (by == "eggs") return s->eggs;
        return s->volumeCm3();
    };
    std::stable_sort(rows.begin(), rows.end(), [&](const core::Species* a, const core::Species* b) {
        if (by == "name") return lower(a->key) < lower(b->key);
        if (by == "family") return std::pair(a->family, lower(a->key)) < std::pair(b->family, lower(b->key));
        return value(a) < value(b);
    });
    char line[512];
    if (c.eggsFormat == "csv") {
        std::cout << "name,museum_name,order,family,length_mm,breadth_mm,asymmetry,ellipticity,eggs,volume_cm3\n";
        for (const core::Species* s : rows) {
            std::snprintf(line, sizeof line, "%s,%s,%s,%s,%.2f,%.2f,%.4f,%.4f,%d,%.3f\n", s->key.c_str(), s->museumName.c_str(),
                          s->order.c_str(), s->family.c_str(), s->lengthMm(), s->breadthMm(), s->asymmetry, s->ellipticity,
                          s->eggs, s->volumeCm3());
            std::cout << line;
        }
        return 0;
    }
    std::size_t nameWidth = 4, familyWidth = 6;
    for (const core::Species* s : rows) {
        nameWidth = std::max(nameWidth, s->key.size());
        familyWidth = std::max(familyWidth, s->family.size());
    }
    const int nw = int(nameWidth), fw = int(familyWidth);
    std::snprintf(line, sizeof line, "%-*s  %-*s  %9s  %10s  %9s  %11s  %5s  %10s\n", nw, "name", fw, "family", "length mm",
                  "breadth mm", "asymmetry", "ellipticity", "eggs", "volume cm3");
    std::cout << line;
    for (const core::Species* s : rows) {
        std::snprintf(line, sizeof line, "%-*s  %-*s  %9.1f  %10.1f  %9.4f  %11.4f  %5d  %10.2f\n", nw, s->key.c_str(), fw,
                      s->family.c_str(), s->lengthMm(), s->breadthMm(), s->asymmetry, s->ellipticity, s->eggs, s->volumeCm3());
        std::cout << line;
    }
    std::cout << rows.size() << " of " << core::speciesTable().size() << " species (Stoddard et al. 2017; volume from "
              << "Baker's profile; lightlab render --egg-species NAME draws one)\n";
    return 0;
}

}  // namespace lightlab::app
