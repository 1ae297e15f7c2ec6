#include "io/PatternFile.h"

#include "io/EmbeddedPatterns.h"
#include "io/Toml.h"

#include "core/Lighting.h"
#include "core/Text.h"
#include "core/Translate.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <sstream>
#include <toml++/toml.h>

namespace lightlab::io {
namespace {

using core::MotifKind;
using core::N_;
using core::NC_;
using core::fill;
using core::tr;

// What a key allows, checked in float (the type the shader and the CPU reference use): a number
// that is finite as a double but not as a float, or that a float rounds to 0, is refused.
struct Range {
    double lo, hi;
    bool whole = false;       // a whole number
    bool openBelow = false;   // lo itself is not allowed
    bool nonZero = false;     // 0 is not allowed
    const char* text = "";
};
// Fractions of the egg's length or of a turn (widths, amplitudes), distances on the shell in object
// units (radii, needles), phases in turns, counts around.
const Range UNIT{0, 1, false, false, false, N_("a number in [0, 1]")};
const Range FRACTION{0, 1, false, true, false, N_("a number > 0 and at most 1")};
const Range HEIGHT{-1, 1, false, false, true, N_("a number in [-1, 1] other than 0")};
const Range DISTANCE{0, 100, false, true, false, N_("a number > 0 and at most 100")};
const Range PHASE{-1000, 1000, false, false, false, N_("a number in [-1000, 1000]")};
const Range COUNT{1, 1e6, true, false, false, N_("a whole number in [1, 1000000]")};
const Range POINTS{2, 1000, true, false, false, N_("a whole number in [2, 1000]")};
const Range SEED{0, 16777216, true, false, false, N_("a whole number in [0, 16777216]")};

// Where a key's value goes: slots 0-3 are Motif::params, 4-7 Motif::extra; widths are written as
// full widths in the file and stored as the half widths the motifs test against.
struct Key {
    const char* name;
    int slot;
    const Range* range;
    std::optional<float> byDefault = std::nullopt;
    float scale = 1.0f;
};

struct KindSpec {
    const char* name;
    MotifKind kind;
    std::vector<Key> keys;
    bool fromBeforeTo = false;  // slots 0 and 1 (or 2 and 3 for meridians) are an s range
};

const std::vector<KindSpec>& kinds() {
    static const std::vector<KindSpec> KINDS = {
        {"band", MotifKind::Band, {{"s", 0, &UNIT}, {"width", 1, &FRACTION, {}, 0.5f}}},
        {"meridians", MotifKind::Meridians,
         {{"count", 0, &COUNT}, {"width", 1, &FRACTION, {}, 0.5f}, {"from", 2, &UNIT, 0.0f}, {"to", 3, &UNIT, 1.0f}}},
        {"zigzag", MotifKind::Zigzag,
         {{"s", 0, &UNIT}, {"amplitude", 1, &FRACTION}, {"count", 2, &COUNT}, {"width", 3, &FRACTION, {}, 0.5f}}},
        {"wave", MotifKind::Wave,
         {{"s", 0, &UNIT}, {"amplitude", 1, &FRACTION}, {"count", 2, &COUNT}, {"width", 3, &FRACTION, {}, 0.5f}}},
        {"dots", MotifKind::Dots, {{"s", 0, &UNIT}, {"count", 1, &COUNT}, {"radius", 2, &DISTANCE}, {"phase", 3, &PHASE, 0.0f}}},
        {"wolf-teeth", MotifKind::WolfTeeth,
         {{"s", 0, &UNIT}, {"height", 1, &HEIGHT}, {"count", 2, &COUNT}, {"phase", 3, &PHASE, 0.0f}}},
        {"meander", MotifKind::Meander,
         {{"s", 0, &UNIT}, {"height", 1, &FRACTION}, {"count", 2, &COUNT}, {"width", 3, &DISTANCE, {}, 0.5f}}},
        {"star", MotifKind::Star,
         {{"s", 0, &UNIT}, {"count", 1, &COUNT}, {"radius", 2, &DISTANCE}, {"points", 3, &POINTS},
          {"inner", 4, &UNIT, 0.4f}, {"phase", 5, &PHASE, 0.0f}}},
        {"rosette", MotifKind::Rosette,
         {{"s", 0, &UNIT}, {"count", 1, &COUNT}, {"radius", 2, &DISTANCE}, {"petals", 3, &COUNT},
          {"phase", 4, &PHASE, 0.0f}, {"heart", 5, &UNIT, 0.25f}}},
        {"pine", MotifKind::PineBranch,
         {{"from", 0, &UNIT}, {"to", 1, &UNIT}, {"count", 2, &COUNT}, {"width", 3, &DISTANCE, {}, 0.5f},
          {"phase", 4, &PHASE, 0.0f}, {"needle", 5, &DISTANCE}, {"spacing", 6, &DISTANCE}},
         true},
        {"scatter", MotifKind::Scatter,
         {{"from", 0, &UNIT}, {"to", 1, &UNIT}, {"count", 2, &COUNT}, {"radius", 3, &DISTANCE}, {"seed", 4, &SEED, 0.0f},
          {"rows", 5, &COUNT}},
         true},
    };
    return KINDS;
}

std::string kindList() {
    std::string list;
    for (const KindSpec& k : kinds()) list += (list.empty() ? "" : ", ") + std::string(k.name);
    return list;
}

bool passes(const Range& r, double v) {
    const float f = float(v);
    if (!std::isfinite(v) || !std::isfinite(f)) return false;
    if (f != 0.0f && !std::isnormal(f)) return false;  // a float too small to hold it
    if (r.openBelow ? !(f > r.lo) : !(f >= r.lo)) return false;
    if (f > r.hi || (r.nonZero && f == 0.0f)) return false;
    return !r.whole || v == std::floor(v);
}

class Reader : TomlReader<PatternError> {
public:
    explicit Reader(std::string source) : TomlReader(std::move(source)) {}

