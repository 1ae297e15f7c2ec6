#pragma once
// Numbers as text: what the command line, scene files and the address read (plain decimals) and
// what they write (the shortest text that reads back the same).
#include <optional>
#include <string>
#include <string_view>

namespace lightlab::core {

// Plain decimal numbers: digits, an optional sign, point and exponent; not "0x10", "inf", " 1".
std::optional<double> decimalNumber(std::string_view text);
// The shortest text that reads back as the same float (the same double for `isDouble`).
std::string shortestNumber(double value, bool isDouble = false);

}  // namespace lightlab::core
