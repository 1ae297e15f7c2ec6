#include "app/Commands.h"

#include "core/Input.h"
#include "core/Parameters.h"
#include "core/RayCast.h"
#include "core/Text.h"
#include "io/MeshFile.h"
#include "io/AtomicFile.h"
#include "io/PatternFile.h"
#include "io/SceneFile.h"
#include "io/Png.h"
#include "platform/EglContext.h"
#include "platform/GlfwWindow.h"
#include "render/Framebuffer.h"
#include "render/Renderer.h"
#include "core/Gizmos.h"
#include "app/WindowFrame.h"
#include "ui/ImGuiLayer.h"
#include "ui/Label.h"
#include "ui/Panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <iostream>
#include <optional>
#include <ostream>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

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
core::Image renderHeadless(const core::SceneState& state, std::string* driver = nullptr,
                           const std::optional<core::Comparison>& comparison = std::nullopt) {
    platform::EglContext context;  // before any GL object
    render::Renderer renderer;
    render::Framebuffer framebuffer(state.width, state.height);
    framebuffer.bind();
    withMemory("building and drawing the " + std::string(core::objectName(state.effectiveObject())), meshBytes(state),
               meshAdvice(state), [&] {
                   Halves halves;
                   drawPicture(renderer, state, comparison, state.width, state.height, halves);
               });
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

// A parameter's value in the state as the command line writes it ("0.9", "blinn-phong").
std::string setting(const core::SceneState& s, std::string_view name) {
    const core::Parameter& p = *core::findParameter(name);
    return core::formatParameter(p, *p.get(s));
}

// "LABEL VALUE" for the window's title, the label the parameter table gives it ("gamma 2.2").
std::string titled(const core::SceneState& s, std::string_view name) {
    return std::string(core::findParameter(name)->title) + " " + setting(s, name);
}

// Whether the light differs from the sheet's in a way that per-vertex and per-fragment shading
// can tell apart: a highlight, a point or spot light, more than one light.
bool pastTheSheetsLight(const core::SceneState& s) {
    if (s.specular > 0.0f || s.lights.size() > 1) return true;
    return std::any_of(s.lights.begin(), s.lights.end(),
                       [](const core::LightSource& l) { return l.kind != core::LightKind::Directional; });
}

// Whether probe must explain LIGHTING.md's whole model rather than the sheet's eq. 1 / eq. 3.
bool pastTheSheet(const core::SceneState& s) {
    return pastTheSheetsLight(s) || s.gamma != 1.0f || s.shading != core::Shading::Fragment ||
           s.terms != core::Terms{};
}

// The parts of the sum that --terms keeps: "ambient, specular" ("none" for none).
std::string termList(const core::Terms& t) {
    std::string list;
    for (const std::string& name : core::termNames(t)) list.append(list.empty() ? "" : ", ").append(name);
    return list.empty() ? "none" : list;
}

// A number for probe's lines: six significant digits, as the stream writes the sheet's.
std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

std::string triple(glm::dvec3 v, int decimals = 3) { return triple(glm::vec3(v), decimals); }

// A colour in [0, 1] as the 8 bits a pixel holds.
glm::vec3 unorm8(glm::dvec3 c) {
    return {core::toUnorm8(float(c.r)), core::toUnorm8(float(c.g)), core::toUnorm8(float(c.b))};
}

// The terms one light's share keeps, as LIGHTING.md writes them: "C_m * (A_i + d_i) + k_s * s_i".
std::string shareFormula(const core::Terms& t, bool specular, const std::string& i) {
    std::vector<std::string> parts;
    if (t.ambient && t.diffuse) parts.push_back("C_m * (A_" + i + " + d_" + i + ")");
    else if (t.ambient) parts.push_back("C_m * A_" + i);
    else if (t.diffuse) parts.push_back("C_m * d_" + i);
    if (specular) parts.push_back("k_s * s_" + i);
    std::string sum;
    for (const std::string& part : parts) sum += (sum.empty() ? "" : " + ") + part;
    return sum.empty() ? "0" : sum;
}

// One light's data and terms at the point, line by line.
void explainLight(std::ostream& out, const core::SceneState& s, std::size_t index, const core::LightSource& light,
                  const core::LightTerm& t, const core::LightingResult& r, glm::dvec3 n, bool specular) {
    const std::string i = std::to_string(index);
    const core::Terms terms = s.effectiveTerms();
    out << "  light " << i << "           " << core::lightKindName(light.kind) << ", C_" << i << " " << triple(light.color)
        << ", A_" << i << " " << number(light.ambient) << "\n";
    const bool positional = light.kind != core::LightKind::Directional;
    if (!positional) {
        const glm::dvec3 direction = glm::normalize(glm::dvec3(light.direction));
        out << "    L_" << i << " (direction) " << triple(direction) << ", where the light travels\n"
            << "    l               -L_" << i << " = " << triple(t.l) << "\n";
    } else {
        const glm::dvec3 a(light.attenuation);
        out << "    P_" << i << " (position)  " << triple(light.position) << "\n"
            << "    attenuation     (k_c, k_l, k_q) = (" << number(a.x) << ", " << number(a.y) << ", " << number(a.z)
            << ")\n";
        if (light.kind == core::LightKind::Spot)
            out << "    S_" << i << " (axis)      " << triple(glm::normalize(glm::dvec3(light.direction))) << ", inner "
                << number(light.innerDegrees) << ", outer " << number(light.outerDegrees) << " degrees\n";
        out << "    d               length(P_" << i << " - p) = " << number(t.distance) << "\n"
            << "    l               normalize(P_" << i << " - p) = " << triple(t.l) << "\n";
    }
    out << "    dot(n, l)       " << number(t.dotNL);
    if (t.flipped) out << ": two-sided, n becomes -n for this light (dot(-n, l) = " << number(-t.dotNL) << ")";
    out << "\n";
    const glm::dvec3 nf = t.flipped ? -n : n;
    const std::string nName = t.flipped ? "-n" : "n";
    out << "    d_" << i << "             max(0, dot(" << nName << ", l)) = " << number(t.diffuse) << "\n";
    if (specular) {
        if (glm::dot(nf, t.l) <= 0.0) {
            out << "    s_" << i << "             0 (dot(" << nName << ", l) <= 0: no highlight on a face turned away)\n";
        } else if (s.specularModel == core::SpecularModel::Phong) {
            out << "    r               2 dot(" << nName << ", l) " << nName << " - l = " << triple(t.reflected) << "\n"
                << "    s_" << i << "             max(0, dot(r, v))^alpha = max(0, " << number(glm::dot(t.reflected, r.v))
                << ")^" << number(s.shininess) << " = " << number(t.specular) << "\n";
        } else {
            out << "    h               normalize(l + v) = " << triple(t.reflected) << "\n"
                << "    s_" << i << "             max(0, dot(" << nName << ", h))^alpha = max(0, "
                << number(glm::dot(nf, t.reflected)) << ")^" << number(s.shininess) << " = " << number(t.specular) << "\n";
        }
    }
    out << "    att_" << i << "           ";
    if (!positional) {
        out << "1 (directional)\n";
    } else {
        const glm::dvec3 a(light.attenuation);
        out << "1 / (k_c + k_l d + k_q d^2) = 1 / (" << number(a.x) << " + " << number(a.y) << " * " << number(t.distance)
            << " + " << number(a.z) << " * " << number(t.distance * t.distance) << ") = " << number(t.attenuation)
            << "\n";
    }
    out << "    spot_" << i << "          ";
    if (light.kind != core::LightKind::Spot) {
        out << "1 (not a spot)\n";
    } else {
        const double cosine = glm::dot(-t.l, glm::normalize(glm::dvec3(light.direction)));
        const double cosOuter = std::cos(glm::radians(double(light.outerDegrees)));
        const double cosInner = std::cos(glm::radians(double(light.innerDegrees)));
        if (light.innerDegrees == light.outerDegrees)
            out << "inner == outer: dot(-l, S_" << i << ") = " << number(cosine) << (cosine >= cosOuter ? " >= " : " < ")
                << "cos(outer) = " << number(cosOuter) << ": " << number(t.spot) << "\n";
        else
            out << "clamp((dot(-l, S_" << i << ") - cos(outer)) / (cos(inner) - cos(outer)), 0, 1)\n"
                << "                    = clamp((" << number(cosine) << " - " << number(cosOuter) << ") / ("
                << number(cosInner) << " - " << number(cosOuter) << "), 0, 1) = " << number(t.spot) << "\n";
    }
    out << "    share           att_" << i << " * spot_" << i << " * C_" << i << " * (" << shareFormula(terms, specular, i)
        << ") = " << triple(t.share) << "\n";
}

// LIGHTING.md's whole model at the hit, every light term by term, the sum, the clamp and gamma;
// for vertex shading the corners' colours and their interpolation. Returns C_out, what the pixel
// should hold.
glm::dvec3 explainModel(std::ostream& out, const core::SceneState& s, const core::Mesh& mesh, const core::RayHit& hit,
                        const core::PixelExplanation& e) {
    const core::LightingResult& r = e.lighting;
    const core::Terms terms = s.effectiveTerms();
    const bool specular = terms.specular && s.specular > 0.0f;
    const glm::dvec3 n = glm::normalize(glm::dvec3(core::normalMatrix(core::modelMatrix(s)) * hit.objectNormal));
    out << "  eye e             " << triple(s.eye) << "\n"
        << "  v                 normalize(e - p) = " << triple(r.v) << "\n";
    if (terms != core::Terms{}) out << "  terms             " << termList(terms) << " (the sum keeps only these)\n";
    if (specular)
        out << "  k_s (specular)    " << number(s.specular) << ", alpha (shininess) " << number(s.shininess) << ", "
            << (s.specularModel == core::SpecularModel::Phong ? "Phong" : "Blinn-Phong") << "\n";
    else
        out << "  k_s (specular)    " << number(s.specular) << (terms.specular ? "" : ", not among the terms")
            << ": no specular term\n";
    if (s.twoSided) out << "  two-sided         n flips to -n for a light behind the surface\n";
    for (std::size_t i = 0; i < s.lights.size() && i < r.lights.size(); ++i)
        explainLight(out, s, i, s.lights[i], r.lights[i], r, n, specular);
    std::string sum;
    for (std::size_t i = 0; i < r.lights.size(); ++i) sum += (i ? " + share_" : "share_") + std::to_string(i);
    out << "  sum               " << sum << " = " << triple(r.sum) << "\n"
        << "  C_f               clamp(sum, 0, 1) = " << triple(r.color) << "\n";
    glm::dvec3 colour = r.color;
    if (s.shading == core::Shading::Vertex) {
        // Gouraud: each corner's C_f (clamped) with the corner's own normal and position, then
        // interpolated across the triangle, perspective-correct (the ray's barycentrics).
        out << "  vertex shading    the pixel is interpolated from its triangle's corners (Gouraud); the terms above\n"
            << "                    are the point's own, what fragment shading would show\n";
        const glm::mat4 model = core::modelMatrix(s);
        const glm::mat3 normals = core::normalMatrix(model);
        // On a pisanka C_m varies inside the triangle (the ornament is per fragment), so the
        // corners give the parts that do not depend on it, as the vertex shader does: the light
        // factor sum att_i * spot_i * C_i * (A_i + d_i) and the highlight sum att_i * spot_i *
        // C_i * k_s * s_i; the pixel is clamp(C_m * factor + highlight), C_m the point's own.
        const bool ornament = s.ornament() != nullptr;
        glm::dvec3 factor(0.0), highlight(0.0);
        colour = glm::dvec3(0.0);
        for (int k = 0; k < 3; ++k) {
            const core::Vertex& v = mesh.vertices[mesh.indices[3 * hit.triangle + std::size_t(k)]];
            const glm::dvec3 p(model * glm::vec4(v.position, 1.0f));
            const glm::dvec3 normal = glm::normalize(glm::dvec3(normals * v.normal));
            const double weight = hit.barycentric[k];
            out << "  corner " << k << "          world " << triple(p) << ", n " << triple(normal);
            if (ornament) {
                core::SurfaceInput in = s.surfaceInput(p, normal, glm::dvec3(1.0));
                const glm::dvec3 both = core::evaluateLighting(in, s.lights).sum;
                in.specular = 0.0;
                const glm::dvec3 lit = core::evaluateLighting(in, s.lights).sum;
                out << ", factor " << triple(lit) << ", highlight " << triple(both - lit);
                factor += weight * lit;
                highlight += weight * (both - lit);
            } else {
                const glm::dvec3 corner =
                    core::evaluateLighting(s.surfaceInput(p, normal, glm::dvec3(v.color)), s.lights).color;
                out << ", C_f " << triple(corner);
                colour += weight * corner;
            }
            out << ", weight " << number(weight) << "\n";
        }
        if (ornament) {
            colour = glm::clamp(glm::dvec3(e.materialColor) * factor + highlight, 0.0, 1.0);
            out << "  C_f (Gouraud)     clamp(C_m * factor + highlight, 0, 1), each by the corners' weights = "
                << triple(colour) << "\n";
        } else {
            out << "  C_f (Gouraud)     the corners' C_f by their weights = " << triple(colour) << "\n";
        }
    }
    const glm::dvec3 result = core::applyGamma(colour, s.gamma);
    if (s.gamma != 1.0f)
        out << "  C_out             C_f^(1/gamma), gamma " << number(s.gamma) << " = " << triple(result) << "\n";
    else
        out << "  C_out             C_f (gamma 1: no correction)\n";
    return result;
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
    // LIGHTING.md's model past the sheet, each part only where it differs from the sheet's, so
    // the sheet's stages keep their titles. Labels and values come from the parameter table, the
    // values written as the command line takes them.
    if (s.specular > 0.0f)
        title += " | " + titled(s, "specular") + " " + setting(s, "specular-model") + ", " + titled(s, "shininess");
    if (s.shading == core::Shading::Vertex || pastTheSheetsLight(s))
        title += " | " + setting(s, "shading") + " " + std::string(core::findParameter("shading")->title);
    if (s.gamma != 1.0f) title += " | " + titled(s, "gamma");
    if (s.terms != core::Terms{}) title += " | " + titled(s, "terms");
    return title;
}

// What `lightlab probe --at X,Y` prints for the pixel (x, y) of the state's picture, which holds
// `rendered` there, with the mesh the state draws; the window's probe prints the same.
void writeProbe(std::ostream& out, const core::SceneState& s, const core::Mesh& mesh, int x, int y, glm::vec3 rendered) {
    out << "lightlab probe: pixel (" << x << ", " << y << ") of " << s.width << " x " << s.height << ", stage "
        << core::stageName(s.stage) << ", " << core::objectName(s.effectiveObject()) << "\n";
    const auto hit = core::castPixel(mesh, s, x, y);
    if (!hit) {
        const glm::vec3 background = unorm8(glm::dvec3(s.background));
        out << "  the ray through this pixel misses the object: the background, "
            << (background == glm::vec3(0.0f) ? "black " : "") << triple(background, 0)
            << (s.axes ? ", or an axis where one crosses it" : "") << "\n"
            << "  rendered          " << triple(rendered, 0) << "\n";
        return;
    }
    const core::PixelExplanation e = core::explainHit(s, *hit);
    out << "  surface point     object " << triple(hit->objectPosition) << ", world " << triple(hit->worldPosition)
        << ", triangle " << hit->triangle << "\n"
        << "  normal n          object " << triple(hit->objectNormal) << " -> world (normal matrix) "
        << triple(e.worldNormal) << "\n"
        << "  C_m (material)    " << triple(e.materialColor);
    if (e.ornamentLayer >= 0) {
        const core::Motif& motif = s.pattern.layers[std::size_t(e.ornamentLayer)];
        out << "  (" << io::motifKindName(motif.kind) << ", motif " << e.ornamentLayer + 1 << " of "
            << s.pattern.layers.size() << " in the pattern " << core::escaped(s.patternName) << ", dye "
            << hexColor(motif.color) << ")";
    }
    else if (s.ornament()) out << "  (no ornament here: the background dye)";
    out << "\n";
    // The 8-bit reference is the model's output after gamma (the sheet's stages: eq. 1 or eq. 3).
    glm::dvec3 output = e.output;
    if (pastTheSheet(s)) {
        output = explainModel(out, s, mesh, *hit, e);
    } else {
        const core::Light light = s.light();
        out << "  C_l (light)       " << triple(light.color) << "\n"
            << "  A_l (ambient)     " << light.ambient << "\n";
        if (s.lightingModel() == core::LightingModel::Ambient) {
            out << "  C_f = C_m * C_l * A_l (eq. 1)" << "\n";
        } else {
            out << "  L (direction)     " << triple(light.direction) << "\n"
                      << "  dot(n, -L)        " << e.dotNL << "\n"
                      << "  A_d               " << (s.twoSided ? "|dot(n, -L)|" : "max(0, dot(n, -L))") << " = "
                      << e.diffuse << "\n"
                      << "  C_f = C_m * C_l * (A_l + A_d) (eq. 3)\n";
        }
        out << "      = " << triple(e.unclamped) << ", clamped to [0, 1] " << triple(e.color) << "\n";
    }
    const glm::vec3 reference = unorm8(output);
    out << "  reference, 8-bit  " << triple(reference, 0) << "\n"
        << "  rendered          " << triple(rendered, 0);
    const glm::vec3 difference = glm::abs(rendered - reference);
    const float worst = std::max({difference.r, difference.g, difference.b});
    out << "  (" << (worst <= 3.0f ? "within" : "NOT within") << " 3/255 of the reference";
    if (worst > 3.0f && s.axes) out << "; an axis may cross this pixel: try --no-axes";
    out << ")\n";
}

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
    while (!window.shouldClose()) {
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
    std::string driver;
    io::writePng(c.output, renderHeadless(state, &driver, c.compare));
    std::cout << "lightlab: wrote " << absolute(c.output) << " (" << state.width << " x " << state.height << ", stage "
              << core::stageName(state.stage) << ", " << driver << ")" << std::endl;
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

}  // namespace lightlab::app