    // Fails at the first key of the table that is not one of `known`, suggesting the nearest:
    // "WHERE: unknown key 'widht' (did you mean 'width'?), expected EXPECTED" (without "WHERE: "
    // where `where` is empty).
    void onlyKeys(const toml::table& table, const std::vector<std::string_view>& known, const std::string& where,
                  const std::string& expected) const {
        for (const auto& [key, value] : table)
            if (std::find(known.begin(), known.end(), key.str()) == known.end()) {
                const std::string name = core::quoted(key.str()), near = suggestion(key.str(), known);
                fail(key.source(), where.empty()
                                       ? fill(tr("unknown key %s%s, expected %s"), {name, near, expected})
                                       : fill(tr("%s: unknown key %s%s, expected %s"), {where, name, near, expected}));
            }
    }

    glm::vec3 color(const toml::node& node, const std::string& what) const {
        const auto wrong = [&](const std::string& got) {
            fail(node.source(), fill(tr("%s must be \"#rrggbb\" (six hex digits) or [r, g, b] with each in [0, 1], got %s"),
                                     {what, got}));
        };
        if (const auto* text = node.as_string()) {
            const std::string& s = text->get();
            unsigned value = 0;
            if (s.size() == 7 && s[0] == '#' && s.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos &&
                std::sscanf(s.c_str() + 1, "%6x", &value) == 1)
                return glm::vec3(float((value >> 16) & 255), float((value >> 8) & 255), float(value & 255)) / 255.0f;
            wrong(core::quoted(s));
        }
        const auto* array = node.as_array();
        if (!array) wrong(describe(node));
        if (array->size() != 3) wrong(fill(tr("an array of %s values"), {std::to_string(array->size())}));
        glm::vec3 c;
        static const char* const NAMES[] = {NC_("colour component", "red"), NC_("colour component", "green"),
                                            NC_("colour component", "blue")};
        for (std::size_t i = 0; i < 3; ++i) {
            const toml::node& component = (*array)[i];
            const auto v = component.value<double>();
            if (!v || !component.is_number() || !(*v >= 0 && *v <= 1))
                fail(component.source(), fill(tr("%s: component %s (%s) must be a number in [0, 1], got %s"),
                                              {what, std::to_string(i + 1), core::trc("colour component", NAMES[i]),
                                               describe(component)}));
            c[int(i)] = float(*v);
        }
        return c;
    }

