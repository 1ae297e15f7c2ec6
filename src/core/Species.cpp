#include "core/Species.h"

#include "core/NumberText.h"

#include "core/Csv.h"
#include "core/EmbeddedData.h"
#include "core/Text.h"
#include "core/Translate.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace lightlab::core {
namespace {

// Lower case, runs of spaces as one, no spaces at either end.
std::string folded(std::string_view text) {
    std::string out;
    for (char c : text) {
        if (std::isspace(static_cast<unsigned char>(c))) {
            if (!out.empty() && out.back() != ' ') out += ' ';
        } else {
            out += char(std::tolower(static_cast<unsigned char>(c)));
        }
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

std::vector<Species> parseTable() {
    const char* csv = embeddedData("egg-shape-by-species.csv");
    if (!csv) throw std::logic_error("the species table is not embedded");
    std::vector<Species> rows;
    for (const std::vector<std::string_view>& fields : csvRows(csv)) {
        const std::vector<std::string> f(fields.begin(), fields.end());
        if (f.size() != 9) throw std::logic_error("the species table's row " + std::to_string(rows.size() + 1) + " has not 9 fields");
        Species s;
        s.order = f[0], s.family = f[1], s.museumName = f[2], s.name = f[3];
        // Read with a decimal point whatever the locale (core::decimalNumber), as every number is.
        const auto number = [&](std::size_t i) {
            const auto v = decimalNumber(f[i]);
            if (!v) throw std::logic_error("the species table's row " + std::to_string(rows.size() + 1) + " has no number in field " + std::to_string(i + 1));
            return *v;
        };
        s.asymmetry = number(4);
        s.ellipticity = number(5);
        s.lengthCm = number(6);
        s.images = std::atoi(f[7].c_str());
        s.eggs = std::atoi(f[8].c_str());
        rows.push_back(std::move(s));
    }
    // The key: the paper's name where it finds this row (see `answering`), else the museum's.
    std::unordered_map<std::string, int> papers;
    std::unordered_set<std::string> museums;
    for (Species& s : rows) {
        s.foldedName = folded(s.name);
        s.foldedMuseumName = folded(s.museumName);
        ++papers[s.foldedName];
        museums.insert(s.foldedMuseumName);
    }
    for (Species& s : rows) {
        const bool museum = museums.count(s.foldedName) > 0;
        const bool finds = museum ? s.foldedMuseumName == s.foldedName : papers[s.foldedName] == 1;
        s.key = s.name != "NA" && finds ? s.name : s.museumName;
    }
    return rows;
}

// The rows a name finds: the one whose museum's name it is (those are unique), else those whose
// paper's name it is.
std::vector<const Species*> answering(std::string_view name) {
    if (name.size() > MAX_SPECIES_NAME) return {};
    const std::string wanted = folded(name);
    for (const Species& s : speciesTable())
        if (s.foldedMuseumName == wanted) return {&s};
    std::vector<const Species*> out;
    for (const Species& s : speciesTable())
        if (s.foldedName == wanted) out.push_back(&s);
    return out;
}

}  // namespace

std::span<const Species> speciesTable() {
    static const std::vector<Species> table = parseTable();
    return table;
}

const Species* findSpecies(std::string_view name) {
    const auto rows = answering(name);
    return rows.size() == 1 ? rows.front() : nullptr;
}

std::string speciesProblem(std::string_view name) {
    const auto rows = answering(name);
    if (rows.size() > 1) {
        std::string list;
        for (const Species* s : rows) list.append(list.empty() ? "" : ", ").append(quoted(s->museumName));
        return fill(tr("names %s species of the table (the paper's name of each): write the museum's name of one, %s"),
                    {std::to_string(rows.size()), list});
    }
    std::string list;
    for (const std::string& key : nearestSpecies(name)) list.append(list.empty() ? "" : ", ").append(quoted(key));
    return fill(tr("is no species of the table (lightlab eggs --search WORD lists them); the nearest: %s"), {list});
}

std::vector<std::string> nearestSpecies(std::string_view name, std::size_t count) {
    const std::string wanted = folded(name.substr(0, MAX_SPECIES_NAME));  // the distances' cost bounded
    std::vector<std::pair<std::size_t, const Species*>> near;
    for (const Species& s : speciesTable())
        near.emplace_back(std::min(editDistance(wanted, folded(s.key)), editDistance(wanted, s.foldedMuseumName)), &s);
    count = std::min(count, near.size());
    std::partial_sort(near.begin(), near.begin() + std::ptrdiff_t(count), near.end(),
                      [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::string> keys;
    for (std::size_t i = 0; i < count; ++i) keys.push_back(near[i].second->key);
    return keys;
}

double bakerY(double t, double lambda, double u) {
    const double a = 1.0 / (1.0 + lambda), b = lambda / (1.0 + lambda);
    return t * std::pow(1.0 + u, a) * std::pow(1.0 - u, b);
}

double bakerWidestU(double lambda) { return (1.0 - lambda) / (1.0 + lambda); }

double bakerMaxY(double t, double lambda) {
    const double a = 1.0 / (1.0 + lambda), b = lambda / (1.0 + lambda);
    return t * std::pow(2.0 * a, a) * std::pow(2.0 * b, b);
}

double bakerVolume(double length, double t, double lambda) {
    const double a = 1.0 / (1.0 + lambda), b = lambda / (1.0 + lambda), h = length / 2.0;
    return std::numbers::pi * h * h * h * t * t * (8.0 / 6.0) * std::tgamma(2.0 * a + 1.0) * std::tgamma(2.0 * b + 1.0);
}

double Species::breadthMm() const { return lengthMm() * bakerMaxY(t(), lambda()); }
double Species::volumeCm3() const { return bakerVolume(lengthCm, t(), lambda()); }

}  // namespace lightlab::core
