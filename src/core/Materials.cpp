#include "core/Materials.h"

#include "core/Csv.h"
#include "core/EmbeddedData.h"
#include "core/NumberText.h"

#include <optional>
#include <stdexcept>
#include <utility>
#include <string>
#include <vector>

namespace lightlab::core {
namespace {

// A number of the table (written with a decimal point: read without the locale).
float field(std::string_view text) {
    const std::optional<double> value = decimalNumber(text);
    if (!value) throw std::logic_error("the materials table has '" + std::string(text) + "' for a number");
    return float(*value);
}

std::vector<NamedMaterial> parseTable() {
    const char* csv = embeddedData("teapots-materials.csv");
    if (!csv) throw std::logic_error("the materials table is not embedded");
    std::vector<NamedMaterial> rows;
    for (const std::vector<std::string_view>& f : csvRows(csv)) {
        if (f.size() != 13) throw std::logic_error("the materials table's row " + std::to_string(rows.size() + 1) + " has not 13 fields");
        const std::size_t index = rows.size();
        if (index >= MATERIAL_NAMES.size() || f[0] != MATERIAL_NAMES[index])
            throw std::logic_error("the materials table's row " + std::to_string(index + 1) + " is not MATERIAL_NAMES'");
        NamedMaterial m;
        m.name = MATERIAL_NAMES[index];
        for (std::string_view kind : {"gem", "metal", "plastic", "rubber"})
            if (f[1] == kind) m.kind = kind;
        m.ambient = {field(f[2]), field(f[3]), field(f[4])};
        m.diffuse = {field(f[5]), field(f[6]), field(f[7])};
        m.specular = {field(f[8]), field(f[9]), field(f[10])};
        m.shininessFraction = field(f[11]);
        m.shininess = field(f[12]);
        rows.push_back(m);
    }
    if (rows.size() != MATERIAL_NAMES.size()) throw std::logic_error("the materials table has not 24 rows");
    return rows;
}

}  // namespace

std::span<const NamedMaterial> namedMaterials() {
    static const std::vector<NamedMaterial> table = parseTable();
    return table;
}

const NamedMaterial& namedMaterial(int index) { return namedMaterials()[std::size_t(index)]; }

}  // namespace lightlab::core
