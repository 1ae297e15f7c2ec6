// The measured eggs (Stoddard et al. 2017, data/stoddard2017): the embedded table, names, and
// Baker's profile of every one of the 1,400 species against SOURCE.md's formula, through the one
// generator of solids of revolution.
#include "core/EggPresets.h"
#include "core/Parameters.h"
#include "core/Revolution.h"
#include "core/SceneState.h"
#include "core/Shapes.h"
#include "core/Species.h"
#include "support/MeshChecks.h"
#include "core/SceneBuild.h"

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <numbers>
#include <set>

using namespace lightlab::core;
using namespace lightlab::test;

namespace {

constexpr double L = 2.6;

Mesh bakerMesh(const Species& s, int stacks, int slices) {
    RevolutionOptions o;
    o.stacks = stacks;
    o.slices = slices;
    o.normals = NormalMode::Smooth;
    o.spacing = Spacing::Cosine;
    return makeRevolution(bakerProfile(L, s.t(), s.lambda()), o);
}

// SOURCE.md's radius written out again, independently of the dual-number profile: (L/2) y(u).
double sourceRadius(const Species& s, double x) {
    const double u = 2.0 * x / L, lambda = 1.0 + s.asymmetry, t = 1.0 / (1.0 + s.ellipticity);
    return L / 2 * t * std::pow(1.0 + u, 1.0 / (1.0 + lambda)) * std::pow(1.0 - u, lambda / (1.0 + lambda));
}

// SOURCE.md's volume, with L = 2.6.
double sourceVolume(const Species& s) {
    const double lambda = 1.0 + s.asymmetry, t = 1.0 / (1.0 + s.ellipticity);
    const double a = 1.0 / (1.0 + lambda), b = lambda / (1.0 + lambda);
    return std::numbers::pi * std::pow(L / 2, 3) * t * t * 8.0 / 6.0 * std::tgamma(2 * a + 1) * std::tgamma(2 * b + 1);
}

// A closed mesh's volume: signed tetrahedra from the origin.
double meshVolume(const Mesh& m) {
    double v = 0.0;
    for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
        const glm::dvec3 a = m.vertices[m.indices[i]].position, b = m.vertices[m.indices[i + 1]].position,
                         c = m.vertices[m.indices[i + 2]].position;
        v += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return v;
}

}  // namespace

TEST(Species, TheTableIsEmbeddedWhole) {
    const auto table = speciesTable();
    ASSERT_EQ(table.size(), 1400u);
    std::set<std::string> museum, keys;
    for (const Species& s : table) {
        museum.insert(s.museumName);
        keys.insert(s.key);
        EXPECT_GT(s.lengthCm, 0.0) << s.museumName;
        EXPECT_GT(s.eggs, 0) << s.museumName;
        EXPECT_GT(s.ellipticity, 0.0) << s.museumName;
        EXPECT_GE(s.asymmetry, 0.0) << s.museumName;
    }
    EXPECT_EQ(museum.size(), 1400u);  // the museum's names are unique, and so are the keys
    EXPECT_EQ(keys.size(), 1400u);
    for (const Species& s : table) EXPECT_EQ(findSpecies(s.key), &s) << s.key;  // each key finds its own row
    const Species& first = table.front();  // the first row, as the CSV has it
    EXPECT_EQ(first.order, "ACCIPITRIFORMES");
    EXPECT_EQ(first.name, "Accipiter badius");
    EXPECT_DOUBLE_EQ(first.asymmetry, 0.1378);
    EXPECT_DOUBLE_EQ(first.ellipticity, 0.3435);
    EXPECT_DOUBLE_EQ(first.lengthCm, 3.8642);
    EXPECT_EQ(first.images, 1);
    EXPECT_EQ(first.eggs, 2);
}

