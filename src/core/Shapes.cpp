#include "core/Shapes.h"

#include "core/Translate.h"

#include <cmath>
#include <cstdio>

namespace lightlab::core {

glm::vec2 cubeTextureCoordinates(glm::vec3 p, glm::vec3 n) {
    // MATERIALS.md's table: each face the whole image, upright as seen from outside.
    if (n.z > 0.5f) return {(p.x + 1) / 2, (1 - p.y) / 2};
    if (n.z < -0.5f) return {(1 - p.x) / 2, (1 - p.y) / 2};
    if (n.x > 0.5f) return {(1 - p.z) / 2, (1 - p.y) / 2};
    if (n.x < -0.5f) return {(p.z + 1) / 2, (1 - p.y) / 2};
    if (n.y > 0.5f) return {(p.x + 1) / 2, (p.z + 1) / 2};
    return {(p.x + 1) / 2, (1 - p.z) / 2};
}

Mesh makeCube(glm::vec3 color) {
    // Each face: its normal n and two edge directions u, v with u x v = n, so the corners
    // -u-v, +u-v, +u+v, -u+v wind counter-clockwise seen from outside.
    struct Face { glm::vec3 n, u, v; };
    static const Face FACES[6] = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
    };
    Mesh mesh;
    mesh.vertices.reserve(24);
    mesh.indices.reserve(36);
    for (const Face& f : FACES) {
        const auto base = std::uint32_t(mesh.vertices.size());
        for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
            const glm::vec3 p = f.n + c.x * f.u + c.y * f.v;
            const glm::vec2 uv = cubeTextureCoordinates(p, f.n);
            mesh.vertices.push_back({p, color, f.n, glm::vec2(uv.y, uv.x)});  // surface (s, t) = (v, u)
        }
        mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return mesh;
}

