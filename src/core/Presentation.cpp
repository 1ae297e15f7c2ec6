#include "core/Presentation.h"

#include "core/Parameters.h"
#include "core/LightSpec.h"
#include "core/Materials.h"
#include "core/Translate.h"

#include <cstdio>
#include <sstream>

namespace lightlab::core {
namespace {

std::string triple(glm::vec3 v) {
    char text[96];
    v += 0.0f;  // -0 as 0
    std::snprintf(text, sizeof text, "(%.3g, %.3g, %.3g)", double(v.x), double(v.y), double(v.z));
    return text;
}

}  // namespace

const std::vector<ParameterGroup>& parameterGroups() {
    static const std::vector<ParameterGroup> all = {
        {N_("Scene"), {"stage", "object", "object-color", "normals", "stacks", "slices", "rotate-x", "rotate-y"}},
        {N_("Egg and pattern"), {"egg-a", "egg-b", "egg-length", "egg-preset", "egg-species", "egg-breadth", "egg-shift", "egg-d4",
                             "pattern"}},
        {N_("Material and model"), {"material", "ambient-color", "diffuse-color", "specular", "specular-color", "emission",
                                "shininess", "specular-model", "shading", "two-sided", "gamma", "terms"}},
        {N_("Lighting maps"), {"texture", "specular-map", "emission-map", "texture-filter", "texture-wrap", "texture-repeat"}},
        {N_("Camera and picture"), {"eye", "zoom", "width", "height", "background", "no-axes", "show-normals"}},
    };
    return all;
}

std::string equationText(const SceneState& s) {
    std::ostringstream out;
    const Terms terms = s.effectiveTerms();
    const glm::vec3 cm = s.effectiveObjectColor();
    const auto lightLines = [&] {
        for (std::size_t i = 0; i < s.lights.size(); ++i) {
            const LightSource& l = s.lights[i];
            out << "\n" << fill(tr("light %s: %s"), {std::to_string(i), trc("light kind", lightKindName(l.kind))}) << ", C = " << triple(l.color)
                << ", A = " << l.ambient;
            if (l.kind == LightKind::Directional) out << ", l = -L = " << triple(-l.direction);
            else out << ", P = " << triple(l.position) << ", att = 1 / (" << l.attenuation.x << " + " << l.attenuation.y
                     << " d + " << l.attenuation.z << " d^2)";
            if (l.kind == LightKind::Spot) {
                std::ostringstream inner, outer;
                inner << l.innerDegrees, outer << l.outerDegrees;
                out << fill(tr(", cone %s to %s degrees"), {inner.str(), outer.str()});
            }
        }
    };
    const bool sheet = s.lights.size() == 1 && s.lights[0].kind == LightKind::Directional && s.specular == 0.0f &&
                       !s.hasMaterial();
    if (sheet) {
        const LightSource& l = s.lights[0];
        if (s.stage == Stage::Ambient || !terms.diffuse)
            out << "C_f = C_m * C_l * A_l   " << tr("(eq. 1)") << "\n";
        else
            out << "C_f = C_m * C_l * (A_l + A_d),  A_d = " << (s.twoSided ? "|dot(n, l)|" : "max(0, dot(n, l))")
                << "   " << tr("(eq. 3)") << "\n";
        out << "C_m = " << triple(cm) << (s.ornament() ? tr(" (the ornament's where it lies)") : "") << ", C_l = "
            << triple(l.color) << ", A_l = " << l.ambient << ", l = -L = " << triple(-l.direction);
    } else if (s.hasMaterial()) {
        // MATERIALS.md: a colour per term, the maps' texels in them.
        const Textures& t = s.textures;
        out << "C_f = clamp(k_e" << (t.emission ? " + E" : "")
            << " + sum_i att_i * spot_i * C_i * (k_a" << (t.diffuse ? " D" : "") << " A_i + k_d" << (t.diffuse ? " D" : "")
            << " d_i + k_s" << (t.specular ? " S" : "") << " s_i))\n"
            << "k_a = " << triple(s.effectiveAmbientColor().value_or(cm)) << ", k_d = "
            << triple(s.effectiveDiffuseColor().value_or(cm)) << "\nk_s = " << triple(s.effectiveSpecularColor())
            << ", k_e = " << triple(s.emission) << ", alpha = " << s.shininess;
        if (s.material) out << " (" << MATERIAL_NAMES[std::size_t(*s.material)] << ")";
        for (auto [name, map] : {std::pair{"D", &t.diffuse}, {"S", &t.specular}, {"E", &t.emission}})
            if (*map) out << "\n" << fill(tr("%s = %s at (u, v)"), {name, map->source});
        lightLines();
    } else {
        out << "C_f = clamp(sum_i att_i * spot_i * (C_m * C_i * (A_i + d_i) + C_i * k_s * s_i))\n"
            << "d_i = " << (s.twoSided ? "|dot(n, l_i)|" : "max(0, dot(n, l_i))") << ", s_i = "
            << (s.specularModel == SpecularModel::Phong ? "max(0, dot(r_i, v))^alpha" : "max(0, dot(n, h_i))^alpha")
            << "\nC_m = " << triple(cm) << ", k_s = " << s.specular << ", alpha = " << s.shininess;
        lightLines();
    }
    if (!(terms == Terms{})) out << "\n" << tr("terms: ") << (terms.ambient ? "ambient " : "") << (terms.diffuse ? "diffuse " : "")
                                       << (terms.specular ? "specular " : "") << (terms.emission ? "emission" : "");
    if (s.shading == Shading::Vertex) out << "\n" << tr("per vertex (Gouraud): the corners' C_f interpolated");
    if (s.gamma != 1.0f) out << "\nC_out = C_f^(1 / " << s.gamma << ")";
    // A mistake drawn on purpose: the equations above are the right ones, the picture is not.
    if (s.mistake != Mistake::None)
        out << "\n" << fill(tr("drawn with the mistake %s (not the equations above): %s"), {mistakeName(s.mistake), tr(mistakeText(s.mistake).what)});
    return out.str();
}

}  // namespace lightlab::core
