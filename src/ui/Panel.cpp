#include "ui/Panel.h"

#include "core/Translate.h"

#include "core/Presentation.h"

#include "core/Input.h"
#include "core/Parameters.h"
#include "io/PatternFile.h"
#include "core/LightSpec.h"
#include "core/SceneBuild.h"
#include "core/Text.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <imgui.h>
#include <sstream>

namespace lightlab::ui {
namespace {

using core::ParameterType;
using core::ParameterValue;

bool isColour(std::string_view name) { return name.ends_with("color") || name == "background"; }

double toNumber(const ParameterValue& v) { return std::holds_alternative<double>(v) ? std::get<double>(v) : 0.0; }
std::vector<double> toNumbers(const ParameterValue& v, std::size_t n) {
    std::vector<double> out = std::holds_alternative<std::vector<double>>(v) ? std::get<std::vector<double>>(v)
                                                                             : std::vector<double>{};
    out.resize(n, 0.0);
    return out;
}
std::string toText(const ParameterValue& v) { return std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : ""; }

// A number widget over [lo, hi]: a slider where the range is one a hand can sweep (logarithmic
// where it spans two decades from above 0), otherwise a drag.
bool numbers(const char* label, double* values, int count, double lo, double hi, bool integer) {
    const ImGuiDataType type = ImGuiDataType_Double;
    const char* format = integer ? "%.0f" : "%.4g";
    if (hi - lo <= 2000.0) {
        const ImGuiSliderFlags flags =
            (lo > 0.0 && hi / lo >= 100.0 ? ImGuiSliderFlags_Logarithmic : 0) | ImGuiSliderFlags_AlwaysClamp;
        return ImGui::SliderScalarN(label, type, values, count, &lo, &hi, format, flags);
    }
    return ImGui::DragScalarN(label, type, values, count, float((hi - lo) / 20000.0), &lo, &hi, format,
                              ImGuiSliderFlags_AlwaysClamp);
}

// The slider's range of a row (or a light's field): its own where it has one, else what it allows.
template <class Row>
std::pair<double, double> sliderRange(const Row& r) {
    return r.sliderLo == 0.0 && r.sliderHi == 0.0 ? std::pair{r.lo, r.hi} : std::pair{r.sliderLo, r.sliderHi};
}

// The widget of a value of this shape; true when the user changed it (value updated).
// A parameter's label in the panel, in the language of the messages ("etap" for stage), with its
// name as ImGui's id (the same widget whatever the language).
std::string shownLabel(std::string_view name) { return core::trc("parameter", name) + "##" + std::string(name); }

bool valueWidget(const char* label, ParameterType type, std::span<const std::string_view> choices, double lo,
                 double hi, bool colour, const std::string& unset, ParameterValue& value) {
    switch (type) {
        case ParameterType::Number:
        case ParameterType::Integer: {
            double v = toNumber(value);
            if (!numbers(label, &v, 1, lo, hi, type == ParameterType::Integer)) return false;
            value = type == ParameterType::Integer ? double(std::lround(v)) : v;
            return true;
        }
        case ParameterType::Flag: {
            bool on = std::holds_alternative<bool>(value) && std::get<bool>(value);
            if (!ImGui::Checkbox(label, &on)) return false;
            value = on;
            return true;
        }
        case ParameterType::Choice:
        case ParameterType::Path: {
            const std::string current = toText(value);
            bool picked = false;
            if (ImGui::BeginCombo(label, current.empty() ? unset.c_str() : current.c_str())) {
                for (std::string_view choice : choices) {
                    const std::string name(choice);
                    if (ImGui::Selectable(name.c_str(), name == current) && name != current) {
                        value = name;
                        picked = true;
                    }
                }
                ImGui::EndCombo();
            }
            return picked;
        }
        case ParameterType::Triple:
        case ParameterType::Pair: {
            const std::size_t n = type == ParameterType::Triple ? 3 : 2;
            std::vector<double> v = toNumbers(value, n);
            if (colour && n == 3) {
                float c[3] = {float(v[0]), float(v[1]), float(v[2])};
                if (!ImGui::ColorEdit3(label, c, ImGuiColorEditFlags_Float)) return false;
                value = std::vector<double>{c[0], c[1], c[2]};
                return true;
            }
            if (!numbers(label, v.data(), int(n), lo, hi, false)) return false;
            value = v;
            return true;
        }
        case ParameterType::List: {
            std::vector<std::string> kept =
                std::holds_alternative<std::vector<std::string>>(value) ? std::get<std::vector<std::string>>(value)
                                                                        : std::vector<std::string>{};
            bool edited = false;
            ImGui::TextUnformatted(label, std::strstr(label, "##"));
            for (std::string_view choice : choices) {
                const std::string name(choice);
                bool on = std::find(kept.begin(), kept.end(), name) != kept.end();
                ImGui::SameLine();
                if (ImGui::Checkbox((name + "##" + label).c_str(), &on)) {
                    edited = true;
                    if (on) kept.push_back(name);
                    else kept.erase(std::remove(kept.begin(), kept.end(), name), kept.end());
                }
            }
            if (!edited) return false;
            std::vector<std::string> ordered;  // in the choices' order, as --terms writes them
            for (std::string_view choice : choices)
                if (std::find(kept.begin(), kept.end(), std::string(choice)) != kept.end()) ordered.emplace_back(choice);
            value = ordered;
            return true;
        }
        case ParameterType::Name: {  // a species or a map's file: typed, taken on Enter (its row's check says if it is one)
            char text[1024] = {};
            const std::string current = toText(value);
            current.copy(text, sizeof text - 1);
            if (!ImGui::InputTextWithHint(label, unset.c_str(), text, sizeof text, ImGuiInputTextFlags_EnterReturnsTrue))
                return false;
            value = std::string(text);
            return !std::get<std::string>(value).empty();
        }
    }
    return false;
}


}  // namespace

void Panel::parameter(core::SceneState& state, std::string_view name, bool& changed) {
    const core::Parameter* p = core::findParameter(name);
    if (!p || p->lightZero) return;
    mShown.emplace_back(name);
    std::optional<ParameterValue> current = p->get(state);
    if (!current && p->effective) current = p->effective(state);
    ParameterValue value;  // (not value_or: GCC 12 at -O1 with the sanitizers warns, falsely, of an uninitialised vector)
    if (current) value = std::move(*current);
    std::vector<std::string> presetNames;
    std::vector<std::string_view> choices(p->choices.begin(), p->choices.end());
    if (p->type == ParameterType::Path) {  // the pattern: the presets (a file stays as loaded)
        presetNames = io::patternPresetNames();
        choices.assign(presetNames.begin(), presetNames.end());
    }
    const std::string label(name);
    if (!p->word.empty()) {
        // The word in place of the value (the background's "transparent"): a box of its own; the
        // value's widget only while it is not ticked.
        bool word = std::holds_alternative<std::string>(value);
        const std::string box = std::string(p->word) + "##" + label;
        if (ImGui::Checkbox(box.c_str(), &word)) {
            const ParameterValue picked = word ? ParameterValue(std::string(p->word)) : ParameterValue(std::vector<double>(3, 0.0));
            changed |= tryEdit(state, label, [&](core::SceneState& next) { p->set(next, picked); });
            return;
        }
        if (word) return;
    }
    if (!valueWidget(shownLabel(name).c_str(), p->type, choices, sliderRange(*p).first, sliderRange(*p).second, isColour(name),
                     core::tr("the stage's").c_str(), value)) {
        if (ImGui::IsItemHovered() && !p->help.empty())
            ImGui::SetTooltip("%s", core::fill(core::tr("--%s: %s"), {name, core::tr(p->help)}).c_str());
        return;
    }
    changed |= tryEdit(state, label, [&](core::SceneState& next) {
        if (p->type == ParameterType::Path) {
            io::Pattern pattern = io::loadPattern(toText(value));  // a preset: embedded, parsed at build
            next.pattern = std::move(pattern.ornament);
            next.patternName = pattern.name;
            next.patternFile.clear();
        } else {
            core::checkParameter(*p, value);
            p->set(next, value);
        }
    });
}

bool Panel::tryEdit(core::SceneState& state, const std::string& what,
                    const std::function<void(core::SceneState&)>& edit) {
    try {
        core::SceneState next = state;
        edit(next);
        if (auto problem = core::sceneProblem(next)) {
            mProblem = problem->parameter.empty() ? problem->message : core::fill(core::tr("%s: %s"), {problem->parameter, problem->message});
            return false;
        }
        state = std::move(next);
        mProblem.clear();
        return true;
    } catch (const std::exception& e) {
        mProblem = what + " " + e.what();
        return false;
    }
}

void Panel::lights(core::SceneState& state, bool& changed) {
    int remove = -1;
    for (std::size_t i = 0; i < state.lights.size(); ++i) {
        core::LightSource& light = state.lights[i];
        ImGui::PushID(int(i));
        const std::string title = core::fill(i == 0 ? core::tr("light %s: %s (the sheet's)") : core::tr("light %s: %s"),
                                             {std::to_string(i), core::trc("light kind", core::lightKindName(light.kind))}) +
                                  "###light";  // one tree node whatever its title says
        if (ImGui::TreeNodeEx(title.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
            for (const core::LightField& f : core::lightFields()) {
                if (!(f.kinds >> int(light.kind) & 1u)) continue;
                if (i == 0)
                    if (const core::Parameter* p = core::lightZeroParameter(f.name, light.kind)) mShown.emplace_back(p->name);
                ParameterValue value = f.get(light);
                const std::string label(f.name);
                if (!valueWidget(shownLabel(f.name).c_str(), f.type, f.choices, sliderRange(f).first, sliderRange(f).second,
                                 f.name == "color", "", value))
                    continue;
                changed |= tryEdit(state, "light " + std::to_string(i) + " " + label, [&](core::SceneState& next) {
                    core::checkLightField(f, value);
                    f.set(next.lights[i], value);
                });
            }
            if (state.lights.size() > 1 && ImGui::SmallButton(core::tr("remove this light").c_str())) remove = int(i);
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    if (remove >= 0) {
        state.lights.erase(state.lights.begin() + remove);
        changed = true;
    }
    if (state.lights.size() < std::size_t(core::MAX_LIGHTS) && ImGui::Button(core::tr("add a light").c_str())) {
        state.lights.push_back(core::SceneState::addedLight());
        changed = true;
    }
}

namespace {
// Text laid out to the panel's width (ImGui's own wrapping breaks after a point: "A = 0." and
// "5" on the next line), between terms and never inside a number, nothing cut at the edge.
void wrappedText(const std::string& text) {
    const auto measure = [](std::string_view s) { return ImGui::CalcTextSize(s.data(), s.data() + s.size()).x; };
    for (const std::string& line : core::wrapText(text, ImGui::GetContentRegionAvail().x, measure))
        ImGui::TextUnformatted(line.c_str());
}
}  // namespace

bool Panel::draw(core::SceneState& state) {
    mShown.clear();
    bool changed = false;
    // At the window's left, its whole height, 26 characters wide or as the user drags its edge
    // (up to 60% of the window): the scene is drawn in the rest.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float wide = ImGui::GetFontSize() * 26;
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(wide, display.y), mResize ? ImGuiCond_Always : ImGuiCond_FirstUseEver);
    mResize = false;
    ImGui::SetNextWindowSizeConstraints(ImVec2(std::min(wide * 0.5f, display.x * 0.6f), display.y),
                                        ImVec2(std::max(wide * 0.5f, display.x * 0.6f), display.y));
    ImGui::Begin("lightlab", nullptr, ImGuiWindowFlags_NoMove);
    mWidth = ImGui::IsWindowCollapsed() ? 0 : int(std::ceil(ImGui::GetWindowWidth()));
    wrappedText(core::equationText(state));
    if (!mProblem.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", mProblem.c_str());
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 8);
    std::vector<bool> grouped(core::parameters().size());
    for (const core::ParameterGroup& g : core::parameterGroups()) {
        const bool open = ImGui::CollapsingHeader((core::tr(g.title) + "##" + g.title).c_str(), ImGuiTreeNodeFlags_DefaultOpen);
        for (std::string_view name : g.names) {
            const core::Parameter* p = core::findParameter(name);
            if (p) grouped[std::size_t(p - core::parameters().data())] = true;
            if (open) parameter(state, name, changed);
        }
    }
    if (!mProbe.empty() && ImGui::CollapsingHeader((core::tr("Probe (Ctrl+click; on the background: none)") + "##probe").c_str(), ImGuiTreeNodeFlags_DefaultOpen))
        wrappedText(mProbe);
    if (ImGui::CollapsingHeader((core::tr("Lights") + "##lights").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::TextUnformatted(core::tr("drawn over the picture (L):").c_str());
        const std::string names[] = {core::trc("light kind", "directional") + "##gizmo", core::trc("light kind", "point") + "##gizmo",
                                     core::trc("light kind", "spot") + "##gizmo"};
        for (unsigned kind = 0; kind < 3; ++kind) {
            bool on = lightGizmos >> kind & 1u;
            ImGui::SameLine();
            if (ImGui::Checkbox(names[kind].c_str(), &on)) lightGizmos = on ? lightGizmos | 1u << kind : lightGizmos & ~(1u << kind);
        }
        lights(state, changed);
    }
    bool more = false;
    for (std::size_t i = 0; i < grouped.size(); ++i) more = more || (!grouped[i] && !core::parameters()[i].lightZero);
    if (more && ImGui::CollapsingHeader((core::tr("More") + "##more").c_str(), ImGuiTreeNodeFlags_DefaultOpen))
        for (std::size_t i = 0; i < grouped.size(); ++i)
            if (!grouped[i]) parameter(state, core::parameters()[i].name, changed);
    ImGui::PopItemWidth();
    ImGui::End();
    return changed;
}

void drawKeyHelp() {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.9f);
    ImGui::Begin((core::tr("keys (H hides this)") + "###keys").c_str(), nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
    if (ImGui::BeginTable("keys", 2)) {
        for (const core::KeyHelp& k : core::keyHelp()) {
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(core::tr(k.keys).c_str());
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(core::tr(k.does).c_str());
        }
        ImGui::EndTable();
    }
    ImGui::End();
}


}  // namespace lightlab::ui