Mesh makeAxes(float length, bool light) {
    Mesh mesh;
    mesh.primitive = Primitive::Lines;
    const glm::vec3 dirs[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const glm::vec3 onLight(0.8f, 0.55f, 0.85f);
    for (const glm::vec3& d : dirs) {
        const auto base = std::uint32_t(mesh.vertices.size());
        const glm::vec3 color = light ? d * onLight : d;
        mesh.vertices.push_back({glm::vec3(0.0f), color, glm::vec3(0.0f), glm::vec2(0.0f)});
        mesh.vertices.push_back({d * length, color, glm::vec3(0.0f), glm::vec2(0.0f)});
        mesh.indices.insert(mesh.indices.end(), {base, base + 1});
    }
    return mesh;
}

Profile ellipsoidProfile(double a, double b) {
    const double k = (b * b) / (a * a);
    return {-a, a, [a, k](Dual x) { return k * (Dual(a * a) - x * x); }};
}

Profile hugelschafferProfile(double length, double breadth, double shift) {
    const double L = length, B = breadth, w = shift;
    return {-L / 2, L / 2, [L, B, w](Dual x) {
                return Dual(B * B / 4) * (Dual(L * L) - 4.0 * x * x) / (Dual(L * L + 4 * w * w) + 8.0 * w * x);
            }};
}

Profile bakerProfile(double length, double t, double lambda) {
    const double h = length / 2, a = 1.0 / (1.0 + lambda), b = lambda / (1.0 + lambda);
    return {-h, h, [h, t, a, b](Dual x) {
                const Dual u = x / Dual(h);
                // (L/2)^2 y(u)^2, the powers taken of (1 + u) and (1 - u) apart so that each pole's
                // slope is that of its own factor (infinite, zero or finite, but never 0 * inf).
                return Dual(h * h * t * t) * pow(Dual(1.0) + u, 2.0 * a) * pow(Dual(1.0) - u, 2.0 * b);
            }};
}

double hugelschafferD4(double length, double breadth, double shift) {
    const double L = length, B = breadth, w = shift;
    return std::sqrt(3.0) * B * L / (2.0 * std::sqrt(L * L + 2 * w * L + 4 * w * w));
}

namespace {

// K of eq. 5, and the bracket 1 - K (1 - sqrt(...)) for a dual x.
struct UniversalEgg {
    double L, B, w, K;

    UniversalEgg(double length, double breadth, double shift, double d4) : L(length), B(breadth), w(shift) {
        const double a = std::sqrt(5.5 * L * L + 11 * L * w + 4 * w * w);
        const double c = std::sqrt(L * L + 2 * w * L + 4 * w * w);
        K = a * (std::sqrt(3.0) * B * L - 2 * d4 * c) / (std::sqrt(3.0) * B * L * (a - 2 * c));
    }
    Dual factor(Dual x) const {
        const Dual numerator = L * (Dual(L * L + 4 * w * w) + 8.0 * w * x);
        const Dual denominator = 2.0 * (L - 2 * w) * x * x + (L * L + 8 * L * w - 4 * w * w) * x +
                                 Dual(2 * L * w * w + L * L * w + L * L * L);
        return Dual(1.0) - K * (Dual(1.0) - sqrt(numerator / denominator));
    }
};

}  // namespace

Profile universalEggProfile(double length, double breadth, double shift, double d4) {
    const Profile hugelschaffer = hugelschafferProfile(length, breadth, shift);
    const UniversalEgg egg(length, breadth, shift, d4);
    return {hugelschaffer.xMin, hugelschaffer.xMax, [h = hugelschaffer.radiusSquared, egg](Dual x) {
                const Dual f = egg.factor(x);
                return h(x) * f * f;
            }};
}

double universalEggFactor(double length, double breadth, double shift, double d4, double x) {
    return UniversalEgg(length, breadth, shift, d4).factor(Dual(x)).v;
}

std::optional<EggProblem> eggProblem(double length, double breadth, double shift, std::optional<double> d4) {
    auto text = [](double v) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%g", v);
        return std::string(buffer);
    };
    if (!std::isfinite(length) || length <= 0)
        return EggProblem{"length", fill(tr("the length L must be a finite number > 0, got %s"), {text(length)})};
    if (!std::isfinite(breadth) || breadth <= 0)
        return EggProblem{"breadth", fill(tr("the breadth B must be a finite number > 0, got %s"), {text(breadth)})};
    if (!std::isfinite(shift) || shift < 0 || shift >= length / 2)
        return EggProblem{"shift", fill(tr("the shift w must be in [0, L/2) = [0, %s), got %s (at w >= L/2 the denominator of Hugelschaffer's "
                                               "r(x) vanishes inside the egg)"),
                                            {text(length / 2), text(shift)})};
    if (d4 && (!std::isfinite(*d4) || *d4 <= 0))
        return EggProblem{"d4", fill(tr("the diameter D at L/4 must be a finite number > 0, got %s"), {text(*d4)})};
    const Profile p = d4 ? universalEggProfile(length, breadth, shift, *d4) : hugelschafferProfile(length, breadth, shift);
    // Sample the inside densely: the profile must stay finite and off the axis between the poles.
    constexpr int SAMPLES = 4096;
    for (int i = 1; i < SAMPLES; ++i) {
        const double x = p.xMin + (p.xMax - p.xMin) * i / SAMPLES;
        const Dual r2 = p.radiusSquared(Dual(x, 1.0));
        if (d4 && universalEggFactor(length, breadth, shift, *d4, x) <= 0)
            return EggProblem{"d4", fill(tr("with D = %s the profile crosses the axis at x = %s (a D nearer Hugelschaffer's %s keeps it off)"),
                                             {text(*d4), text(x), text(hugelschafferD4(length, breadth, shift))})};
        if (!std::isfinite(r2.v) || !std::isfinite(r2.d) || r2.v <= 0)
            return EggProblem{d4 ? "d4" : "shift", fill(tr("the profile goes imaginary or infinite at x = %s"), {text(x)})};
    }
    return std::nullopt;
}

}  // namespace lightlab::core
