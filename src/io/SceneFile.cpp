#include "io/SceneFile.h"

#include "core/Texture.h"

#include "core/Text.h"
#include "core/Translate.h"
#include "core/ValueCheck.h"
#include "io/AtomicFile.h"
#include "io/Toml.h"
#include "core/LightSpec.h"
#include "core/NumberText.h"
#include "core/SceneBuild.h"

#include <algorithm>
#include <sstream>

namespace lightlab::io {
namespace {

using core::ParameterType;
using core::ParameterValue;
using core::fill;
using core::tr;
using core::values::got;

class Reader : TomlReader<SceneError> {
public:
    Reader(std::string source, std::filesystem::path folder) : TomlReader(std::move(source)), mFolder(std::move(folder)) {}

    core::SceneInput scene(std::string_view text) {
        const toml::table root = parse(text);
        core::SceneInput input;
        std::vector<std::string_view> known;
        for (const core::Parameter& p : core::parameters()) known.push_back(p.name);
        known.emplace_back("light");
        known.emplace_back("compare");
        for (const auto& [key, node] : root) {
            const std::string name(key.str());
            if (name == "light") {
                input.lights = lights(node);
                input.lightsOrigin = core::escaped(source(), 200);
                continue;
            }
            if (name == "compare") {  // --compare's value, checked by the command line
                const auto* text = node.as_string();
                if (!text)
                    fail(key.source(),
                         fill(tr("'compare' must be a string \"NAME=A,B\" (shading=vertex,fragment), got %s"), {describe(node)}));
                input.compare = text->get();
                input.compareOrigin = place(key.source()) + ": compare";
                continue;
            }
            const core::Parameter* p = core::findParameter(name);
            if (!p)
                fail(key.source(), fill(tr("unknown key %s%s, expected a parameter of lightlab's options (lightlab render "
                                           "--help) or [[light]] tables"),
                                        {core::quoted(name), suggestion(name, known)}));
            ParameterValue value = read(*p, node);
            const std::string written = p->type == ParameterType::Path ? "" : describe(node);
            input.add({p, std::move(value), place(key.source()) + ": " + name, written});
        }
        return input;
    }

private:

    // A TOML value in the shape a parameter's type takes, or nothing.
    std::optional<ParameterValue> shaped(ParameterType type, const toml::node& node) const {
        switch (type) {
            case ParameterType::Flag:
                if (node.is_boolean()) return node.value_or(false);
                return std::nullopt;
            case ParameterType::Number:
                if (node.is_number()) return *node.value<double>();
                return std::nullopt;
            case ParameterType::Integer:  // 50, not 50.0 (as the command line)
                if (node.is_integer()) return *node.value<double>();
                return std::nullopt;
            case ParameterType::Choice:
            case ParameterType::Path:
            case ParameterType::Name:
                if (const auto* s = node.as_string()) return s->get();
                return std::nullopt;
            case ParameterType::Triple:
            case ParameterType::Pair: {
                const auto* array = node.as_array();
                if (!array) return std::nullopt;
                std::vector<double> v;
                for (const toml::node& item : *array) {
                    if (!item.is_number()) return std::nullopt;
                    v.push_back(*item.value<double>());
                }
                return v;
            }
            case ParameterType::List: {
                // ["ambient", "specular"], or one string as on the command line ("ambient,specular"),
                // which read() parses as the command line does
                std::vector<std::string> names;
                if (const auto* s = node.as_string()) return s->get();
                const auto* array = node.as_array();
                if (!array) return std::nullopt;
                for (const toml::node& item : *array) {
                    if (!item.is_string()) return std::nullopt;
                    names.push_back(*item.value<std::string>());
                }
                return names;
            }
        }
        return std::nullopt;
    }

