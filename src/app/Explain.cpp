#include "app/Explain.h"

#include "core/Lighting.h"
#include "core/LightModel.h"
#include "core/Materials.h"
#include "core/Parameters.h"
#include "core/RayCast.h"
#include "core/Text.h"
#include "core/Translate.h"
#include "io/PatternFile.h"
#include "core/LightSpec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <ostream>
#include <string_view>

namespace lightlab::app {
namespace {

std::string describe(float v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", double(v));
    return text;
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



// A parameter's value in the state as the command line writes it ("0.9", "blinn-phong").
std::string setting(const core::SceneState& s, std::string_view name) {
    const core::Parameter& p = *core::findParameter(name);
    return core::formatParameter(p, *p.get(s));
}

// "LABEL VALUE" for the window's title, the label the parameter table gives it ("gamma 2.2").
std::string titled(const core::SceneState& s, std::string_view name) {
    return core::trc("window title", core::findParameter(name)->title) + " " + setting(s, name);
}

// Whether the light differs from the sheet's in a way that per-vertex and per-fragment shading
// can tell apart: a highlight, a point or spot light, more than one light.
bool pastTheSheetsLight(const core::SceneState& s) {
    if (s.hasSpecular() || s.lights.size() > 1 || s.hasMaterial()) return true;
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

// The column where the values of probe's lines start, after their labels. The labels are
// messages of their own, in the context "probe" (trc): one of at most 17 characters (15 in a
// light's indented lines) keeps its values in the column in any language.
constexpr std::size_t VALUE_COLUMN = 20;

// `label` with spaces after it up to `width` characters (UTF-8 counted as characters, so that a
// translated label lines up as the English one does).
std::string padded(std::string_view label, std::size_t width) {
    std::size_t characters = 0;
    for (const char c : label) characters += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    std::string text(label);
    if (characters < width) text.append(width - characters, ' ');
    return text;
}

// The start of one of probe's lines: `indent` spaces, the label, and spaces up to VALUE_COLUMN
// (one at least, where the label is longer).
std::string row(std::size_t indent, std::string_view label) {
    return std::string(indent, ' ').append(padded(label, VALUE_COLUMN - 1 - indent)).append(" ");
}

// The terms one light's share keeps, as LIGHTING.md writes them: "C_m * (A_i + d_i) + k_s * s_i"
// (with MATERIALS.md's colours "k_a * A_i + k_d * d_i + k_s * s_i").
std::string shareFormula(const core::Terms& t, bool specular, const std::string& i, bool material) {
    std::vector<std::string> parts;
    if (material) {
        if (t.ambient) parts.push_back("k_a * A_" + i);
        if (t.diffuse) parts.push_back("k_d * d_" + i);
    } else if (t.ambient && t.diffuse) parts.push_back("C_m * (A_" + i + " + d_" + i + ")");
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
    const auto symbol = [&](const char* name) { return std::string(name).append(i); };  // "d_" -> "d_0"
    const core::Terms terms = s.effectiveTerms();
    out << row(2, core::fill(core::trc("probe", "light %s"), {i})) << core::lightKindName(light.kind) << ", C_" << i << " "
        << triple(light.color) << ", A_" << i << " " << number(light.ambient) << "\n";
    const bool positional = light.kind != core::LightKind::Directional;
    if (!positional) {
        const glm::dvec3 direction = glm::normalize(glm::dvec3(light.direction));
        out << row(4, core::fill(core::trc("probe", "L_%s (direction)"), {i}))
            << core::fill(core::tr("%s, where the light travels"), {triple(direction)}) << "\n"
            << row(4, "l") << "-L_" << i << " = " << triple(t.l) << "\n";
    } else {
        const glm::dvec3 a(light.attenuation);
        out << row(4, core::fill(core::trc("probe", "P_%s (position)"), {i})) << triple(light.position) << "\n"
            << row(4, core::trc("probe", "attenuation")) << "(k_c, k_l, k_q) = (" << number(a.x) << ", " << number(a.y) << ", "
            << number(a.z) << ")\n";
        if (light.kind == core::LightKind::Spot)
            out << row(4, core::fill(core::trc("probe", "S_%s (axis)"), {i}))
                << core::fill(core::tr("%s, inner %s, outer %s degrees"),
                              {triple(glm::normalize(glm::dvec3(light.direction))), number(light.innerDegrees),
                               number(light.outerDegrees)})
                << "\n";
        out << row(4, "d") << "length(P_" << i << " - p) = " << number(t.distance) << "\n"
            << row(4, "l") << "normalize(P_" << i << " - p) = " << triple(t.l) << "\n";
    }
    out << row(4, "dot(n, l)");
    if (t.flipped)
        out << core::fill(core::tr("%s: two-sided, n becomes -n for this light (dot(-n, l) = %s)"),
                          {number(t.dotNL), number(-t.dotNL)});
    else
        out << number(t.dotNL);
    out << "\n";
    const glm::dvec3 nf = t.flipped ? -n : n;
    const std::string nName = t.flipped ? "-n" : "n";
    out << row(4, symbol("d_")) << "max(0, dot(" << nName << ", l)) = " << number(t.diffuse) << "\n";
    if (specular) {
        if (glm::dot(nf, t.l) <= 0.0) {
            out << row(4, symbol("s_")) << core::fill(core::tr("0 (dot(%s, l) <= 0: no highlight on a face turned away)"), {nName})
                << "\n";
        } else if (s.specularModel == core::SpecularModel::Phong) {
            out << row(4, "r") << "2 dot(" << nName << ", l) " << nName << " - l = " << triple(t.reflected) << "\n"
                << row(4, symbol("s_")) << "max(0, dot(r, v))^alpha = max(0, " << number(glm::dot(t.reflected, r.v))
                << ")^" << number(s.shininess) << " = " << number(t.specular) << "\n";
        } else {
            out << row(4, "h") << "normalize(l + v) = " << triple(t.reflected) << "\n"
                << row(4, symbol("s_")) << "max(0, dot(" << nName << ", h))^alpha = max(0, "
                << number(glm::dot(nf, t.reflected)) << ")^" << number(s.shininess) << " = " << number(t.specular) << "\n";
        }
    }
    out << row(4, symbol("att_"));
    if (!positional) {
        out << core::tr("1 (directional)") << "\n";
    } else {
        const glm::dvec3 a(light.attenuation);
        out << "1 / (k_c + k_l d + k_q d^2) = 1 / (" << number(a.x) << " + " << number(a.y) << " * " << number(t.distance)
            << " + " << number(a.z) << " * " << number(t.distance * t.distance) << ") = " << number(t.attenuation)
            << "\n";
    }
    out << row(4, symbol("spot_"));
    if (light.kind != core::LightKind::Spot) {
        out << core::tr("1 (not a spot)") << "\n";
    } else {
        const double cosine = glm::dot(-t.l, glm::normalize(glm::dvec3(light.direction)));
        const double cosOuter = std::cos(glm::radians(double(light.outerDegrees)));
        const double cosInner = std::cos(glm::radians(double(light.innerDegrees)));
        if (light.innerDegrees == light.outerDegrees)
            out << "inner == outer: dot(-l, S_" << i << ") = " << number(cosine) << (cosine >= cosOuter ? " >= " : " < ")
                << "cos(outer) = " << number(cosOuter) << ": " << number(t.spot) << "\n";
        else
            out << "clamp((dot(-l, S_" << i << ") - cos(outer)) / (cos(inner) - cos(outer)), 0, 1)\n"
                << std::string(VALUE_COLUMN, ' ') << "= clamp((" << number(cosine) << " - " << number(cosOuter) << ") / ("
                << number(cosInner) << " - " << number(cosOuter) << "), 0, 1) = " << number(t.spot) << "\n";
    }
    out << row(4, core::trc("probe", "share")) << "att_" << i << " * spot_" << i << " * C_" << i << " * ("
        << shareFormula(terms, specular, i, s.hasMaterial()) << ") = " << triple(t.share) << "\n";
}

// LIGHTING.md's whole model at the hit, every light term by term, the sum, the clamp and gamma;
// for vertex shading the corners' colours and their interpolation. Returns C_out, what the pixel
// should hold.
glm::dvec3 explainModel(std::ostream& out, const core::SceneState& s, const core::Mesh& mesh, const core::RayHit& hit,
                        const core::PixelExplanation& e) {
    const core::LightingResult& r = e.lighting;
    const core::Terms terms = s.effectiveTerms();
    const bool specular = s.hasSpecular();
    const glm::dvec3 n = glm::normalize(glm::dvec3(core::normalMatrix(core::modelMatrix(s)) * hit.objectNormal));
    out << row(2, core::trc("probe", "eye e")) << triple(s.eye) << "\n"
        << row(2, "v") << "normalize(e - p) = " << triple(r.v) << "\n";
    if (terms != core::Terms{})
        out << row(2, core::trc("probe", "terms")) << core::fill(core::tr("%s (the sum keeps only these)"), {termList(terms)}) << "\n";
    if (s.hasMaterial()) {
        // MATERIALS.md: a colour per term, each said with where it comes from: " (given)", the
        // material's name (" (gold * D)"), else what stands in for it (" (C_m)").
        const std::string named = s.material ? std::string(core::MATERIAL_NAMES[std::size_t(*s.material)]) : std::string();
        const bool d = e.maps && e.maps->diffuse, sMap = e.maps && e.maps->specular, eMap = e.maps && e.maps->emission;
        const auto source = [&](bool given, std::string_view otherwise, std::string_view map) {
            std::string from(" (");
            from.append(given ? core::trc("where a colour comes from", "given") : s.material ? named : std::string(otherwise));
            return from.append(map).append(")");
        };
        core::SurfaceInput in = s.surfaceInput(glm::dvec3(0.0), n, glm::dvec3(e.materialColor));
        if (e.maps) in = core::mappedInput(in, *e.maps);  // the colours with the maps' texels
        out << row(2, core::trc("probe", "material")) << "k_a " << triple(in.ka()) << source(s.ambientColor.has_value(), "C_m", d ? " * D" : "")
            << ", k_d " << triple(in.kd()) << source(s.diffuseColor.has_value(), "C_m", d ? " * D" : "") << "\n"
            << std::string(VALUE_COLUMN, ' ') << "k_s " << triple(in.ks())
            << source(s.specularColor.has_value(), core::tr("--specular, grey"), sMap ? " * S" : "") << ", k_e "
            << triple(in.emission);
        if (eMap) out << " " << core::tr("(with E)");
        if (!terms.emission) out << core::tr(", not among the terms");
        out << "\n";
    }
    // k_s: a number where it is grey (LIGHTING.md's), else its colour.
    const glm::vec3 ks = s.effectiveSpecularColor();
    const std::string ksText = ks.r == ks.g && ks.g == ks.b ? number(ks.r) : triple(ks);
    if (e.maps) {
        // MATERIALS.md's maps at the point: the coordinates, each map's texel and value.
        const core::Textures& t = s.textures;
        out << row(2, core::trc("probe", "maps")) << "(u, v) = (t, s) * repeat = (" << number(e.maps->uv.x) << ", "
            << number(e.maps->uv.y) << "), " << core::TEXTURE_WRAP_NAMES[std::size_t(t.wrap)] << ", "
            << core::TEXTURE_FILTER_NAMES[std::size_t(t.filter)];
        if (t.filter == core::TextureFilter::Mipmap) out << " " << core::tr("(level 0 where magnified)");
        if (s.gamma != 1.0f) out << ", " << core::tr("texels linearised T^gamma");
        out << "\n";
        const auto map = [&](const std::string& name, const core::TextureMap& m, const std::optional<core::TextureSample>& sample) {
            if (!sample) return;
            out << "    " << padded(name, 13) << " " << core::escaped(m.source) << " (" << m.image->width << " x "
                << m.image->height << "): ";
            if (t.filter == core::TextureFilter::Nearest)
                out << core::fill(core::tr("texel (%s, %s)"), {std::to_string(sample->texel.x), std::to_string(sample->texel.y)});
            else
                out << core::fill(core::tr("texels from (%s, %s), weights (%s, %s)"),
                                  {std::to_string(sample->texel.x), std::to_string(sample->texel.y), number(sample->weight.x),
                                   number(sample->weight.y)});
            out << " = " << triple(sample->value) << "\n";
        };
        map(core::trc("probe", "D (diffuse)"), t.diffuse, e.maps->diffuse);
        map(core::trc("probe", "S (specular)"), t.specular, e.maps->specular);
        map(core::trc("probe", "E (emission)"), t.emission, e.maps->emission);
    }
    out << row(2, core::trc("probe", "k_s (specular)"));
    if (specular)
        out << core::fill(core::tr("%s, alpha (shininess) %s, %s"),
                          {ksText, number(s.shininess),
                           s.specularModel == core::SpecularModel::Phong ? core::trc("specular model", "Phong")
                                                                         : core::trc("specular model", "Blinn-Phong")});
    else if (terms.specular)
        out << core::fill(core::tr("%s: no specular term"), {ksText});
    else
        out << core::fill(core::tr("%s, not among the terms: no specular term"), {ksText});
    out << "\n";
    if (s.twoSided) out << row(2, core::trc("probe", "two-sided")) << core::tr("n flips to -n for a light behind the surface") << "\n";
    for (std::size_t i = 0; i < s.lights.size() && i < r.lights.size(); ++i)
        explainLight(out, s, i, s.lights[i], r.lights[i], r, n, specular);
    std::string sum;
    for (std::size_t i = 0; i < r.lights.size(); ++i) sum += (i ? " + share_" : "share_") + std::to_string(i);
    if (r.emission != glm::dvec3(0.0)) sum = "k_e + " + sum;
    out << row(2, core::trc("probe", "sum")) << sum << " = " << triple(r.sum) << "\n"
        << row(2, "C_f") << core::fill(core::tr("clamp(sum, 0, 1) = %s"), {triple(r.color)}) << "\n";
    glm::dvec3 colour = r.color;
    if (s.shading == core::Shading::Vertex) {
        // Gouraud: each corner's C_f (clamped) with the corner's own normal and position, then
        // interpolated across the triangle, perspective-correct (the ray's barycentrics).
        out << "  "
            << core::tr("vertex shading    the pixel is interpolated from its triangle's corners (Gouraud); the terms above\n"
                        "                    are the point's own, what fragment shading would show")
            << "\n";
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
            out << row(2, core::fill(core::trc("probe", "corner %s"), {std::to_string(k)}));
            if (ornament) {
                core::SurfaceInput in = s.surfaceInput(p, normal, glm::dvec3(1.0));
                const glm::dvec3 both = core::evaluateLighting(in, s.lights).sum;
                in.specular = 0.0;
                const glm::dvec3 lit = core::evaluateLighting(in, s.lights).sum;
                out << core::fill(core::tr("world %s, n %s, factor %s, highlight %s, weight %s"),
                                  {triple(p), triple(normal), triple(lit), triple(both - lit), number(weight)});
                factor += weight * lit;
                highlight += weight * (both - lit);
            } else {
                const glm::dvec3 corner =
                    core::evaluateLighting(s.surfaceInput(p, normal, glm::dvec3(v.color)), s.lights).color;
                out << core::fill(core::tr("world %s, n %s, C_f %s, weight %s"),
                                  {triple(p), triple(normal), triple(corner), number(weight)});
                colour += weight * corner;
            }
            out << "\n";
        }
        if (e.maps && !ornament) {
            // MATERIALS.md: the corners light with the untextured colours, the fragment adds its texels.
            const core::GouraudMapped g = core::gouraudMapped(mesh, s, hit, *e.maps);
            colour = g.color;
            out << row(2, core::trc("probe", "with maps"))
                << core::fill(core::tr("P (lit, clamped per corner) %s, H (highlight) %s by the corners' weights;"),
                              {triple(g.lit), triple(g.highlight)})
                << "\n"
                << row(2, "C_f (Gouraud)") << "clamp(k_e + E + D * P + S * H, 0, 1) = " << triple(colour) << "\n";
        } else if (ornament) {
            colour = core::gouraudOrnament(mesh, s, hit, glm::dvec3(e.materialColor), e.maps);
            out << row(2, "C_f (Gouraud)")
                << (s.hasMaterial()
                        ? core::fill(core::tr("clamp(k_e + E + D * (k_a * ambient + k_d * diffuse) + S * highlight, 0, 1), "
                                              "the light's sums by the corners' weights = %s"),
                                     {triple(colour)})
                        : core::fill(core::tr("clamp(C_m * factor + highlight, 0, 1), each by the corners' weights = %s"),
                                     {triple(colour)}))
                << "\n";
        } else {
            out << row(2, "C_f (Gouraud)") << core::fill(core::tr("the corners' C_f by their weights = %s"), {triple(colour)})
                << "\n";
        }
    }
    const glm::dvec3 result = core::applyGamma(colour, s.gamma);
    if (s.gamma != 1.0f)
        out << row(2, "C_out") << "C_f^(1/gamma), gamma " << number(s.gamma) << " = " << triple(result) << "\n";
    else
        out << row(2, "C_out") << core::tr("C_f (gamma 1: no correction)") << "\n";
    return result;
}

}  // namespace

std::string windowTitle(const core::SceneState& s) {
    std::string title = "lightlab | " + std::string(core::stageName(s.stage)) + " | " +
                        core::fill(core::trc("window title", "ambient %s"), {describe(s.lights[0].ambient)}) + " | " +
                        core::fill(core::trc("window title", "rotate %s, %s"), {describe(float(s.rotateX)), describe(float(s.rotateY))}) +
                        " | " + std::string(core::objectName(s.effectiveObject())) + ", " +
                        core::fill(core::trc("window title", "%s normals"), {core::normalsName(s.effectiveNormals())});
    if (s.isEgg()) {
        const core::EggParams& e = s.egg;
        if (!e.species.empty()) {  // measured: Baker's profile of the species, at the egg's length
            title += " | L " + describe(float(e.length)) + " " + std::string(e.species);
        } else {
            title += " | L " + describe(float(e.length)) + " B " + describe(float(e.breadth)) + " w " + describe(float(e.shift));
            if (s.effectiveObject() != core::ObjectKind::Hugelschaffer) title += " D " + describe(float(e.effectiveD4()));
        }
        if (!s.eggPreset.empty()) title += " (" + s.eggPreset + ")";
    }
    if (s.ornament()) title += " | " + core::fill(core::trc("window title", "pattern %s"), {core::escaped(s.patternName)});
    // LIGHTING.md's model past the sheet, each part only where it differs from the sheet's, so
    // the sheet's stages keep their titles. Labels and values come from the parameter table, the
    // values written as the command line takes them.
    if (s.specular > 0.0f)
        title += " | " + titled(s, "specular") + " " + setting(s, "specular-model") + ", " + titled(s, "shininess");
    if (s.shading == core::Shading::Vertex || pastTheSheetsLight(s))
        title += " | " + core::fill(core::trc("window title", "%s shading"), {setting(s, "shading")});
    // Every other row with a title where the state differs from the sheet's (gamma, terms, and a
    // new parameter given a .title), then the samples and the mistake.
    static const core::SceneState sheet;
    for (const core::Parameter& p : core::parameters()) {
        const std::string_view n = p.name;
        if (p.title.empty() || p.lightZero || n == "pattern" || n == "specular" || n == "shininess" || n == "shading" ||
            n == "mistake")
            continue;
        if (const auto value = p.get(s); value && value != p.get(sheet)) title += " | " + titled(s, n);
    }
    if (s.samples > 1) title += " | " + core::trn("%d samples", "%d samples", s.samples);
    if (s.mistake != core::Mistake::None) title += " | " + titled(s, "mistake");
    return title;
}

// What `lightlab probe --at X,Y` prints for the pixel (x, y) of the state's picture, which holds
// `rendered` there, with the mesh the state draws; the window's probe prints the same.
void writeProbe(std::ostream& out, const core::SceneState& s, const core::Mesh& mesh, int x, int y, glm::vec3 rendered) {
    out << core::fill(core::tr("lightlab probe: pixel (%s, %s) of %s x %s, stage %s, %s"),
                      {std::to_string(x), std::to_string(y), std::to_string(s.width), std::to_string(s.height),
                       core::stageName(s.stage), core::objectName(s.effectiveObject())})
        << "\n";
    const auto hit = core::castPixel(mesh, s, x, y);
    if (!hit) {
        const glm::vec3 background = unorm8(glm::dvec3(s.background));
        const std::string axis = s.axes ? core::tr(", or an axis where one crosses it") : std::string();
        out << "  "
            << (s.transparentBackground
                    ? core::fill(core::tr("the ray through this pixel misses the object: the background, transparent (alpha 0) %s%s"),
                                 {triple(background, 0), axis})
                : background == glm::vec3(0.0f)
                    ? core::fill(core::tr("the ray through this pixel misses the object: the background, black %s%s"),
                                 {triple(background, 0), axis})
                    : core::fill(core::tr("the ray through this pixel misses the object: the background, %s%s"),
                                 {triple(background, 0), axis}))
            << "\n"
            << row(2, core::trc("probe", "rendered")) << triple(rendered, 0) << "\n";
        return;
    }
    const core::PixelExplanation e = core::explainHit(s, *hit);
    out << row(2, core::trc("probe", "surface point"))
        << core::fill(core::tr("object %s, world %s, triangle %s"),
                      {triple(hit->objectPosition), triple(hit->worldPosition), std::to_string(hit->triangle)})
        << "\n"
        << row(2, core::trc("probe", "normal n"))
        << core::fill(core::tr("object %s -> world (normal matrix) %s"), {triple(hit->objectNormal), triple(e.worldNormal)})
        << "\n"
        << row(2, core::trc("probe", "C_m (material)")) << triple(e.materialColor);
    if (e.ornamentLayer >= 0) {
        const core::Motif& motif = s.pattern.layers[std::size_t(e.ornamentLayer)];
        out << "  "
            << core::fill(core::tr("(%s, motif %s of %s in the pattern %s, dye %s)"),
                          {io::motifKindName(motif.kind), std::to_string(e.ornamentLayer + 1),
                           std::to_string(s.pattern.layers.size()), core::escaped(s.patternName), hexColor(motif.color)});
    }
    else if (s.ornament()) out << "  " << core::tr("(no ornament here: the background dye)");
    out << "\n";
    // The 8-bit reference is the model's output after gamma (the sheet's stages: eq. 1 or eq. 3).
    glm::dvec3 output = e.output;
    if (pastTheSheet(s)) {
        output = explainModel(out, s, mesh, *hit, e);
    } else {
        const core::Light light = s.light();
        out << row(2, core::trc("probe", "C_l (light)")) << triple(light.color) << "\n"
            << row(2, core::trc("probe", "A_l (ambient)")) << light.ambient << "\n";
        if (s.lightingModel() == core::LightingModel::Ambient) {
            out << "  " << core::tr("C_f = C_m * C_l * A_l (eq. 1)") << "\n";
        } else {
            out << row(2, core::trc("probe", "L (direction)")) << triple(light.direction) << "\n"
                << row(2, "dot(n, -L)") << e.dotNL << "\n"
                << row(2, "A_d") << (s.twoSided ? "|dot(n, -L)|" : "max(0, dot(n, -L))") << " = " << e.diffuse << "\n"
                << "  " << core::tr("C_f = C_m * C_l * (A_l + A_d) (eq. 3)") << "\n";
        }
        out << "      " << core::fill(core::tr("= %s, clamped to [0, 1] %s"), {triple(e.unclamped), triple(e.color)}) << "\n";
    }
    const glm::vec3 reference = unorm8(output);
    out << row(2, core::trc("probe", "reference, 8-bit")) << triple(reference, 0) << "\n"
        << row(2, core::trc("probe", "rendered")) << triple(rendered, 0) << "  ";
    const glm::vec3 difference = glm::abs(rendered - reference);
    const float worst = std::max({difference.r, difference.g, difference.b});
    if (worst <= 3.0f)
        out << core::tr("(within 3/255 of the reference)");
    else if (s.axes)
        out << core::tr("(NOT within 3/255 of the reference; an axis may cross this pixel: try --no-axes)");
    else
        out << core::tr("(NOT within 3/255 of the reference)");
    out << "\n";
}

}  // namespace lightlab::app
