// `lightlab eggs`: the table of measured eggs, searched and sorted, or its figure.
#include "app/CommandSupport.h"
#include "app/Commands.h"
#include "app/EggFigure.h"
#include "app/Headless.h"
#include "core/Species.h"
#include "core/Text.h"
#include "core/Translate.h"
#include "io/Png.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace lightlab::app {
namespace {

// The columns a header takes on a terminal: its UTF-8 characters (a translation's "długość" is 7).
std::size_t columnsOf(const std::string& text) {
    std::size_t n = 0;
    for (const char ch : text) n += (static_cast<unsigned char>(ch) & 0xC0) != 0x80;
    return n;
}

// `text` padded with spaces to `width` columns, on the right (left-aligned) or on the left.
std::string padded(const std::string& text, std::size_t width, bool left) {
    const std::string spaces(width > columnsOf(text) ? width - columnsOf(text) : 0, ' ');
    return left ? text + spaces : spaces + text;
}

}  // namespace

int runEggs(const CommandLine& c) {
    if (!c.eggsPlot.empty()) {
        std::cerr << "lightlab: " << core::tr("drawing 1,400 species and their eggs ...") << std::endl;
        io::writePng(c.eggsPlot, eggMorphospace([](const core::SceneState& s) { return renderHeadless(s); }));
        std::cout << "lightlab: "
                  << core::fill(core::tr("wrote %s (the eggs of 1,400 species by asymmetry and ellipticity)"), {absolute(c.eggsPlot)})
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
        std::cerr << "lightlab: "
                  << core::fill(core::tr("no species of the table matches %s (the nearest names: %s)"),
                                {core::quoted(c.eggsSearch), nearest})
                  << std::endl;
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
    // The table's headers in the reader's language (the CSV's and --sort's column names stay as they are); a
    // column is as wide as its numbers (9 for "%9.1f") or its header, whichever is wider.
    const std::string headers[8] = {core::trc("eggs table", "name"),        core::trc("eggs table", "family"),
                                    core::trc("eggs table", "length mm"),   core::trc("eggs table", "breadth mm"),
                                    core::trc("eggs table", "asymmetry"),   core::trc("eggs table", "ellipticity"),
                                    core::trc("eggs table", "eggs"),        core::trc("eggs table", "volume cm3")};
    std::size_t widths[8] = {0, 0, 9, 10, 9, 11, 5, 10};
    for (std::size_t i = 0; i < 8; ++i) widths[i] = std::max(widths[i], columnsOf(headers[i]));
    for (const core::Species* s : rows) {
        widths[0] = std::max(widths[0], s->key.size());
        widths[1] = std::max(widths[1], s->family.size());
    }
    std::string header;
    for (std::size_t i = 0; i < 8; ++i) header.append(i ? "  " : "").append(padded(headers[i], widths[i], i < 2));
    std::cout << header << "\n";
    const int w[8] = {int(widths[0]), int(widths[1]), int(widths[2]), int(widths[3]),
                      int(widths[4]), int(widths[5]), int(widths[6]), int(widths[7])};
    for (const core::Species* s : rows) {
        std::snprintf(line, sizeof line, "%-*s  %-*s  %*.1f  %*.1f  %*.4f  %*.4f  %*d  %*.2f\n", w[0], s->key.c_str(), w[1],
                      s->family.c_str(), w[2], s->lengthMm(), w[3], s->breadthMm(), w[4], s->asymmetry, w[5], s->ellipticity,
                      w[6], s->eggs, w[7], s->volumeCm3());
        std::cout << line;
    }
    std::cout << core::fill(core::tr("%s of %s species (Stoddard et al. 2017; volume from Baker's profile; lightlab render "
                                     "--egg-species NAME draws one)"),
                            {std::to_string(rows.size()), std::to_string(core::speciesTable().size())})
              << "\n";
    return 0;
}

}  // namespace lightlab::app
