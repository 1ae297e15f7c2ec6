#include "core/Gizmos.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace lightlab::core {
namespace {

constexpr glm::vec3 NO_NORMAL{0.0f};  // lines are unlit

// Lines added to a mesh, as pairs of indices.
struct LineMesh {
    Mesh mesh;
    LineMesh() { mesh.primitive = Primitive::Lines; }
    void line(glm::vec3 a, glm::vec3 b, glm::vec3 color) {
        const auto first = std::uint32_t(mesh.vertices.size());
        mesh.vertices.push_back({a, color, NO_NORMAL, {}});
        mesh.vertices.push_back({b, color, NO_NORMAL, {}});
        mesh.indices.push_back(first);
        mesh.indices.push_back(first + 1);
    }
    // From `from` along the unit `direction`, `length` long, with a two-stroke head in the plane
    // of `direction` and `side` (a unit vector across it).
    void arrow(glm::vec3 from, glm::vec3 direction, float length, glm::vec3 side, glm::vec3 color) {
        const glm::vec3 tip = from + direction * length;
        line(from, tip, color);
        const float head = length * 0.2f;
        line(tip, tip - direction * head + side * head * 0.5f, color);
        line(tip, tip - direction * head - side * head * 0.5f, color);
    }
    // A circle of `radius` about `centre` in the plane of the unit vectors a and b.
    void circle(glm::vec3 centre, glm::vec3 a, glm::vec3 b, float radius, glm::vec3 color, int segments = 24) {
        for (int i = 0; i < segments; ++i) {
            const double t0 = 2.0 * std::numbers::pi * i / segments, t1 = 2.0 * std::numbers::pi * (i + 1) / segments;
            line(centre + radius * (float(std::cos(t0)) * a + float(std::sin(t0)) * b),
                 centre + radius * (float(std::cos(t1)) * a + float(std::sin(t1)) * b), color);
        }
    }
};

glm::vec3 unitOr(glm::vec3 v, glm::vec3 fallback) {
    const float length = glm::length(v);
    return length > 1e-12f ? v / length : fallback;
}

// A unit vector across `d` (not parallel to it).
glm::vec3 across(glm::vec3 d, glm::vec3 preferred) {
    const glm::vec3 c = glm::cross(d, preferred);
    return glm::length(c) > 1e-4f ? glm::normalize(c) : glm::normalize(glm::cross(d, glm::vec3(1, 0, 0)));
}

// A light's colour where it can be seen on black, grey where it is too dark.
glm::vec3 visible(glm::vec3 color) { return std::max({color.r, color.g, color.b}) < 0.25f ? glm::vec3(0.5f) : color; }

}  // namespace

SurfacePoint surfacePoint(const SceneState& s, const RayHit& hit) {
    const glm::mat4 model = modelMatrix(s);
    return {glm::vec3(model * glm::vec4(hit.objectPosition, 1.0f)),
            unitOr(normalMatrix(model) * hit.objectNormal, glm::vec3(0, 1, 0))};
}

std::vector<ProbeVector> probeVectors(const SceneState& s, const RayHit& hit) {
    const SurfacePoint point = surfacePoint(s, hit);
    const glm::vec3 p = point.position, n = point.normal;
    const glm::vec3 v = unitOr(s.eye - p, n);
    std::vector<ProbeVector> out;
    out.push_back({"n", p, n, NORMAL_ARROW, s.vectorLength});
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        const LightSource& light = s.lights[i];
        const glm::vec3 l = light.kind == LightKind::Directional ? unitOr(-light.direction, n)
                                                                  : unitOr(light.position - p, n);
        std::string name("l");  // appended: GCC 12's -Wrestrict misfires on "l" + std::string
        if (s.lights.size() > 1) name += std::to_string(i);
        out.push_back({name, p, l, visible(light.color), s.vectorLength});
    }
    out.push_back({"v", p, v, VIEW_ARROW, s.vectorLength});
    const glm::vec3 l = out[1].direction;  // light 0's
    const bool phong = s.specularModel == SpecularModel::Phong;
    const glm::vec3 mirror = phong ? unitOr(2.0f * glm::dot(n, l) * n - l, n) : unitOr(l + v, n);
    out.push_back({phong ? "r" : "h", p, mirror, MIRROR_ARROW, s.vectorLength});
    return out;
}

