#include "app/Commands.h"

#include "core/Input.h"
#include "core/RayCast.h"
#include "core/Text.h"
#include "io/MeshFile.h"
#include "io/PatternFile.h"
#include "io/Png.h"
#include "platform/EglContext.h"
#include "platform/GlfwWindow.h"
#include "render/Framebuffer.h"
#include "render/Renderer.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

namespace lightlab::app {
namespace {

// A path for a message: absolute, with control characters escaped.
std::string absolute(const std::string& path) {
    return core::escaped(std::filesystem::absolute(path).lexically_normal().string(), core::MESSAGE_LIMIT / 2);
}

std::string describe(float v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", double(v));
    return text;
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

// Renders the state headless into an image (what `lightlab render` writes); `driver` gets
// GL_RENDERER / GL_VERSION while the context is still there.
core::Image renderHeadless(const core::SceneState& state, std::string* driver = nullptr) {
    platform::EglContext context;  // before any GL object
    render::Renderer renderer;
    render::Framebuffer framebuffer(state.width, state.height);
    framebuffer.bind();
    withMemory("building and drawing the " + std::string(core::objectName(state.effectiveObject())), meshBytes(state),
               meshAdvice(state), [&] { renderer.render(state, state.width, state.height); });
    if (driver) *driver = render::Renderer::contextDescription();
    return withMemory("reading the picture back", std::size_t(state.width) * std::size_t(state.height) * 4,
                      pictureAdvice(state), [&] { return render::readPixels(state.width, state.height); });
}

std::string triple(glm::vec3 v, int decimals = 3) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.*f, %.*f, %.*f)", decimals, double(v.x), decimals, double(v.y), decimals,
                  double(v.z));
    return text;
}

// A colour as pattern files write it: "#rrggbb".
std::string hexColor(glm::vec3 c) {
    char text[16];
    std::snprintf(text, sizeof text, "#%02x%02x%02x", unsigned(core::toUnorm8(c.r)), unsigned(core::toUnorm8(c.g)),
                  unsigned(core::toUnorm8(c.b)));
    return text;
}

// The next free lightlab-screenshot-NNN.png in dir; with -o FILE, FILE first, then FILE's stem
// numbered (shot.png, shot-002.png, ...), so that no screenshot overwrites another.
std::string nextScreenshotPath(const std::string& dir, const std::string& output) {
    const std::filesystem::path first = output;
    if (!output.empty() && !std::filesystem::exists(first)) return output;
    for (int n = output.empty() ? 1 : 2;; ++n) {
        char number[16];
        std::snprintf(number, sizeof number, "%03d", n);
        const std::filesystem::path p =
            output.empty() ? std::filesystem::path(dir) / ("lightlab-screenshot-" + std::string(number) + ".png")
                           : first.parent_path() / (first.stem().string() + "-" + number + first.extension().string());
        if (!std::filesystem::exists(p)) return p.string();
    }
}

}  // namespace

std::string windowTitle(const core::SceneState& s) {
    std::string title = "lightlab | " + std::string(core::stageName(s.stage)) + " | ambient " + describe(s.lights[0].ambient) +
                        " | rotate " + describe(float(s.rotateX)) + ", " + describe(float(s.rotateY)) + " | " +
                        std::string(core::objectName(s.effectiveObject())) + ", " +
                        std::string(core::normalsName(s.effectiveNormals())) + " normals";
    if (s.isEgg()) {
        const core::EggParams& e = s.egg;
        title += " | L " + describe(float(e.length)) + " B " + describe(float(e.breadth)) + " w " + describe(float(e.shift));
        if (s.effectiveObject() != core::ObjectKind::Hugelschaffer) title += " D " + describe(float(e.effectiveD4()));
        if (!s.eggPreset.empty()) title += " (" + s.eggPreset + ")";
    }
    if (s.ornament()) title += " | pattern " + core::escaped(s.patternName);
    return title;
}

