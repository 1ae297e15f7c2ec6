#pragma once
// Two settings of one parameter side by side (--compare NAME=A,B): the picture's left half with
// A, its right half with B, everything else shared.
#include "core/Parameters.h"

#include <string>

namespace lightlab::core {

struct Comparison {
    const Parameter* parameter = nullptr;
    ParameterValue left, right;
    std::string leftText, rightText;  // as given: "vertex", "1,0,0"
    std::string label(bool right) const;  // "shading=vertex"
};

// Reads "NAME=A,B": a parameter of the table (not the pattern, which needs a file) and two of its
// values. Where a value has commas of its own (a triple, a list), the split is the one comma
// that leaves two valid values, or "NAME=A|B". Throws ParameterError with the whole reason.
Comparison parseComparison(const std::string& text);

// The base state with the parameter set to one side's value (the whole state checked as a scene
// is: the egg, the lights); throws ParameterError naming the side where that is no valid scene.
SceneState comparedSide(const SceneState& base, const Comparison& comparison, bool right);

// The widths of the two halves of a picture `width` pixels wide (the left one is width / 2).
inline int leftWidth(int width) { return width / 2; }
inline int rightWidth(int width) { return width - width / 2; }

}  // namespace lightlab::core