    core::Motif motif(const toml::table& t, const std::string& where, const glm::vec3& color) const {
        const toml::node* kindNode = t.get("kind");
        const auto kindName = t["kind"].value<std::string>();
        if (!kindNode) fail(t.source(), fill(tr("%s: 'kind' is missing: it must be one of %s"), {where, kindList()}));
        if (!kindName || !kindNode->is_string())
            fail(kindNode->source(),
                 fill(tr("%s: 'kind' must be one of %s, got %s"), {where, kindList(), describe(*kindNode)}));
        const KindSpec* spec = nullptr;
        std::vector<std::string_view> kindNames;
        for (const KindSpec& k : kinds()) {
            kindNames.push_back(k.name);
            if (*kindName == k.name) spec = &k;
        }
        if (!spec)
            fail(kindNode->source(),
                 fill(tr("%s: 'kind' must be one of %s, got %s"), {where, kindList(), core::quoted(*kindName)}) +
                     suggestion(*kindName, kindNames));
        const std::string here = where + " (" + spec->name + ")";
        std::vector<std::string_view> keyNames{"kind"};
        std::string allowed = "kind";
        for (const Key& k : spec->keys) keyNames.push_back(k.name), allowed += std::string(", ") + k.name;
        onlyKeys(t, keyNames, here, allowed);
        core::Motif m;
        m.kind = spec->kind;
        m.color = color;
        float slots[8] = {};
        for (const Key& k : spec->keys) {
            const toml::node* node = t.get(k.name);
            double v = 0;
            if (!node) {
                if (!k.byDefault)
                    fail(t.source(), fill(tr("%s: '%s' is missing: it must be %s"), {here, k.name, tr(k.range->text)}));
                v = *k.byDefault;
            } else {
                const auto number = node->value<double>();
                if (!number || !node->is_number() || !passes(*k.range, *number))
                    fail(node->source(),
                         fill(tr("%s: '%s' must be %s, got %s"), {here, k.name, tr(k.range->text), describe(*node)}));
                v = *number;
            }
            slots[k.slot] = float(v) * k.scale;
        }
        const int from = spec->kind == MotifKind::Meridians ? 2 : 0;
        if ((spec->fromBeforeTo || spec->kind == MotifKind::Meridians) && !(slots[from] < slots[from + 1]))
            fail(t.source(), fill(tr("%s: 'from' must be less than 'to'"), {here}));
        m.params = {slots[0], slots[1], slots[2], slots[3]};
        m.extra = {slots[4], slots[5], slots[6], slots[7]};
        return m;
    }