int runView(const CommandLine& c) {
    core::SceneState state = c.state;
    platform::GlfwWindow window(state.width, state.height, windowTitle(state));  // before any GL object
    render::Renderer renderer;
    std::optional<render::Framebuffer> offscreen;
    std::cout << "lightlab: " << render::Renderer::contextDescription() << "\n"
              << "keys: arrows rotate, F1/F2 ambient -/+0.1, 1-4 stages (ambient, diffuse, ellipsoid, pisanka), "
                 "N flat/smooth normals, O object, E egg preset, P pattern, F12 screenshot, Esc quit"
              << std::endl;
    // Every frame is drawn offscreen exactly as `lightlab render` draws it, then copied into the
    // back buffer: the window's own pixel format must not round differently from the PNG's.
    auto drawFrame = [&](int width, int height) {
        if (!offscreen || offscreen->width() != width || offscreen->height() != height) offscreen.emplace(width, height);
        offscreen->bind();
        renderer.render(state, width, height);
        offscreen->blitToWindow();
    };
    bool dirty = true;
    while (!window.shouldClose()) {
        int width = 0, height = 0;
        window.framebufferSize(width, height);
        if (window.takeDamage()) dirty = true;
        if (dirty && width > 0 && height > 0) {  // a minimised window has a 0 x 0 framebuffer
            drawFrame(width, height);
            window.swapBuffers();
            dirty = false;
        }
        window.waitEvents();
        for (core::Key key : window.takeKeys()) {
            const auto action = core::actionForKey(key);
            if (!action) continue;
            if (*action == core::Action::Quit) {
                window.close();
            } else if (*action == core::Action::NextPattern) {
                const std::vector<std::string> names = io::patternPresetNames();
                const auto at = std::find(names.begin(), names.end(), state.patternName);
                const std::string& next = at == names.end() || at + 1 == names.end() ? names.front() : *(at + 1);
                io::Pattern pattern = io::loadPattern(next);  // embedded presets: parsed and tested at build
                state.pattern = std::move(pattern.ornament);
                state.patternName = pattern.name;
                if (!state.ornament()) state.object = core::ObjectKind::Pisanka;
                state.objectColor.reset();
                window.setTitle(windowTitle(state));
                dirty = true;
            } else if (*action == core::Action::Screenshot) {
                // Read the back buffer after the copy, before the swap: what the window shows.
                window.framebufferSize(width, height);
                if (width <= 0 || height <= 0) continue;
                drawFrame(width, height);
                glReadBuffer(GL_BACK);
                const core::Image image = render::readPixels(width, height);
                const std::string path = nextScreenshotPath(c.screenshotDir, c.output);
                try {
                    io::writePng(path, image);
                    std::cout << "lightlab: saved screenshot " << absolute(path) << std::endl;
                } catch (const std::exception& e) {
                    std::cerr << "lightlab: " << e.what() << std::endl;  // the window goes on
                }
                window.swapBuffers();
            } else if (core::applyAction(state, *action)) {
                window.setTitle(windowTitle(state));
                dirty = true;
            }
        }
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
    std::string driver;
    io::writePng(c.output, renderHeadless(state, &driver));
    std::cout << "lightlab: wrote " << absolute(c.output) << " (" << state.width << " x " << state.height << ", stage "
              << core::stageName(state.stage) << ", " << driver << ")" << std::endl;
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
    const core::SceneState& s = c.state;
    const int x = c.probeX, y = c.probeY;
    const core::Image image = renderHeadless(s);
    const auto px = image.at(x, y);
    const glm::vec3 rendered(px[0], px[1], px[2]);
    std::cout << "lightlab probe: pixel (" << x << ", " << y << ") of " << s.width << " x " << s.height << ", stage "
              << core::stageName(s.stage) << ", " << core::objectName(s.effectiveObject()) << "\n";
    const core::Mesh mesh = core::makeObjectMesh(core::meshParams(s));
    const auto hit = core::castPixel(mesh, s, x, y);
    if (!hit) {
        std::cout << "  the ray through this pixel misses the object: the background, black (0, 0, 0)"
                  << (s.axes ? ", or an axis where one crosses it" : "") << "\n"
                  << "  rendered          " << triple(rendered, 0) << std::endl;
        return 0;
    }
    const core::PixelExplanation e = core::explainHit(s, *hit);
    const core::Light light = s.light();
    const bool ambientOnly = s.lightingModel() == core::LightingModel::Ambient;
    const glm::vec3 reference(core::toUnorm8(e.color.r), core::toUnorm8(e.color.g), core::toUnorm8(e.color.b));
    std::cout << "  surface point     object " << triple(hit->objectPosition) << ", world " << triple(hit->worldPosition)
              << ", triangle " << hit->triangle << "\n"
              << "  normal n          object " << triple(hit->objectNormal) << " -> world (normal matrix) "
              << triple(e.worldNormal) << "\n"
              << "  C_m (material)    " << triple(e.materialColor);
    if (e.ornamentLayer >= 0) {
        const core::Motif& motif = s.pattern.layers[std::size_t(e.ornamentLayer)];
        std::cout << "  (" << io::motifKindName(motif.kind) << ", motif " << e.ornamentLayer + 1 << " of "
                  << s.pattern.layers.size() << " in the pattern " << core::escaped(s.patternName) << ", dye "
                  << hexColor(motif.color) << ")";
    }
    else if (s.ornament()) std::cout << "  (no ornament here: the background dye)";
    std::cout << "\n  C_l (light)       " << triple(light.color) << "\n"
              << "  A_l (ambient)     " << light.ambient << "\n";
    if (ambientOnly) {
        std::cout << "  C_f = C_m * C_l * A_l (eq. 1)" << "\n";
    } else {
        std::cout << "  L (direction)     " << triple(light.direction) << "\n"
                  << "  dot(n, -L)        " << e.dotNL << "\n"
                  << "  A_d               " << (s.twoSided ? "|dot(n, -L)|" : "max(0, dot(n, -L))") << " = " << e.diffuse
                  << "\n"
                  << "  C_f = C_m * C_l * (A_l + A_d) (eq. 3)\n";
    }
    std::cout << "      = " << triple(e.unclamped) << ", clamped to [0, 1] " << triple(e.color) << "\n"
              << "  reference, 8-bit  " << triple(reference, 0) << "\n"
              << "  rendered          " << triple(rendered, 0);
    const glm::vec3 difference = glm::abs(rendered - reference);
    const float worst = std::max({difference.r, difference.g, difference.b});
    std::cout << "  (" << (worst <= 3.0f ? "within" : "NOT within") << " 3/255 of the reference";
    if (worst > 3.0f && s.axes) std::cout << "; an axis may cross this pixel: try --no-axes";
    std::cout << ")" << std::endl;
    return 0;
}

}  // namespace lightlab::app