    ParameterValue read(const core::Parameter& p, const toml::node& node) const {
        std::string must(" ");  // appended piece by piece: GCC 12's -Wrestrict misfires on " " + std::string
        must.append(core::allowedText(p, true)).append(got(describe(node)));
        auto value = shaped(p.type, node);
        if (const auto* word = node.as_string(); word && !p.word.empty() && word->get() == p.word) value = word->get();
        if (!value) fail(node.source(), std::string(p.name) + must);
        try {
            if (const auto* text = std::get_if<std::string>(&*value); text && p.type == ParameterType::List)
                *value = core::parseParameter(p, *text);
            else
                core::checkParameter(p, *value);
        } catch (const core::ParameterError& e) {
            fail(node.source(), std::string(p.name) + must + e.hint);
        }
        if (p.file) {
            // A map's image is found beside the scene file; a built-in image is a name.
            std::string& path = std::get<std::string>(*value);
            if (core::isTextureFile(path) && std::filesystem::path(path).is_relative() &&
                !mFolder.empty() && mFolder != ".")
                path = (mFolder / path).string();
        }
        if (p.type == ParameterType::Path) {
            // A pattern file is found beside the scene file; a preset is a name.
            std::string& path = std::get<std::string>(*value);
            if (core::endsWithIgnoringCase(path, ".toml") && std::filesystem::path(path).is_relative())
                // Not lexically_normal: "link/.." is the kernel's to resolve, through the link.
                if (!mFolder.empty() && mFolder != ".") path = (mFolder / path).string();
        }
        return *value;
    }

    std::vector<core::LightSource> lights(const toml::node& node) const {
        if (node.is_table())
            fail(node.source(), tr("'[light]' is a single table: write [[light]], with two brackets, for each light"));
        const toml::array* array = node.as_array();
        if (!array || array->empty() || !array->is_array_of_tables())
            fail(node.source(),
                 fill(tr("'light' must be [[light]] tables, 1 to %s of them"), {std::to_string(core::MAX_LIGHTS)}));
        std::vector<core::LightSource> out;
        for (const toml::node& item : *array) {
            if (out.size() == std::size_t(core::MAX_LIGHTS))
                fail(item.source(),
                     fill(tr("too many lights: a scene has at most %s (GL_MAX_LIGHTS of the fixed-function model)"),
                          {std::to_string(core::MAX_LIGHTS)}));
            out.push_back(light(*item.as_table(), int(out.size())));
        }
        return out;
    }

    core::LightSource light(const toml::table& t, int index) const {
        const std::string where = fill(tr("light %s"), {std::to_string(index)});
        std::vector<std::string_view> known;
        std::string names;
        for (const core::LightField& f : core::lightFields()) {
            known.push_back(f.name);
            names.append(names.empty() ? "" : ", ").append(f.name);
        }
        for (const auto& [key, value] : t)
            if (!core::findLightField(key.str()))
                fail(key.source(), fill(tr("%s: unknown key %s%s, expected %s"),
                                        {where, core::quoted(key.str()), suggestion(key.str(), known), names}));
        // core::buildLight's rules; here only where each problem is in the file, and TOML's words.
        try {
            return core::buildLight([&](const core::LightField& f) -> std::optional<ParameterValue> {
                const toml::node* node = t.get(f.name);
                if (!node) return std::nullopt;
                return shaped(f.type, *node).value_or(std::string());  // a wrong shape fails the field's check
            }, index);
        } catch (const core::LightError& e) {
            using P = core::LightError::Problem;
            if (e.problem == P::Light) fail(t.source(), where + ": " + e.what());
            const core::LightField& f = *e.field;
            const std::string here = f.name == "type" ? where : where + " (" + std::string(core::lightKindName(e.kind)) + ")";
            const toml::node* node = t.get(f.name);
            if (e.problem != P::Value) fail(node ? node->source() : t.source(), here + ": " + e.what());
            const auto value = shaped(f.type, *node);
            if (f.name == "angles" && value && value->index() == 3 && std::get<std::vector<double>>(*value).size() == 2) {
                const auto& a = std::get<std::vector<double>>(*value);
                if (a[0] > a[1] && a[0] >= 0 && a[1] < 90)
                    fail(node->source(), fill(tr("%s: 'angles': inner must be <= outer, got %s"), {here, describe(*node)}));
            }
            fail(node->source(), fill("%s: '%s' %s", {here, f.name, core::allowedText(f, true)}) + got(describe(*node)));
        }
    }

