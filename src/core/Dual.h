#pragma once
// Forward-mode dual numbers: a + b eps with eps^2 = 0. Evaluating f(Dual{x, 1}) gives f(x) and
// f'(x) from one formula, so a profile written once has an exact (not finite-difference) slope.
#include <cmath>

namespace lightlab::core {

struct Dual {
    double v = 0.0;  // value
    double d = 0.0;  // derivative

    constexpr Dual() = default;
    constexpr Dual(double value, double derivative = 0.0) : v(value), d(derivative) {}
};

constexpr Dual operator+(Dual a, Dual b) { return {a.v + b.v, a.d + b.d}; }
constexpr Dual operator-(Dual a, Dual b) { return {a.v - b.v, a.d - b.d}; }
constexpr Dual operator-(Dual a) { return {-a.v, -a.d}; }
constexpr Dual operator*(Dual a, Dual b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
constexpr Dual operator/(Dual a, Dual b) { return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)}; }
// a^p for a >= 0: at a = 0 with p < 1 the slope is infinite (+inf for a rising a), never NaN.
inline Dual pow(Dual a, double p) {
    const double v = std::pow(a.v, p);
    if (a.d == 0.0) return {v, 0.0};
    return {v, p * std::pow(a.v, p - 1.0) * a.d};
}
inline Dual sqrt(Dual a) {
    const double s = std::sqrt(a.v);
    return {s, a.d / (2.0 * s)};
}

}  // namespace lightlab::core
