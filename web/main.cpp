// The web page's program: lightlab's core and renderer compiled to WebAssembly, drawing with
// WebGL 2 on the page's canvas. This file is the platform edge, as src/platform is natively: it
// makes the context, translates the browser's key codes and hands text to the page's script
// (web/page.js) through the functions below, each of which returns a string the script reads
// before its next call.
#include "app/Address.h"
#include "app/Explain.h"
#include "app/Options.h"
#include "app/SceneView.h"
#include "core/Gizmos.h"
#include "core/Input.h"
#include "core/Parameters.h"
#include "core/Presentation.h"
#include "io/PatternFile.h"
#include "io/SceneFile.h"
#include "core/LightSpec.h"
#include "core/SceneBuild.h"

#include "core/Texture.h"
#include "core/Translate.h"

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_NO_STDIO
#define STBI_FAILURE_USERMSG
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wunused-function"  // stb_image's own, static: what the page does not call
#include <stb/stb_image.h>
#pragma clang diagnostic pop

#include <emscripten/emscripten.h>
#include <emscripten/html5.h>

#include <cstdio>
#include <map>
#include <memory>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

using namespace lightlab;

namespace {

struct Page {
    core::SceneState state;
    std::optional<app::SceneView> view;
    unsigned gizmos = core::ALL_LIGHT_GIZMOS;  // L: the lights drawn over the picture
    std::string probe;                          // the pinned probe's text, empty without one
    std::string reply;                          // the last text handed to the script
    // The images picked or dropped in the page, by the name the maps' fields show (/upload/NAME).
    std::map<std::string, std::shared_ptr<const core::Image>> images;
};
Page page;

const char* reply(std::string text) {
    page.reply = std::move(text);
    return page.reply.c_str();
}

std::string json(std::string_view text) { return core::jsonString(text, false); }

// KeyboardEvent.code to the window's keys (the same keys as GLFW's on a US layout).
std::optional<core::Key> translate(std::string_view code, bool shift, bool ctrl) {
    using K = core::Key;
    if (code == "KeyS") return ctrl ? std::optional(K::CtrlS) : std::nullopt;
    if (code == "F12") return shift ? K::ShiftF12 : K::F12;
    struct Name {
        std::string_view code;
        K key;
    };
    static constexpr Name NAMES[] = {
        {"ArrowUp", K::Up}, {"ArrowDown", K::Down}, {"ArrowLeft", K::Left}, {"ArrowRight", K::Right},
        {"F1", K::F1}, {"F2", K::F2}, {"F3", K::F3}, {"F4", K::F4}, {"F5", K::F5}, {"F6", K::F6}, {"F7", K::F7},
        {"Digit1", K::Digit1}, {"Digit2", K::Digit2}, {"Digit3", K::Digit3}, {"Digit4", K::Digit4},
        {"Digit5", K::Digit5}, {"Digit6", K::Digit6}, {"Digit7", K::Digit7}, {"Digit8", K::Digit8}, {"Digit9", K::Digit9}, {"Digit0", K::Digit0},
        {"Numpad1", K::Digit1}, {"Numpad2", K::Digit2}, {"Numpad3", K::Digit3}, {"Numpad4", K::Digit4},
        {"Numpad5", K::Digit5}, {"Numpad6", K::Digit6}, {"Numpad7", K::Digit7}, {"Numpad8", K::Digit8}, {"Numpad9", K::Digit9}, {"Numpad0", K::Digit0},
        {"KeyN", K::N}, {"KeyO", K::O}, {"KeyE", K::E}, {"KeyP", K::P}, {"KeyM", K::M}, {"KeyV", K::V},
        {"KeyG", K::G}, {"Home", K::Home}, {"Equal", K::Plus}, {"NumpadAdd", K::Plus}, {"Minus", K::Minus},
        {"NumpadSubtract", K::Minus}, {"KeyT", K::T}, {"KeyA", K::A}, {"F11", K::F11}, {"Tab", K::Tab},
        {"KeyL", K::L}, {"KeyK", K::K}, {"KeyH", K::H}, {"Escape", K::Escape},
    };
    for (const Name& n : NAMES)
        if (n.code == code) return n.key;
    return std::nullopt;
}

// A pattern for the panel's edit: a preset, or a file the user picked (written under /upload).
core::PatternChoice patternChoice(const std::string& text, const std::string&) {
    try {
        io::Pattern pattern = io::loadPattern(text);
        const bool file = core::endsWithIgnoringCase(text, ".toml");
        return core::PatternChoice{std::move(pattern.ornament), pattern.name, file ? text : std::string()};
    } catch (const io::PatternError& e) {
        throw core::ParameterError(e.what());
    }
}

// One parameter set on the state itself, as the window's panel sets it (core::editParameter): an
// empty text, or the command line's message (the state unchanged).
std::string edit(const std::string& name, const std::string& value) {
    const core::Parameter* p = core::findParameter(name);
    if (!p) return "unknown parameter " + core::quoted(name);
    try {
        core::editParameter(page.state, *p, value, patternChoice);
    } catch (const core::ParameterError& e) {
        return e.what();
    }
    return "";
}

std::string writeFile(const std::string& name, const std::string& text) {
    std::filesystem::create_directories("/upload");
    const std::string path = "/upload/" + std::filesystem::path(name).filename().string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

}  // namespace

extern "C" {

// The WebGL 2 context on #canvas; an empty text, or why there is none.
EMSCRIPTEN_KEEPALIVE const char* ll_init() {
    EmscriptenWebGLContextAttributes attributes;
    emscripten_webgl_init_context_attributes(&attributes);
    attributes.majorVersion = 2;
    attributes.minorVersion = 0;
    attributes.alpha = false;  // the canvas's pixels are the picture's, not blended with the page
    attributes.depth = false;  // the picture has its own depth buffer (an offscreen framebuffer)
    attributes.stencil = false;
    attributes.antialias = false;  // no multisampling: the same pixels as `lightlab render`
    attributes.preserveDrawingBuffer = true;  // read back by toDataURL after the frame
    const EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context = emscripten_webgl_create_context("#canvas", &attributes);
    if (context <= 0) return reply("this browser gives no WebGL 2 context: lightlab needs WebGL 2 (OpenGL ES 3.0)");
    emscripten_webgl_make_context_current(context);
    try {
        page.view.emplace();
    } catch (const std::exception& e) {
        return reply(std::string("cannot draw: ") + e.what());
    }
    return reply("");
}

// The state of a query (the page's address): a JSON array of [name, message] for the items
// refused, the rest loaded.
EMSCRIPTEN_KEEPALIVE const char* ll_load(const char* query) {
    const app::LoadedQuery loaded = app::loadQuery(query);
    page.state = loaded.state;
    page.probe.clear();
    if (page.view) page.view->unpin();
    std::string out = "[";
    for (const auto& [name, message] : loaded.errors)
        out.append(out.size() > 1 ? "," : "").append("[").append(json(name)).append(",").append(json(message)).append("]");
    return reply(out + "]");
}

// The picture's size follows the canvas's.
EMSCRIPTEN_KEEPALIVE void ll_resize(int width, int height) {
    if (width >= core::MIN_SIZE && height >= core::MIN_SIZE && width <= core::MAX_SIZE && height <= core::MAX_SIZE) {
        page.state.width = width;
        page.state.height = height;
    }
}

// One frame into the canvas: the picture, and with `overlay` the lines over it (the lights, the
// probe's arrows). Returns 1 when the probe's text changed.
EMSCRIPTEN_KEEPALIVE int ll_draw(int overlay) {
    if (!page.view) return 0;
    const int w = page.state.width, h = page.state.height;
    page.view->picture(page.state, w, h, 0);
    int changed = 0;
    if (auto text = page.view->followProbe(page.state, w, h)) {
        changed = *text != page.probe;
        page.probe = std::move(*text);
    }
    if (overlay) page.view->overlay(page.state, w, h, page.gizmos);
    return changed;
}

// A key: "changed" (the state is another), "" (nothing), "unknown" (not lightlab's: the
// browser's), or the page's own action: "panel",
// "help", "fullscreen", "save-scene", "screenshot", "screenshot-window", "quit".
EMSCRIPTEN_KEEPALIVE const char* ll_key(const char* code, int shift, int ctrl) {
    const auto key = translate(code, shift, ctrl);
    const auto action = key ? core::actionForKey(*key) : std::nullopt;
    if (!key) return reply("unknown");  // the browser's own
    if (!action) return reply("");
    using A = core::Action;
    switch (*action) {
        case A::TogglePanel: return reply("panel");
        case A::ToggleKeyHelp: return reply("help");
        case A::ToggleFullScreen: return reply("fullscreen");
        case A::SaveScene: return reply("save-scene");
        case A::Screenshot: return reply("screenshot");
        case A::ScreenshotWindow: return reply("screenshot-window");
        case A::Quit: return reply("quit");
        case A::ToggleLightGizmos:
            page.gizmos = page.gizmos ? 0 : core::ALL_LIGHT_GIZMOS;
            return reply("changed");
        case A::NextPattern:
            io::nextPatternPreset(page.state);
            return reply("changed");
        default: return reply(core::applyAction(page.state, *action) ? "changed" : "");
    }
}

// A drag (button 0 left, 2 right; Shift moves light 0) by dx, dy canvas pixels; 1 when it changed the state.
EMSCRIPTEN_KEEPALIVE int ll_drag(int button, int shift, double dx, double dy) {
    const core::Drag drag = shift ? core::Drag::MoveLight : button == 0 ? core::Drag::Orbit : core::Drag::Turn;
    return core::applyDrag(page.state, drag, dx, dy, page.state.height);
}

EMSCRIPTEN_KEEPALIVE int ll_wheel(double steps) { return core::applyWheel(page.state, steps); }

// Ctrl+click at canvas pixel (x, y): the probe's text (what `lightlab probe --at X,Y` prints),
// or an empty text on the background, where the probe is removed.
EMSCRIPTEN_KEEPALIVE const char* ll_click(int x, int y) {
    if (!page.view) return reply("");
    const int w = page.state.width, h = page.state.height;
    if (x < 0 || y < 0 || x >= w || y >= h) return reply(page.probe);
    page.view->picture(page.state, w, h, 0);
    std::string text = page.view->click(page.state, w, h, x, y);
    page.probe = page.view->probed() ? text : std::string();
    return reply(page.probe);
}

EMSCRIPTEN_KEEPALIVE const char* ll_probe() { return reply(page.probe); }
EMSCRIPTEN_KEEPALIVE const char* ll_equation() { return reply(core::equationText(page.state)); }
// Every key and mouse action, as H lists them: a JSON array of [keys, what they do].
EMSCRIPTEN_KEEPALIVE const char* ll_keys() {
    std::string out = "[";
    for (const core::KeyHelp& k : core::keyHelp())
        out.append(out.size() > 1 ? "," : "").append("[").append(json(core::tr(k.keys))).append(",").append(json(core::tr(k.does))).append("]");
    return reply(out + "]");
}
// The language of every message (core::setLanguage): "en", "pl", or a browser's "pl-PL"; the
// language now, which stays as it was for one lightlab does not speak.
EMSCRIPTEN_KEEPALIVE const char* ll_set_language(const char* code) {
    core::setLanguage(code);
    return reply(core::language());
}
// The languages lightlab speaks, comma-separated ("en,pl"), for the page's menu.
EMSCRIPTEN_KEEPALIVE const char* ll_languages() {
    std::string out;
    for (const std::string& code : core::languages()) out.append(out.empty() ? "" : ",").append(code);
    return reply(out);
}
// A message of the page's own (web/page.js's tr and trc) in the language now.
EMSCRIPTEN_KEEPALIVE const char* ll_translate(const char* context, const char* message) {
    return reply(core::trc(context, message));
}
EMSCRIPTEN_KEEPALIVE const char* ll_query() { return reply(app::writeQuery(page.state)); }
EMSCRIPTEN_KEEPALIVE const char* ll_title() { return reply(app::windowTitle(page.state)); }
EMSCRIPTEN_KEEPALIVE int ll_width() { return page.state.width; }
EMSCRIPTEN_KEEPALIVE int ll_height() { return page.state.height; }
EMSCRIPTEN_KEEPALIVE int ll_gizmos() { return int(page.gizmos); }

// The parameter table with the state's values, for the page's panel: a JSON object with
// "parameters" (name, type, lo, hi, choices, value, help, valueName) and "lights" (each as
// core::formatLightSpec writes it).
EMSCRIPTEN_KEEPALIVE const char* ll_parameters() {
    std::string out = "{\"parameters\":[";
    bool first = true;
    for (const core::Parameter& p : core::parameters()) {
        if (p.lightZero) continue;  // in the lights
        const auto value = p.get(page.state);
        std::string choices;
        for (std::string_view c : p.choices) choices.append(choices.empty() ? "" : ",").append(json(c));
        char range[96];
        std::snprintf(range, sizeof range, "%.17g,\"hi\":%.17g", p.lo, p.hi);
        out.append(first ? "" : ",")
            .append("{\"name\":").append(json(p.name))
            .append(",\"type\":\"").append(core::typeName(p.type)).append("\"")
            .append(",\"lo\":").append(range)
            .append(",\"upperOpen\":").append(p.upperOpen ? "true" : "false")
            .append(",\"choices\":[").append(choices).append("]")
            .append(",\"value\":").append(value ? json(core::formatParameter(p, *value)) : "null")
            .append(",\"valueName\":").append(json(p.valueName))
            .append(",\"help\":").append(json(core::tr(p.help)))
            .append(",\"allowed\":").append(json(core::allowedText(p)))
            .append("}");
        first = false;
    }
    out += "],\"groups\":[";
    for (const core::ParameterGroup& g : core::parameterGroups()) {
        std::string names;
        for (std::string_view n : g.names) names.append(names.empty() ? "" : ",").append(json(n));
        out.append(&g == core::parameterGroups().data() ? "" : ",")
            .append("{\"title\":").append(json(core::tr(g.title))).append(",\"names\":[").append(names).append("]}");
    }
    out += "],\"newLight\":" + json(core::formatLightSpec(core::SceneState::addedLight())) + ",\"lights\":[";
    for (std::size_t i = 0; i < page.state.lights.size(); ++i)
        out.append(i ? "," : "").append(json(core::formatLightSpec(page.state.lights[i])));
    return reply(out + "]}");
}

// One parameter set from the panel: edit()'s.
EMSCRIPTEN_KEEPALIVE const char* ll_set(const char* name, const char* value) { return reply(edit(name, value)); }

// Every light, one spec a line (core::parseLightSpec), on the state itself: an empty text, or
// the command line's message (the state unchanged).
EMSCRIPTEN_KEEPALIVE const char* ll_set_lights(const char* specs) {
    std::vector<std::string> lights;
    std::string_view rest(specs);
    while (!rest.empty()) {
        const std::size_t end = rest.find('\n');
        if (end != 0) lights.emplace_back(rest.substr(0, end));
        rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
    }
    if (lights.empty()) return reply(core::tr("a scene has at least one light"));
    if (lights.size() > std::size_t(core::MAX_LIGHTS))
        return reply("a scene has at most " + std::to_string(core::MAX_LIGHTS) + " lights");
    core::SceneState next = page.state;
    try {
        next.lights = core::parseLightSpecs(lights);
    } catch (const core::ParameterError& e) {
        return reply(e.what());
    }
    if (auto problem = core::sceneProblem(next)) return reply("--light: " + problem->message);
    page.state = std::move(next);
    return reply("");
}

// The state as a scene file (the page's "scene" download and Ctrl+S).
EMSCRIPTEN_KEEPALIVE const char* ll_scene() { return reply(io::writeScene(page.state, "/")); }

// A scene file the user picked: an empty text, or the message the command line gives for it.
EMSCRIPTEN_KEEPALIVE const char* ll_load_scene(const char* name, const char* text) {
    const std::string path = writeFile(name, text);
    const char* argv[] = {"lightlab", "render", "--scene", path.c_str()};
    try {
        page.state = app::parseCommandLine(4, argv)->state;
        page.probe.clear();
        if (page.view) page.view->unpin();
        return reply("");
    } catch (const std::exception& e) {
        return reply(e.what());
    }
}

// An image the user picked or dropped (PNG or JPEG, its bytes), as a lighting map (`map`: texture,
// specular-map or emission-map): an empty text, or the message. The image stays in the page: the
// address leaves it out.
EMSCRIPTEN_KEEPALIVE const char* ll_load_image(const char* map, const char* name, const unsigned char* bytes, int length) {
    const std::string shown = std::filesystem::path(name).filename().string();
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(bytes, length, &width, &height, &channels))
        return reply("--" + std::string(map) + " cannot read " + core::quoted(shown) + ": it is neither a PNG nor a JPEG file");
    if (width > core::MAX_SIZE || height > core::MAX_SIZE)
        return reply("--" + std::string(map) + " cannot read " + core::quoted(shown) + ": " + std::to_string(width) + " x " +
                     std::to_string(height) + " pixels, larger than " + std::to_string(core::MAX_SIZE) + " a side");
    stbi_uc* pixels = stbi_load_from_memory(bytes, length, &width, &height, &channels, 4);
    if (!pixels) return reply("--" + std::string(map) + " cannot read " + core::quoted(shown) + ": " + stbi_failure_reason());
    auto image = std::make_shared<core::Image>(width, height);
    std::copy(pixels, pixels + image->pixels.size(), image->pixels.begin());
    stbi_image_free(pixels);
    // Kept under its name for the loader: the panel's field shows the name, an edit finds it again.
    page.images["/upload/" + shown] = image;
    return reply(edit(map, "/upload/" + shown));
}

// A pattern file the user picked, put on the pisanka: an empty text, or the message.
EMSCRIPTEN_KEEPALIVE const char* ll_load_pattern(const char* name, const char* text) {
    const std::string path = writeFile(name, text);
    return reply(edit("pattern", path));
}

// Milliseconds a frame: `frames` pictures of the state drawn anew, each waited for.
EMSCRIPTEN_KEEPALIVE double ll_benchmark(int frames) {
    if (!page.view || frames <= 0) return 0.0;
    const int w = page.state.width, h = page.state.height;
    unsigned char pixel[4];
    page.view->picture(page.state, w, h, 0);  // the programs and meshes made before the clock starts
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    const double start = emscripten_get_now();
    for (int i = 0; i < frames; ++i) {
        page.view->redraw();
        page.view->picture(page.state, w, h, 0);
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);  // until the frame is done
    }
    return (emscripten_get_now() - start) / frames;
}

}  // extern "C"

int main() {
    // The maps' images: those picked or dropped in the page (no other files are read here).
    core::setTextureLoader([](const std::string& file) -> std::shared_ptr<const core::Image> {
        const auto found = page.images.find(file);
        if (found == page.images.end())
            throw std::runtime_error("cannot read " + core::quoted(file) + ": the page reads only the images opened in it "
                                     "(Open image..., or dropped on the picture) and the built-in grid and checker");
        return found->second;
    });
    return 0;  // the page's script calls the functions above once the module is ready
}
