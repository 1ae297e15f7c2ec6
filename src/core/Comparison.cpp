#include "core/Comparison.h"

#include "core/Text.h"
#include "core/Translate.h"
#include "core/SceneBuild.h"

#include <vector>

namespace lightlab::core {

std::string Comparison::label(bool right) const {
    return std::string(parameter->name) + "=" + (right ? rightText : leftText);
}

Comparison parseComparison(const std::string& text) {
    const std::size_t equals = text.find('=');
    if (equals == std::string::npos || equals == 0)
        throw ParameterError(tr("must be NAME=A,B: a parameter and two of its values (shading=vertex,fragment)"));
    const std::string name = text.substr(0, equals), values = text.substr(equals + 1);
    Comparison c;
    c.parameter = findParameter(name);
    if (!c.parameter) {
        std::vector<std::string_view> names;
        for (const Parameter& p : parameters()) names.push_back(p.name);
        const std::string best = closest(name, names);
        throw ParameterError(fill(tr("knows no parameter %s%s: NAME is an option without its dashes"),
                                  {quoted(name), best.empty() ? "" : fill(tr(" (did you mean %s?)"), {best})}));
    }
    if (c.parameter->type == ParameterType::Path)
        throw ParameterError(fill(tr("cannot compare %s: compare two pictures of two patterns instead"), {name}));
    // Every split that leaves two valid values; '|' where the writer chose it.
    std::vector<std::size_t> splits;
    if (const std::size_t bar = values.find('|'); bar != std::string::npos) {
        splits.push_back(bar);
    } else {
        for (std::size_t i = values.find(','); i != std::string::npos; i = values.find(',', i + 1)) splits.push_back(i);
    }
    int valid = 0;
    for (std::size_t at : splits) {
        try {
            const std::string a = values.substr(0, at), b = values.substr(at + 1);
            ParameterValue left = parseParameter(*c.parameter, a), right = parseParameter(*c.parameter, b);
            if (valid++ == 0) {
                c.left = std::move(left);
                c.right = std::move(right);
                c.leftText = a;
                c.rightText = b;
            }
        } catch (const ParameterError&) {  // not this split
        }
    }
    if (valid == 0)
        throw ParameterError(
            fill(tr("must be %s=A,B with A and B values of --%s (%s)"), {name, name, allowedText(*c.parameter)}));
    if (valid > 1)
        throw ParameterError(fill(tr("is ambiguous: %s's values have commas of their own; write %s=A|B"), {name, name}));
    return c;
}

SceneState comparedSide(const SceneState& base, const Comparison& c, bool right) {
    SceneState s = base;
    try {
        c.parameter->set(s, right ? c.right : c.left);
    } catch (const ParameterError& e) {
        throw ParameterError(c.label(right) + ": " + e.what());
    }
    if (auto problem = sceneProblem(s)) throw ParameterError(c.label(right) + ": " + problem->message);
    return s;
}

}  // namespace lightlab::core