TEST(Species, NamesResolveByEitherNameWithoutCase) {
    const Species* uria = findSpecies("Uria aalge");
    ASSERT_TRUE(uria);
    EXPECT_EQ(findSpecies("uria AALGE"), uria);
    EXPECT_EQ(findSpecies("  Uria   aalge "), uria);
    EXPECT_DOUBLE_EQ(uria->lengthCm, 8.1741);
    ASSERT_TRUE(findSpecies("gallus gallus"));
    EXPECT_EQ(findSpecies("gallus gallus")->family, "Phasianidae");
    // The museum's synonym and the paper's name find the same row.
    const Species* synonym = findSpecies("Cecropis abyssinica");
    ASSERT_TRUE(synonym);
    EXPECT_EQ(synonym->name, "Hirundo abyssinica");
    EXPECT_EQ(findSpecies("hirundo abyssinica"), synonym);
    // The four extinct birds have no paper's name: their museum's name is the key.
    ASSERT_TRUE(findSpecies("Ectopistes migratorius"));
    EXPECT_EQ(findSpecies("Ectopistes migratorius")->key, "Ectopistes migratorius");
}

TEST(Species, UnknownAndAmbiguousNamesSaySoWithSuggestions) {
    EXPECT_FALSE(findSpecies("Uria alge"));
    const std::string unknown = speciesProblem("Uria alge");
    EXPECT_NE(unknown.find("is no species of the table"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("'Uria aalge'"), std::string::npos) << unknown;
    EXPECT_EQ(nearestSpecies("Uria alge").front(), "Uria aalge");
    // Three rows share the paper's name "Junco hyemalis1": each is found by its museum's name.
    EXPECT_FALSE(findSpecies("Junco hyemalis1"));
    const std::string ambiguous = speciesProblem("junco hyemalis1");
    EXPECT_NE(ambiguous.find("names 3 species"), std::string::npos) << ambiguous;
    for (const char* museum : {"Junco caniceps", "Junco hyemalis", "Junco oreganus"}) {
        EXPECT_NE(ambiguous.find(museum), std::string::npos) << ambiguous;
        ASSERT_TRUE(findSpecies(museum)) << museum;
        EXPECT_EQ(findSpecies(museum)->museumName, museum);
    }
    EXPECT_FALSE(findSpecies("NA"));
    EXPECT_NE(speciesProblem("NA").find("names 4 species"), std::string::npos);
}

TEST(Species, EveryProfileIsSourcesFormula) {
    for (const Species& s : speciesTable()) {
        const Profile p = bakerProfile(L, s.t(), s.lambda());
        ASSERT_DOUBLE_EQ(p.xMin, -L / 2);
        ASSERT_DOUBLE_EQ(p.xMax, L / 2);
        double widest = 0.0, widestX = 0.0;
        for (int i = 0; i <= 100; ++i) {  // the radius at 101 points, the poles included
            const double x = -L / 2 + L * i / 100.0;
            const double r = std::sqrt(std::max(0.0, p.radiusSquared(Dual(x)).v));
            ASSERT_NEAR(r, sourceRadius(s, x), 1e-12) << s.key << " at x = " << x;
        }
        for (int i = 0; i <= 20000; ++i) {  // the widest point, on a fine grid
            const double x = -L / 2 + L * i / 20000.0, r = sourceRadius(s, x);
            if (r > widest) widest = r, widestX = x;
        }
        ASSERT_NEAR(widestX, L / 2 * bakerWidestU(s.lambda()), L / 20000.0) << s.key;  // towards the blunt end, at -w
        ASSERT_LT(widestX, 0.0) << s.key;
        ASSERT_GE(L / 2 * bakerMaxY(s.t(), s.lambda()), widest) << s.key;  // no sample is wider
        ASSERT_NEAR(widest, L / 2 * bakerMaxY(s.t(), s.lambda()), 1e-7) << s.key;
        ASSERT_NEAR(sourceRadius(s, L / 2 * bakerWidestU(s.lambda())), L / 2 * bakerMaxY(s.t(), s.lambda()), 1e-12) << s.key;
        ASSERT_NEAR(s.breadthMm(), s.lengthMm() * bakerMaxY(s.t(), s.lambda()), 1e-9);
        ASSERT_NEAR(bakerVolume(L, s.t(), s.lambda()), sourceVolume(s), 1e-12 * sourceVolume(s)) << s.key;
    }
}

TEST(Species, EveryMeshIsClosedOutwardFiniteAndHasItsVolume) {
    std::size_t checked = 0;
    double worst = 0.0;
    for (const Species& s : speciesTable()) {
        // The 256 x 256 mesh's volume against the closed form.
        const Mesh fine = bakerMesh(s, 256, 256);
        const double relative = std::abs(meshVolume(fine) / sourceVolume(s) - 1.0);
        worst = std::max(worst, relative);
        ASSERT_LT(relative, 0.005) << s.key;
        // No NaN, unit normals, no degenerate or inward triangle at the egg's own tessellation;
        // closed and a sphere (V - E + F = 2) on a coarser one (the same generator).
        const Mesh egg = bakerMesh(s, 96, 96);
        ASSERT_TRUE(allFiniteAndUnitNormals(egg)) << s.key;
        ASSERT_TRUE(outwardCounterClockwise(egg)) << s.key;
        ASSERT_TRUE(closedSurface(bakerMesh(s, 24, 16))) << s.key;
        // The poles: the normal along the axis, outward (the blunt pole's slope is unbounded).
        ASSERT_EQ(egg.vertices.front().normal, glm::vec3(-1, 0, 0)) << s.key;
        ASSERT_EQ(egg.vertices.back().normal, glm::vec3(1, 0, 0)) << s.key;
        ++checked;
    }
    EXPECT_EQ(checked, 1400u);
    EXPECT_LT(worst, 0.005);
    std::printf("the worst 256 x 256 mesh volume of the 1,400: %.4f%% below the closed form\n", 100.0 * worst);
}

TEST(Species, TheParameterMakesTheSpeciesEggAtTheEggsLength) {
    SceneInput input;
    input.add({findParameter("egg-length"), 3.0, "--egg-length", "'3'"});
    input.add({findParameter("egg-species"), std::string("uria aalge"), "--egg-species", ""});
    input.add({findParameter("object"), std::string("pisanka"), "--object", ""});
    const SceneState s = buildScene(input, [](const std::string&, const std::string&) -> PatternChoice {
        throw ParameterError("no patterns here");
    });
    EXPECT_EQ(s.egg.species, "Uria aalge");
    EXPECT_DOUBLE_EQ(s.egg.length, 3.0);
    const Species& uria = *findSpecies("Uria aalge");
    EXPECT_NEAR(s.egg.breadth, 3.0 * bakerMaxY(uria.t(), uria.lambda()), 1e-12);
    const Profile p = objectProfile(meshParams(s));
    EXPECT_NEAR(std::sqrt(p.radiusSquared(Dual(0.3)).v), 1.5 * bakerY(uria.t(), uria.lambda(), 0.2), 1e-12);
    // An unknown name: the table's suggestions, after the option.
    SceneInput bad;
    bad.add({findParameter("egg-species"), std::string("Uria alge"), "--egg-species", ""});
    try {
        buildScene(bad, {});
        FAIL() << "an unknown species was taken";
    } catch (const ParameterError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("--egg-species 'Uria alge' is no species of the table", 0), 0u) << e.what();
    }
}

TEST(Species, MeasuredPresetsAreTheirSpecies) {
    int measured = 0;
    for (const EggPreset& p : eggPresets()) {
        if (p.species.empty()) continue;
        ++measured;
        const Species* s = findSpecies(p.species);
        ASSERT_TRUE(s) << p.name;
        const EggParams e = scaledEgg(p, L);
        EXPECT_EQ(e.species, s->key) << p.name;
        EXPECT_NEAR(e.breadth, L * bakerMaxY(s->t(), s->lambda()), 1e-12) << p.name;
    }
    EXPECT_GE(measured, 6);
    EXPECT_EQ(findEggPreset("hen")->species, "Gallus gallus");
    EXPECT_EQ(findEggPreset("guillemot")->species, "Uria aalge");
    EXPECT_EQ(findEggPreset("ostrich")->species, "Struthio camelus");
}
