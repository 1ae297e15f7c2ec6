// `lightlab eggs`: the table of measured eggs, searched and sorted, or its figure.
#include "app/CommandSupport.h"
#include "app/Commands.h"
#include "app/EggFigure.h"
#include "app/Headless.h"
#include "core/Species.h"
#include "core/Text.h"
#include "io/Png.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace lightlab::app {

int runEggs(const CommandLine& c) {
    if (!c.eggsPlot.empty()) {
        std::cerr << "lightlab: drawing 1,400 species and their eggs ..." << std::endl;
        io::writePng(c.eggsPlot, eggMorphospace([](const core::SceneState& s) { return renderHeadless(s); }));
        std::cout << "lightlab: wrote " << absolute(c.eggsPlot) << " (the eggs of 1,400 species by asymmetry and ellipticity)"
                  << std::endl;
        return 0;
    }
    const auto lower = [](std::string t) {
        for (char& ch : t) ch = char(std::tolower(static_cast<unsigned char>(ch)));
        return t;
    };
    const std::string wanted = lower(c.eggsSearch);
    std::vector<const core::Species*> rows;
    for (const core::Species& s : core::speciesTable())
        if (wanted.empty() || lower(s.name + "|" + s.museumName + "|" + s.family + "|" + s.order).find(wanted) != std::string::npos)
            rows.push_back(&s);
    if (rows.empty()) {
        std::string nearest;
        for (const std::string& key : core::nearestSpecies(c.eggsSearch)) nearest.append(nearest.empty() ? "" : ", ").append(key);
        std::cerr << "lightlab: no species of the table matches " << core::quoted(c.eggsSearch) << " (the nearest names: "
                  << nearest << ")" << std::endl;
        return 1;
    }
    // --sort: the name and family alphabetically, the numbers from the smallest.
    const std::string& by = c.eggsSort;
    const auto value = [&](const core::Species* s) -> double {
        if (by == "length") return s->lengthMm();
        if (by == "breadth") return s->breadthMm();
        if (by == "asymmetry") return s->asymmetry;
        if (by == "ellipticity") return s->ellipticity;
        if (by == "eggs") return s->eggs;
        return s->volumeCm3();
    };
    std::stable_sort(rows.begin(), rows.end(), [&](const core::Species* a, const core::Species* b) {
        if (by == "name") return lower(a->key) < lower(b->key);
        if (by == "family") return std::pair(a->family, lower(a->key)) < std::pair(b->family, lower(b->key));
        return value(a) < value(b);
    });
    char line[512];
    if (c.eggsFormat == "csv") {
        std::cout << "name,museum_name,order,family,length_mm,breadth_mm,asymmetry,ellipticity,eggs,volume_cm3\n";
        for (const core::Species* s : rows) {
            std::snprintf(line, sizeof line, "%s,%s,%s,%s,%.2f,%.2f,%.4f,%.4f,%d,%.3f\n", s->key.c_str(), s->museumName.c_str(),
                          s->order.c_str(), s->family.c_str(), s->lengthMm(), s->breadthMm(), s->asymmetry, s->ellipticity,
                          s->eggs, s->volumeCm3());
            std::cout << line;
        }
        return 0;
    }
    std::size_t nameWidth = 4, familyWidth = 6;
    for (const core::Species* s : rows) {
        nameWidth = std::max(nameWidth, s->key.size());
        familyWidth = std::max(familyWidth, s->family.size());
    }
    const int nw = int(nameWidth), fw = int(familyWidth);
    std::snprintf(line, sizeof line, "%-*s  %-*s  %9s  %10s  %9s  %11s  %5s  %10s\n", nw, "name", fw, "family", "length mm",
                  "breadth mm", "asymmetry", "ellipticity", "eggs", "volume cm3");
    std::cout << line;
    for (const core::Species* s : rows) {
        std::snprintf(line, sizeof line, "%-*s  %-*s  %9.1f  %10.1f  %9.4f  %11.4f  %5d  %10.2f\n", nw, s->key.c_str(), fw,
                      s->family.c_str(), s->lengthMm(), s->breadthMm(), s->asymmetry, s->ellipticity, s->eggs, s->volumeCm3());
        std::cout << line;
    }
    std::cout << rows.size() << " of " << core::speciesTable().size() << " species (Stoddard et al. 2017; volume from "
              << "Baker's profile; lightlab render --egg-species NAME draws one)\n";
    return 0;
}

}  // namespace lightlab::app
