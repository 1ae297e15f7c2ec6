#include "app/Given.h"

#include "app/CommandTable.h"
#include "core/Parameters.h"
#include "core/Text.h"
#include "core/Translate.h"

#include <algorithm>

namespace lightlab::app {
namespace {

template <class Map>
const typename Map::mapped_type* at(const Map& map, const std::string& name) {
    const auto it = map.find(name);
    return it == map.end() ? nullptr : &it->second;
}

void notesOf(const GivenOptions& o, std::vector<std::string>& notes) {
    for (const auto& [name, v] : o.values)
        if (v.count > 1)
            notes.push_back(core::fill(core::tr("%s is given %s times: the last, %s, counts"),
                                       {name, std::to_string(v.count), core::quoted(v.last)}));
    for (const auto& [name, f] : o.flags)
        if (f.count > 1)
            notes.push_back(core::fill(core::tr("%s is given %s times: the last, %s, counts"),
                                       {name, std::to_string(f.count), f.last ? "true" : "false"}));
}

}  // namespace

std::vector<std::string> GivenOptions::names() const {
    std::vector<std::string> out;
    if (!lights.empty()) out.emplace_back("--light");
    for (const auto& [name, on] : commandFlags) out.push_back(name);
    for (const auto& [name, v] : values) out.push_back(name);
    for (const auto& [name, f] : flags) out.push_back(name);
    return out;
}

std::optional<std::string> Given::operator[](const std::string& name) const {
    if (const auto* v = at(mCommand.values, name)) return v->last;
    if (const auto* v = mTop ? at(mTop->values, name) : nullptr) return v->last;
    return std::nullopt;
}

std::optional<bool> Given::flag(const std::string& name) const {
    if (const auto* f = at(mCommand.flags, name)) return f->last;
    if (const auto* f = mTop ? at(mTop->flags, name) : nullptr) return f->last;
    return std::nullopt;
}

const std::vector<std::string>& Given::lights() const {
    return !mCommand.lights.empty() || !mTop ? mCommand.lights : mTop->lights;
}

bool Given::commandFlag(const std::string& name) const {
    const auto* command = at(mCommand.commandFlags, name);
    const auto* top = mTop ? at(mTop->commandFlags, name) : nullptr;
    return (command && *command) || (top && *top);
}

std::size_t Given::count(const std::string& name) const {
    std::size_t n = 0;
    if (const auto* v = at(mCommand.values, name)) n += v->count;
    if (const auto* v = mTop ? at(mTop->values, name) : nullptr) n += v->count;
    return n;
}

std::vector<std::string> Given::repeated() const {
    std::vector<std::string> notes;
    notesOf(mCommand, notes);
    if (mTop) notesOf(*mTop, notes);
    return notes;
}

bool Given::has(const std::string& name) const {
    if (name == "--light") return !lights().empty();
    // A command's flag (an option of the table without a value: --real-size, --gizmos, --json).
    const bool flagOfACommand = std::any_of(commandOptions().begin(), commandOptions().end(),
                                            [&](const OptionSpec& spec) { return spec.name == name && spec.value.empty(); });
    if (flagOfACommand) return commandFlag(name);
    const core::Parameter* p = name.starts_with("--") ? core::findParameter(name.substr(2)) : nullptr;
    return p && p->type == core::ParameterType::Flag ? flag(name).value_or(false) : bool((*this)[name]);
}

}  // namespace lightlab::app
