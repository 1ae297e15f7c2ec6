#include "core/LightModel.h"

#include "core/Translate.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <numbers>
#include <sstream>

namespace lightlab::core {

namespace {

// normalize(x), or the zero vector where x has length 0 (see the header).
glm::dvec3 normalizedOrZero(glm::dvec3 x) {
    const double length = glm::length(x);
    return length > 0.0 ? x / length : glm::dvec3(0.0);
}

double cosDegrees(float degrees) { return std::cos(double(degrees) * std::numbers::pi / 180.0); }

// spot_i of LIGHTING.md from c = dot(-l, S).
double spotFactor(double c, float innerDegrees, float outerDegrees) {
    const double cosOuter = cosDegrees(outerDegrees);
    if (innerDegrees == outerDegrees) return c >= cosOuter ? 1.0 : 0.0;
    return std::clamp((c - cosOuter) / (cosDegrees(innerDegrees) - cosOuter), 0.0, 1.0);
}

LightTerm evaluateLight(const SurfaceInput& s, const LightSource& light, glm::dvec3 v) {
    LightTerm t;
    if (light.kind == LightKind::Directional) {
        t.l = -normalizedOrZero(glm::dvec3(light.direction));
    } else {
        const glm::dvec3 toLight = glm::dvec3(light.position) - s.position;
        t.distance = glm::length(toLight);
        t.l = normalizedOrZero(toLight);
        const glm::dvec3 k(light.attenuation);
        t.attenuation = 1.0 / (k.x + k.y * t.distance + k.z * t.distance * t.distance);
        if (light.kind == LightKind::Spot) {
            const glm::dvec3 axis = normalizedOrZero(glm::dvec3(light.direction));
            // A zero l (the light at p) has no direction: outside every cone.
            t.spot = t.l == glm::dvec3(0.0) ? 0.0 : spotFactor(glm::dot(-t.l, axis), light.innerDegrees, light.outerDegrees);
        }
    }

    t.dotNL = glm::dot(s.normal, t.l);
    t.flipped = s.twoSided && t.dotNL < 0.0;
    const glm::dvec3 n = t.flipped ? -s.normal : s.normal;
    const double nl = t.flipped ? -t.dotNL : t.dotNL;

    t.diffuse = std::max(0.0, nl);
    double base;
    if (s.model == SpecularModel::Phong) {
        t.reflected = 2.0 * nl * n - t.l;
        base = glm::dot(t.reflected, v);
    } else {
        t.reflected = normalizedOrZero(t.l + v);
        base = glm::dot(n, t.reflected);
    }
    t.specular = nl > 0.0 ? std::pow(std::max(0.0, base), s.shininess) : 0.0;

    const glm::dvec3 color(light.color);
    glm::dvec3 inner(0.0);
    if (s.terms.ambient) inner += s.ka() * double(light.ambient);
    if (s.terms.diffuse) inner += s.kd() * t.diffuse;
    if (s.terms.specular) inner += s.ks() * t.specular;
    t.share = t.attenuation * t.spot * color * inner;
    return t;
}

bool finite(glm::vec3 x) { return std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z); }

std::string number(double x) {
    std::ostringstream out;
    out << x;
    return out.str();
}

}  // namespace

LightingResult evaluateLighting(const SurfaceInput& surface, std::span<const LightSource> lights) {
    LightingResult result;
    result.v = normalizedOrZero(surface.eye - surface.position);
    if (surface.terms.emission) result.emission = surface.emission;
    result.sum = result.emission;
    result.lights.reserve(lights.size());
    for (const LightSource& light : lights) {
        result.lights.push_back(evaluateLight(surface, light, result.v));
        result.sum += result.lights.back().share;
    }
    result.color = glm::clamp(result.sum, 0.0, 1.0);
    return result;
}

glm::dvec3 applyGamma(glm::dvec3 color, double gamma) {
    const double e = 1.0 / gamma;
    return {std::pow(color.r, e), std::pow(color.g, e), std::pow(color.b, e)};
}

std::optional<std::string> validateLight(const LightSource& light) {
    if (!finite(light.color)) return tr("color must be three finite numbers");
    if (!std::isfinite(light.ambient)) return tr("ambient must be a finite number");
    if (light.kind != LightKind::Point) {
        if (!finite(light.direction)) return tr("direction must be three finite numbers");
        if (light.direction == glm::vec3(0.0f)) return tr("direction must not be (0, 0, 0)");
    }
    if (light.kind == LightKind::Directional) return std::nullopt;

    if (!finite(light.position)) return tr("position must be three finite numbers");
    const glm::vec3 k = light.attenuation;
    if (!finite(k)) return tr("attenuation must be three finite numbers");
    if (k.x < 0 || k.y < 0 || k.z < 0 || k == glm::vec3(0.0f)) return tr("attenuation must be three numbers >= 0, not all 0");
    if (light.kind == LightKind::Point) return std::nullopt;

    const float inner = light.innerDegrees, outer = light.outerDegrees;
    if (!std::isfinite(inner) || !std::isfinite(outer)) return tr("angles must be two finite numbers (inner, outer)");
    if (inner < 0) return fill(tr("angles: inner must be >= 0 degrees, not %s"), {number(inner)});
    if (outer >= 90) return fill(tr("angles: outer must be < 90 degrees, not %s"), {number(outer)});
    if (inner > outer) return fill(tr("angles: inner must be <= outer, not %s > %s"), {number(inner), number(outer)});
    return std::nullopt;
}

std::optional<std::string> validateLights(std::span<const LightSource> lights) {
    if (lights.empty() || lights.size() > std::size_t(MAX_LIGHTS))
        return fill(tr("a scene has 1 to %s lights, not %s"), {std::to_string(MAX_LIGHTS), std::to_string(lights.size())});
    for (std::size_t i = 0; i < lights.size(); ++i)
        if (auto problem = validateLight(lights[i])) return fill(tr("light %s: %s"), {std::to_string(i), *problem});
    return std::nullopt;
}

}  // namespace lightlab::core