Mesh probeArrows(const SceneState& s, const RayHit& hit) {
    const std::vector<ProbeVector> vectors = probeVectors(s, hit);
    const glm::vec3 v = vectors[vectors.size() - 2].direction;  // each head lies in the plane facing the viewer
    const float endOn = float(std::cos(END_ON_DEGREES * std::numbers::pi / 180.0));
    LineMesh out;
    for (const ProbeVector& a : vectors) {
        const glm::vec3 toEye = unitOr(s.eye - a.tip(), v);
        const float facing = glm::dot(a.direction, toEye);
        if (std::abs(facing) < endOn) {
            out.arrow(a.from, a.direction, a.length, across(a.direction, v), a.color);
            continue;
        }
        // Seen end-on: the shaft, and a ring about the tip facing the eye, a dot in it where the
        // arrow comes towards the eye (as a head seen from the front), a cross where it goes away.
        const glm::vec3 side = across(toEye, glm::vec3(0, 1, 0)), up = glm::cross(toEye, side);
        const float r = a.length * 0.14f;
        out.line(a.from, a.tip(), a.color);
        out.circle(a.tip(), side, up, r, a.color, 16);
        const float mark = facing > 0.0f ? r * 0.25f : r * 0.7f;
        for (const glm::vec3& d : {side + up, side - up})
            out.line(a.tip() - glm::normalize(d) * mark, a.tip() + glm::normalize(d) * mark, a.color);
    }
    return std::move(out.mesh);
}

Mesh lightGizmos(const SceneState& s, unsigned kinds) {
    LineMesh out;
    for (const LightSource& light : s.lights) {
        if (!(kinds >> unsigned(light.kind) & 1u)) continue;
        const glm::vec3 color = visible(light.color);
        switch (light.kind) {
            case LightKind::Directional: {
                // From outside the object, along L, towards the origin; beside an axis where it
                // would lie on one (the sheet's light straight down would hide +Y).
                const glm::vec3 d = unitOr(light.direction, glm::vec3(0, -1, 0));
                const glm::vec3 side = across(d, glm::normalize(s.eye));
                const float onAxis = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
                const glm::vec3 start = -d * 2.6f + (onAxis > 0.96f ? side * 0.45f : glm::vec3(0.0f));
                out.arrow(start, d, 0.9f, side, color);
                break;
            }
            case LightKind::Point: {
                const float r = 0.08f;
                out.circle(light.position, {1, 0, 0}, {0, 1, 0}, r, color, 16);
                out.circle(light.position, {0, 1, 0}, {0, 0, 1}, r, color, 16);
                out.circle(light.position, {0, 0, 1}, {1, 0, 0}, r, color, 16);
                break;
            }
            case LightKind::Spot: {
                const glm::vec3 axis = unitOr(light.direction, glm::vec3(0, -1, 0));
                const glm::vec3 a = across(axis, glm::vec3(0, 1, 0)), b = glm::cross(axis, a);
                const float height = 0.8f;
                for (float degrees : {light.innerDegrees, light.outerDegrees}) {
                    const float radius = height * std::tan(degrees * float(std::numbers::pi) / 180.0f);
                    const glm::vec3 base = light.position + axis * height;
                    out.circle(base, a, b, radius, color);
                    for (glm::vec3 side : {a, -a, b, -b}) out.line(light.position, base + side * radius, color);
                }
                break;
            }
        }
    }
    return std::move(out.mesh);
}

Mesh normalLines(const Mesh& mesh, float length) {
    LineMesh out;
    if (mesh.primitive != Primitive::Triangles) return std::move(out.mesh);
    out.mesh.vertices.reserve(mesh.vertices.size() * 2);
    out.mesh.indices.reserve(mesh.vertices.size() * 2);
    for (const Vertex& v : mesh.vertices) out.line(v.position, v.position + v.normal * length, NORMAL_LINE);
    return std::move(out.mesh);
}

void append(Mesh& to, const Mesh& from) {
    const auto offset = std::uint32_t(to.vertices.size());
    to.vertices.insert(to.vertices.end(), from.vertices.begin(), from.vertices.end());
    for (std::uint32_t i : from.indices) to.indices.push_back(offset + i);
}

}  // namespace lightlab::core
