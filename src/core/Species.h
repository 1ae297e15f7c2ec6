#pragma once
// The measured eggs of 1,400 bird species: the per-species table of Stoddard et al. (2017,
// Science 356:1249; data/stoddard2017/SOURCE.md), embedded in the program, and Baker's egg model
// that turns a species' asymmetry and ellipticity into a profile (core/Shapes.h, bakerProfile).
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::core {

struct Species {
    std::string order, family;
    std::string museumName;  // MVZDatabase: the museum's name (unique in the table), sometimes a synonym
    std::string name;        // Species: the paper's name ("NA" for four extinct birds)
    double asymmetry = 0.0, ellipticity = 0.0;
    double lengthCm = 0.0;   // the average egg's length
    int images = 0, eggs = 0;
    // The name that finds this row alone: the paper's where no other row answers to it, else the
    // museum's ("Junco hyemalis1" is three rows' paper name).
    std::string key;
    std::string foldedName, foldedMuseumName;  // lower case, single spaces: what lookups compare
    // The profile's numbers (SOURCE.md): T = 1 / (1 + ellipticity), lambda = 1 + asymmetry.
    double t() const { return 1.0 / (1.0 + ellipticity); }
    double lambda() const { return 1.0 + asymmetry; }
    double lengthMm() const { return 10.0 * lengthCm; }
    double breadthMm() const;   // the largest diameter of the average egg
    double volumeCm3() const;   // the closed form of SOURCE.md at the average length
};

// Every row of the table, in its order (parsed once from the embedded CSV).
std::span<const Species> speciesTable();

// A species by the paper's or the museum's name, letters compared without case and runs of
// spaces as one ("gallus  GALLUS"). Nothing where none or several rows answer; `speciesProblem`
// says which, with the nearest names.
const Species* findSpecies(std::string_view name);
// The longest name a species is looked up by (the table's longest is 45 characters): a longer
// one is refused before any search, and the nearest names are sought for its first characters.
constexpr std::size_t MAX_SPECIES_NAME = 100;
std::string speciesProblem(std::string_view name);
// The keys of the `count` species whose names are nearest to `name` (edit distance, no case).
std::vector<std::string> nearestSpecies(std::string_view name, std::size_t count = 3);

// Baker's egg (SOURCE.md) of length 2, u in [-1, 1], the blunt end at u = -1:
// y(u) = T (1 + u)^(1 / (1 + lambda)) (1 - u)^(lambda / (1 + lambda)).
double bakerY(double t, double lambda, double u);
// Where y is largest, u* = (1 - lambda) / (1 + lambda), and y there: T (2a)^a (2b)^b.
double bakerWidestU(double lambda);
double bakerMaxY(double t, double lambda);
// The solid's volume for length L: pi (L/2)^3 T^2 (8/6) Gamma(2a + 1) Gamma(2b + 1).
double bakerVolume(double length, double t, double lambda);

}  // namespace lightlab::core
