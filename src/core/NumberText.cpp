#include "core/NumberText.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <locale.h>

namespace lightlab::core {
namespace {

// strtod and snprintf in the "C" locale for as long as it lives, whatever the process's: lightlab
// never calls setlocale, but a program it is linked into may (after setlocale(LC_ALL,
// "pl_PL.UTF-8") strtod reads "0.5" as 0 and snprintf writes "0,5").
class CNumbers {
public:
    CNumbers() : mPrevious(uselocale(c())) {}
    ~CNumbers() { uselocale(mPrevious); }
    CNumbers(const CNumbers&) = delete;
    CNumbers& operator=(const CNumbers&) = delete;

private:
    static locale_t c() {
        static const locale_t l = newlocale(LC_ALL_MASK, "C", locale_t(0));
        return l;
    }
    locale_t mPrevious;
};

}  // namespace

std::optional<double> decimalNumber(std::string_view t) {
    std::size_t i = 0, digits = 0;
    const auto digit = [&](std::size_t k) { return k < t.size() && t[k] >= '0' && t[k] <= '9'; };
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    while (digit(i)) ++i, ++digits;
    if (i < t.size() && t[i] == '.') {
        ++i;
        while (digit(i)) ++i, ++digits;
    }
    if (digits == 0) return std::nullopt;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
        if (!digit(i)) return std::nullopt;
        while (digit(i)) ++i;
    }
    if (i != t.size()) return std::nullopt;
    const CNumbers numbers;
    const double v = std::strtod(std::string(t).c_str(), nullptr);
    if (!std::isfinite(v)) return std::nullopt;
    return v;
}

std::string shortestNumber(double value, bool isDouble) {
    // What std::to_chars(value) writes (the browser's C++ library has no floating-point to_chars):
    // the fewest significant digits that read back as the same number (the nearest such where
    // several do), then fixed or scientific notation, whichever is shorter (fixed where they tie;
    // a whole number in fixed notation with its exact digits, "94443503616", not "94443500000").
    if (!isDouble) value = double(float(value));
    const CNumbers numbers;
    if (!std::isfinite(value)) return std::isnan(value) ? "nan" : value < 0 ? "-inf" : "inf";
    if (value == 0.0) return std::signbit(value) ? "-0" : "0";
    const bool negative = value < 0;
    const double magnitude = std::fabs(value);
    const auto readsBack = [&](const char* text) {
        return isDouble ? std::strtod(text, nullptr) == magnitude : std::strtof(text, nullptr) == float(magnitude);
    };
    char text[64];
    std::uint64_t mantissa = 0;  // the digits, as a whole number of `count` digits
    int count = 0, exponent = 0;  // magnitude ~ mantissa * 10^(exponent - count + 1)
    for (int digits = 1; digits <= (isDouble ? 17 : 9) && count == 0; ++digits) {
        std::snprintf(text, sizeof text, "%.*e", digits - 1, magnitude);
        const int e = std::atoi(std::strchr(text, 'e') + 1);
        std::uint64_t rounded = 0;
        for (const char* c = text; *c != 'e'; ++c)
            if (*c != '.') rounded = rounded * 10 + std::uint64_t(*c - '0');
        // The rounded digits, and the numbers one unit in their last place either side of them
        // (the nearest may not read back where the float's neighbours are unevenly far).
        std::uint64_t top = 1;
        for (int i = 0; i < digits; ++i) top *= 10;
        long double best = 0.0L;
        for (std::uint64_t m : {rounded, rounded - 1, rounded + 1}) {
            int me = e;
            if (m == top) m /= 10, ++me;
            if (m < top / 10) m = top - 1, --me;
            std::snprintf(text, sizeof text, "%llue%d", static_cast<unsigned long long>(m), me - digits + 1);
            if (!readsBack(text)) continue;
            const long double off = std::fabs(std::strtold(text, nullptr) - static_cast<long double>(magnitude));
            if (count == 0 || off < best) mantissa = m, count = digits, exponent = me, best = off;
        }
    }
    std::string digits = std::to_string(mantissa);
    while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
    const int n = int(digits.size());
    std::string scientific = digits.substr(0, 1);
    if (n > 1) scientific.append(".").append(digits, 1);
    const std::string power = std::to_string(std::abs(exponent));
    scientific.append(exponent < 0 ? "e-" : "e+").append(power.size() < 2 ? "0" : "").append(power);
    std::string fixed;
    if (exponent >= n - 1) {
        std::snprintf(text, sizeof text, "%.0f", magnitude);
        fixed = text;
    } else if (exponent >= 0) {
        fixed = digits.substr(0, std::size_t(exponent + 1)) + "." + digits.substr(std::size_t(exponent + 1));
    } else {
        fixed = "0." + std::string(std::size_t(-exponent - 1), '0') + digits;
    }
    return (negative ? "-" : "") + (scientific.size() < fixed.size() ? scientific : fixed);
}

}  // namespace lightlab::core