    Pattern pattern(std::string_view text) {
        const toml::table root = parse(text);
        onlyKeys(root, {"name", "description", "background", "layer"}, "",
                 tr("name, description, background and [[layer]] tables"));
        Pattern p;
        for (const char* key : {"name", "description"})
            if (const toml::node* node = root.get(key); node && !node->is_string())
                fail(node->source(), fill(tr("'%s' must be a string, got %s"), {key, describe(*node)}));
        p.name = root["name"].value_or(std::string());
        p.description = root["description"].value_or(std::string());
        const toml::node* background = root.get("background");
        if (!background) fail(root.source(), tr("'background' is missing: the last dye's colour, \"#rrggbb\" or [r, g, b]"));
        p.ornament.background = color(*background, "'background'");
        const toml::node* layerNode = root.get("layer");
        if (layerNode && layerNode->is_table())
            fail(layerNode->source(), tr("'[layer]' is a single table: write [[layer]], with two brackets, for each layer"));
        const toml::array* layers = root["layer"].as_array();
        if (!layers || layers->empty()) fail(root.source(), tr("no [[layer]] tables: a pattern needs at least one layer"));
        int layerNumber = 0;
        for (const toml::node& node : *layers) {
            const std::string where = fill(tr("layer %s"), {std::to_string(++layerNumber)});
            const toml::table* layer = node.as_table();
            if (!layer) fail(node.source(), fill(tr("%s must be a table"), {where}));
            onlyKeys(*layer, {"color", "motifs"}, where, "color, motifs");
            const toml::node* c = layer->get("color");
            if (!c) fail(layer->source(), fill(tr("%s: 'color' is missing"), {where}));
            const glm::vec3 layerColor = color(*c, where + ": 'color'");
            mLayerColors.push_back(layerColor);
            const toml::array* motifs = (*layer)["motifs"].as_array();
            if (!motifs || motifs->empty())
                fail(layer->source(), fill(tr("%s: 'motifs' must be a non-empty array of tables"), {where}));
            int motifNumber = 0;
            for (const toml::node& motifNode : *motifs) {
                const std::string motifWhere = fill(tr("%s, motif %s"), {where, std::to_string(++motifNumber)});
                const toml::table* t = motifNode.as_table();
                if (!t) fail(motifNode.source(), fill(tr("%s must be an inline table { kind = ..., ... }"), {motifWhere}));
                if (p.ornament.layers.size() == std::size_t(core::MAX_MOTIFS))
                    fail(motifNode.source(),
                         fill(tr("too many motifs: at most %s in all"), {std::to_string(core::MAX_MOTIFS)}));
                p.ornament.layers.push_back(motif(*t, motifWhere, layerColor));
            }
        }
        return p;
    }

private:
    std::vector<glm::vec3> mLayerColors;  // each [[layer]]'s, as pattern() reads them

public:
    const std::vector<glm::vec3>& layerColors() const { return mLayerColors; }
};

constexpr std::string_view SUFFIX = ".toml";

// `layers`: each [[layer]]'s colour, in the file's order (numbered as the file numbers them).
void noteDyeOrder(Pattern& p, std::vector<glm::vec3> dyes) {
    dyes.push_back(p.ornament.background);
    for (std::size_t i = 1; i < dyes.size(); ++i)
        if (core::luminance(dyes[i]) > core::luminance(dyes[i - 1]) + 0.02f)
            p.notes.push_back(
                i + 1 == dyes.size()
                    ? fill(tr("the background is lighter than layer %s: in wax resist each dye is darker than the one "
                              "before (lightest first)"),
                           {std::to_string(i)})
                    : fill(tr("layer %s is lighter than layer %s: in wax resist each dye is darker than the one before "
                              "(lightest first)"),
                           {std::to_string(i + 1), std::to_string(i)}));
}

}  // namespace

std::string_view motifKindName(core::MotifKind kind) {
    for (const KindSpec& k : kinds())
        if (k.kind == kind) return k.name;
    return "motif";
}

PatternError::PatternError(const std::string& message) : std::runtime_error(core::oneLine(message)) {}

Pattern parsePattern(std::string_view text, const std::string& source) {
    Reader reader(source);
    Pattern p = reader.pattern(text);
    noteDyeOrder(p, reader.layerColors());
    return p;
}

std::vector<std::string> patternPresetNames() {
    std::vector<std::string> names{"classic"};  // the default first, then the others as embedded
    for (std::string_view file : embeddedPatternNames())
        if (file.ends_with(SUFFIX) && file != "classic.toml") names.emplace_back(file.substr(0, file.size() - SUFFIX.size()));
    return names;
}

Pattern loadPattern(const std::string& presetOrFile) {
    if (const char* text = embeddedPattern(presetOrFile + std::string(SUFFIX))) {
        Pattern p = parsePattern(text, "patterns/" + presetOrFile + std::string(SUFFIX));
        p.name = presetOrFile;
        return p;
    }
    std::string presets;
    std::vector<std::string> names = patternPresetNames();
    for (const std::string& n : names) presets += (presets.empty() ? "" : ", ") + n;
    if (!core::endsWithIgnoringCase(presetOrFile, SUFFIX)) {
        const std::vector<std::string_view> known(names.begin(), names.end());
        throw PatternError(
            fill(tr("must be a preset (%s) or a .toml file, got %s"), {presets, core::quoted(presetOrFile)}) +
            suggestion(presetOrFile, known));
    }
    std::string text;
    try {
        text = readSmallFile(presetOrFile, MAX_PATTERN_BYTES, tr("a pattern file"));
    } catch (const FileError& e) {
        throw PatternError(e.what());
    }
    Pattern p = parsePattern(text, presetOrFile);
    if (p.name.empty()) p.name = std::filesystem::path(presetOrFile).stem().string();
    return p;
}

void nextPatternPreset(core::SceneState& state) {
    const std::vector<std::string> names = patternPresetNames();
    const auto at = std::find(names.begin(), names.end(), state.patternName);
    const std::string& next = at == names.end() || at + 1 == names.end() ? names.front() : *(at + 1);
    Pattern pattern = loadPattern(next);  // embedded presets: parsed and tested at build
    state.pattern = std::move(pattern.ornament);
    state.patternName = pattern.name;
    state.patternFile.clear();
    if (!state.ornament()) state.object = core::ObjectKind::Pisanka;
    state.objectColor.reset();
}

}  // namespace lightlab::io
