#include "core/Revolution.h"

#include "core/Normals.h"
#include "core/Translate.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <stdexcept>
#include <string>

namespace lightlab::core {
namespace {

struct Ring {
    double x;
    double r;       // radius, 0 at the poles
    double halfDr2;  // (r^2)' / 2
    float s;        // surface coordinate along the solid
};

double ringX(const Profile& p, const RevolutionOptions& o, int i) {
    if (i == 0) return p.xMin;  // exact poles, whatever the rounding of the steps
    if (i == o.stacks) return p.xMax;
    const double f = double(i) / o.stacks;
    if (o.spacing == Spacing::Cosine) {
        const double mid = 0.5 * (p.xMin + p.xMax), half = 0.5 * (p.xMax - p.xMin);
        return mid - half * std::cos(std::numbers::pi * f);
    }
    return p.xMin + (p.xMax - p.xMin) * f;
}

Ring makeRing(const Profile& p, const RevolutionOptions& o, int i) {
    const double x = ringX(p, o, i);
    const Dual r2 = p.radiusSquared(Dual{x, 1.0});
    const bool pole = i == 0 || i == o.stacks;
    // At the poles r^2 is 0 up to rounding; a tiny negative value there must not become NaN.
    const double r = pole ? 0.0 : std::sqrt(std::max(0.0, r2.v));
    return {x, r, 0.5 * r2.d, float((x - p.xMin) / (p.xMax - p.xMin))};
}

glm::vec3 ringNormal(const Ring& ring, bool atStart, bool atEnd, double c, double s) {
    // (r^2)' unbounded (Baker's blunt pole when lambda > 1): the tangent is across the axis there,
    // so the normal is along it, pointing away from the solid.
    if (!std::isfinite(ring.halfDr2)) return {ring.halfDr2 > 0 ? -1.0f : 1.0f, 0.0f, 0.0f};
    const glm::dvec3 n{-ring.halfDr2, ring.r * c, ring.r * s};
    if (auto unit = normalizeSafe(n)) return *unit;
    // (r^2)' = 0 at a pole (a pointed tip): the limit of the normal is still along the axis.
    if (atStart) return {-1.0f, 0.0f, 0.0f};
    if (atEnd) return {1.0f, 0.0f, 0.0f};
    return glm::vec3(0.0f, float(c), float(s));
}

void checkCounts(const RevolutionOptions& o) {
    if (o.stacks < MIN_STACKS)
        throw std::invalid_argument(
            fill(tr("stacks must be at least %s, got %s"), {std::to_string(MIN_STACKS), std::to_string(o.stacks)}));
    if (o.slices < MIN_SLICES)
        throw std::invalid_argument(
            fill(tr("slices must be at least %s, got %s"), {std::to_string(MIN_SLICES), std::to_string(o.slices)}));
}

}  // namespace

std::size_t revolutionVertexCount(int stacks, int slices, NormalMode normals) {
    if (normals == NormalMode::Smooth) return std::size_t(stacks + 1) * std::size_t(slices + 1);
    return std::size_t(slices) * (4 * std::size_t(stacks - 2) + 2 * 3);
}

std::size_t revolutionTriangleCount(int stacks, int slices) { return 2 * std::size_t(slices) * std::size_t(stacks - 1); }

glm::vec3 revolutionNormal(const Profile& profile, double x, double phi) {
    const Dual r2 = profile.radiusSquared(Dual{x, 1.0});
    const Ring ring{x, std::sqrt(std::max(0.0, r2.v)), 0.5 * r2.d, 0.0f};
    return ringNormal(ring, x <= profile.xMin, x >= profile.xMax, std::cos(phi), std::sin(phi));
}

Mesh makeRevolution(const Profile& p, const RevolutionOptions& o) {
    checkCounts(o);
    const int stacks = o.stacks, slices = o.slices;

    std::vector<Ring> rings(std::size_t(stacks) + 1);
    for (int i = 0; i <= stacks; ++i) rings[i] = makeRing(p, o, i);
    std::vector<double> cosPhi(std::size_t(slices) + 1), sinPhi(std::size_t(slices) + 1);
    for (int j = 0; j < slices; ++j) {
        const double phi = 2.0 * std::numbers::pi * j / slices;
        cosPhi[j] = std::cos(phi);
        sinPhi[j] = std::sin(phi);
    }
    cosPhi[slices] = cosPhi[0];  // the seam column repeats the first exactly
    sinPhi[slices] = sinPhi[0];

    auto position = [&](int i, int j) {
        const Ring& ring = rings[i];
        return glm::vec3(float(ring.x), float(ring.r * cosPhi[j]), float(ring.r * sinPhi[j]));
    };
    auto surface = [&](int i, int j) { return glm::vec2(rings[i].s, float(j) / float(slices)); };

    Mesh mesh;
    mesh.vertices.reserve(revolutionVertexCount(stacks, slices, o.normals));
    mesh.indices.reserve(3 * revolutionTriangleCount(stacks, slices));

    if (o.normals == NormalMode::Smooth) {
        for (int i = 0; i <= stacks; ++i)
            for (int j = 0; j <= slices; ++j)
                mesh.vertices.push_back({position(i, j), o.color,
                                         ringNormal(rings[i], i == 0, i == stacks, cosPhi[j], sinPhi[j]),
                                         surface(i, j)});
        const auto row = std::uint32_t(slices + 1);
        for (int i = 0; i < stacks; ++i)
            for (int j = 0; j < slices; ++j) {
                const std::uint32_t v00 = i * row + j, v01 = v00 + 1, v10 = v00 + row, v11 = v10 + 1;
                if (i != 0) mesh.indices.insert(mesh.indices.end(), {v00, v01, v11});
                if (i != stacks - 1) mesh.indices.insert(mesh.indices.end(), {v00, v11, v10});
            }
        return mesh;
    }

    // Flat: every face its own vertices, its normal from them (eq. 7-12). The quads are planar
    // (two parallel chords of circles), so either triangle of a quad gives its normal; the pole
    // fans take the one triangle that is not degenerate.
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            const glm::vec3 p00 = position(i, j), p01 = position(i, j + 1);
            const glm::vec3 p10 = position(i + 1, j), p11 = position(i + 1, j + 1);
            const auto base = std::uint32_t(mesh.vertices.size());
            const bool startPole = i == 0, endPole = i == stacks - 1;
            const std::optional<glm::vec3> n = startPole ? faceNormal(p00, p11, p10) : faceNormal(p00, p01, p11);
            // A face too thin for float (slices in the thousands near a pole) falls back to the
            // analytic normal at its centre rather than to nothing.
            const glm::vec3 normal =
                n ? *n
                  : revolutionNormal(p, 0.5 * (rings[i].x + rings[i + 1].x), 2.0 * std::numbers::pi * (j + 0.5) / slices);
            auto add = [&](glm::vec3 pos, int ii, int jj) {
                mesh.vertices.push_back({pos, o.color, normal, surface(ii, jj)});
            };
            if (startPole) {
                add(p00, i, j), add(p11, i + 1, j + 1), add(p10, i + 1, j);
                mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2});
            } else if (endPole) {
                add(p00, i, j), add(p01, i, j + 1), add(p11, i + 1, j + 1);
                mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2});
            } else {
                add(p00, i, j), add(p01, i, j + 1), add(p11, i + 1, j + 1), add(p10, i + 1, j);
                mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
            }
        }
    return mesh;
}

}  // namespace lightlab::core