    std::filesystem::path mFolder;
};

// A TOML basic string.
std::string tomlString(const std::string& text) {
    std::string out = "\"";
    for (const unsigned char c : text) {
        if (c == '"' || c == '\\') out.append(1, '\\').append(1, char(c));
        else if (c < 0x20 || c == 0x7f) {
            char escape[8];
            std::snprintf(escape, sizeof escape, "\\u%04X", unsigned(c));
            out += escape;
        } else out += char(c);
    }
    return out + "\"";
}

std::string tomlValue(const ParameterValue& value, bool isDouble) {
    if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
    if (const auto* d = std::get_if<double>(&value)) return core::shortestNumber(*d, isDouble);
    if (const auto* s = std::get_if<std::string>(&value)) return tomlString(*s);
    std::string out = "[";
    if (const auto* v = std::get_if<std::vector<double>>(&value))
        for (double x : *v) out.append(out.size() > 1 ? ", " : "").append(core::shortestNumber(x, isDouble));
    if (const auto* v = std::get_if<std::vector<std::string>>(&value))
        for (const std::string& x : *v) out.append(out.size() > 1 ? ", " : "").append(tomlString(x));
    return out + "]";
}

}  // namespace

SceneError::SceneError(const std::string& message) : std::runtime_error(core::oneLine(message)) {}

core::SceneInput parseScene(std::string_view text, const std::string& source, const std::filesystem::path& folder) {
    return Reader(source, folder).scene(text);
}

core::SceneInput loadScene(const std::string& path) {
    if (!core::endsWithIgnoringCase(path, ".toml"))
        throw SceneError(fill(tr("--scene must name a .toml file, got %s"), {core::quoted(path)}));
    std::string text;
    try {
        text = readSmallFile(path, MAX_SCENE_BYTES, tr("a scene file"));
    } catch (const FileError& e) {
        throw SceneError(fill(tr("--scene %s"), {e.what()}));
    }
    return parseScene(text, path, folderOf(path));
}

std::string writeScene(const core::SceneState& s, const std::filesystem::path& folder, const core::Comparison* comparison) {
    std::string out = "# A lightlab scene: lightlab render --scene THIS.toml draws it (docs/files.md, \"Scene files\").\n";
    for (auto [parameter, value] : core::writtenParameters(s)) {  // light 0's fields: in the [[light]] tables
        const core::Parameter& p = *parameter;
        if (p.type == ParameterType::Path && !s.patternFile.empty()) {
            std::error_code error;
            const auto file = std::filesystem::absolute(s.patternFile, error);
            const auto relative = std::filesystem::relative(file, std::filesystem::absolute(folder, error), error);
            value = relative.empty() || error ? file.string() : relative.string();
        }
        if (const auto* file = std::get_if<std::string>(&value); p.file && file && core::isTextureFile(*file)) {
            std::error_code error;
            const auto absolute = std::filesystem::absolute(*file, error);
            const auto relative = std::filesystem::relative(absolute, std::filesystem::absolute(folder, error), error);
            value = relative.empty() || error ? absolute.string() : relative.string();
        }
        out.append(p.name).append(" = ").append(tomlValue(value, core::isDoubleParameter(p))).append("\n");
    }
    if (comparison)
        out.append("compare = ")
            .append(tomlValue(std::string(comparison->parameter->name) + "=" + comparison->leftText + "|" + comparison->rightText, false))
            .append("\n");
    for (const core::LightSource& light : s.lights) {
        out += "\n[[light]]\n";
        const unsigned bit = 1u << unsigned(light.kind);
        for (const core::LightField& f : core::lightFields())
            if (f.kinds & bit) out.append(f.name).append(" = ").append(tomlValue(f.get(light), false)).append("\n");
    }
    return out;
}

}  // namespace lightlab::io
