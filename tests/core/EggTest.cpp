// Hugelschaffer's egg and the universal egg through the one generator of solids of revolution.
#include "core/EggPresets.h"
#include "core/Revolution.h"
#include "core/Shapes.h"
#include "support/MeshChecks.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <type_traits>

using namespace lightlab::core;
using namespace lightlab::test;

namespace {

constexpr double L = 2.6, B = 1.9, W = 0.15;

double radius(const Profile& p, double x) { return std::sqrt(std::max(0.0, p.radiusSquared(Dual(x)).v)); }

// Hugelschaffer's r(x) written out again, independently of the dual-number code.
double hugelschafferR(double x, double l, double b, double w) {
    return b / 2 * std::sqrt((l * l - 4 * x * x) / (l * l + 8 * w * x + 4 * w * w));
}

Mesh makeEgg(const Profile& p, int stacks, int slices, NormalMode normals = NormalMode::Smooth) {
    RevolutionOptions o;
    o.stacks = stacks;
    o.slices = slices;
    o.normals = normals;
    o.spacing = Spacing::Cosine;
    return makeRevolution(p, o);
}

// The outward unit normal from a central finite difference of r(x) (not the dual numbers).
glm::dvec3 numericNormal(const Profile& p, glm::dvec3 at) {
    const double h = 1e-6, r = std::hypot(at.y, at.z);
    const double slope = (radius(p, at.x + h) - radius(p, at.x - h)) / (2 * h);
    return glm::normalize(glm::dvec3(-slope, at.y / r, at.z / r));
}

}  // namespace

TEST(Hugelschaffer, VerticesLieOnTheProfile) {
    const Profile p = hugelschafferProfile(L, B, W);
    // Compared as r^2: at the poles the slope of r is infinite, so the float rounding of x alone
    // moves r by far more than the surface moves.
    for (const Vertex& v : makeEgg(p, 64, 48).vertices) {
        const double r = std::hypot(v.position.y, v.position.z), want = hugelschafferR(v.position.x, L, B, W);
        ASSERT_NEAR(r * r, want * want, 2e-6) << v.position.x;
    }
}

TEST(Hugelschaffer, WidestPointIsAtMinusW) {
    const Profile p = hugelschafferProfile(L, B, W);
    EXPECT_NEAR(radius(p, -W), B / 2, 1e-12);
    for (int i = 1; i < 1000; ++i) {
        const double x = -L / 2 + L * i / 1000;
        ASSERT_LE(radius(p, x), B / 2 + 1e-12) << x;
    }
    EXPECT_GT(radius(p, -L / 4), radius(p, L / 4));  // blunter at -L/2
}

TEST(Hugelschaffer, ZeroShiftIsTheEllipse) {
    const Profile h = hugelschafferProfile(L, B, 0.0), e = ellipsoidProfile(L / 2, B / 2);
    for (int i = 0; i <= 100; ++i) {
        const double x = -L / 2 + L * i / 100;
        ASSERT_NEAR(h.radiusSquared(Dual(x, 1)).v, e.radiusSquared(Dual(x, 1)).v, 1e-12);
        ASSERT_NEAR(h.radiusSquared(Dual(x, 1)).d, e.radiusSquared(Dual(x, 1)).d, 1e-12);
    }
}

TEST(UniversalEgg, PassesThroughItsDefiningDiameters) {
    for (double d : {1.2, 1.4, 1.6}) {
        const Profile p = universalEggProfile(L, B, W, d);
        EXPECT_NEAR(radius(p, -W), B / 2, 1e-12) << d;      // r(-w) = B/2
        EXPECT_NEAR(radius(p, L / 4), d / 2, 1e-12) << d;   // r(L/4) = D/2
        EXPECT_NEAR(radius(p, -L / 2), 0.0, 1e-9);
        EXPECT_NEAR(radius(p, L / 2), 0.0, 1e-9);
    }
}

TEST(UniversalEgg, ReducesToHugelschafferAtItsD) {
    const double dH = hugelschafferD4(L, B, W);
    EXPECT_NEAR(dH, std::sqrt(3.0) * B * L / (2 * std::sqrt(L * L + 2 * W * L + 4 * W * W)), 1e-15);
    EXPECT_NEAR(2 * hugelschafferR(L / 4, L, B, W), dH, 1e-12);
    const Profile u = universalEggProfile(L, B, W, dH), h = hugelschafferProfile(L, B, W);
    for (int i = 0; i <= 200; ++i) {
        const double x = -L / 2 + L * i / 200;
        ASSERT_NEAR(u.radiusSquared(Dual(x, 1)).v, h.radiusSquared(Dual(x, 1)).v, 1e-12) << x;
        ASSERT_NEAR(u.radiusSquared(Dual(x, 1)).d, h.radiusSquared(Dual(x, 1)).d, 1e-10) << x;
    }
}

class EggShapes : public ::testing::TestWithParam<std::pair<const char*, Profile>> {};

TEST_P(EggShapes, MeshIsClosedOutwardWithUnitNormals) {
    for (NormalMode normals : {NormalMode::Smooth, NormalMode::Flat}) {
        const Mesh m = makeEgg(GetParam().second, 40, 36, normals);
        EXPECT_EQ(m.vertices.size(), revolutionVertexCount(40, 36, normals));
        EXPECT_EQ(m.triangleCount(), revolutionTriangleCount(40, 36));
        EXPECT_TRUE(allFiniteAndUnitNormals(m));
        EXPECT_TRUE(outwardCounterClockwise(m));  // also: no degenerate triangle, at the poles either
        EXPECT_TRUE(closedSurface(m));
    }
}

TEST_P(EggShapes, SmoothNormalsAreTheAnalyticNormal) {
    const Profile& p = GetParam().second;
    const Mesh m = makeEgg(p, 60, 40);
    for (const Vertex& v : m.vertices) {
        const glm::dvec3 pos = v.position;
        if (std::hypot(pos.y, pos.z) < 1e-3) {  // the poles: along the axis, outward
            ASSERT_NEAR(std::abs(v.normal.x), 1.0f, 1e-6f);
            ASSERT_EQ(v.normal.x > 0, pos.x > 0);
            continue;
        }
        ASSERT_NEAR(glm::dot(numericNormal(p, pos), glm::dvec3(v.normal)), 1.0, 1e-6) << pos.x;
    }
}

TEST_P(EggShapes, SeamHasNoCrackAndNoNormalStep) {
    const Mesh m = makeEgg(GetParam().second, 30, 24);
    for (int i = 0; i <= 30; ++i) {
        EXPECT_EQ(m.vertices[std::size_t(i) * 25].position, m.vertices[std::size_t(i) * 25 + 24].position);
        EXPECT_EQ(m.vertices[std::size_t(i) * 25].normal, m.vertices[std::size_t(i) * 25 + 24].normal);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, EggShapes,
    ::testing::Values(std::make_pair("hugelschaffer", hugelschafferProfile(L, B, W)),
                      std::make_pair("hugelschaffer_w0", hugelschafferProfile(L, B, 0.0)),
                      std::make_pair("universal", universalEggProfile(L, B, W, 1.35)),
                      std::make_pair("guillemot", universalEggProfile(L, 0.5 * L, 0.1 * L, 0.3 * L))),
    [](const auto& info) { return std::string(info.param.first); });

TEST(Egg, IndicesAre32Bit) {
    static_assert(std::is_same_v<decltype(Mesh::indices)::value_type, std::uint32_t>);
    const Mesh m = makeEgg(universalEggProfile(L, B, W, 1.4), 300, 300);
    EXPECT_GT(m.vertices.size(), 65536u);
    std::uint32_t highest = 0;
    for (std::uint32_t i : m.indices) highest = std::max(highest, i);
    EXPECT_EQ(highest, m.vertices.size() - 1);
}

TEST(EggProblem, AcceptsGoodEggsAndEveryPreset) {
    EXPECT_FALSE(eggProblem(L, B, W, std::nullopt));
    EXPECT_FALSE(eggProblem(L, B, W, 1.4));
    for (const EggPreset& p : eggPresets()) {
        if (!p.species.empty()) continue;  // measured: Baker's profile (SpeciesTest)
        EXPECT_FALSE(eggProblem(p.length, p.breadth, p.shift, p.d4)) << p.name;
        const EggParams e = scaledEgg(p, 2.6);
        EXPECT_FALSE(eggProblem(e.length, e.breadth, e.shift, e.d4)) << p.name;
        EXPECT_NEAR(e.breadth / e.length, p.breadth / p.length, 1e-12);
    }
}

TEST(EggProblem, NamesWhatIsWrong) {
    EXPECT_EQ(eggProblem(L, B, L / 2, std::nullopt)->parameter, "shift");  // w >= L/2
    EXPECT_EQ(eggProblem(L, B, -0.1, std::nullopt)->parameter, "shift");
    EXPECT_EQ(eggProblem(0, B, 0, std::nullopt)->parameter, "length");
    EXPECT_EQ(eggProblem(std::nan(""), B, 0, std::nullopt)->parameter, "length");
    EXPECT_EQ(eggProblem(L, -1, 0, std::nullopt)->parameter, "breadth");
    EXPECT_EQ(eggProblem(L, B, W, 0.0)->parameter, "d4");
    EXPECT_EQ(eggProblem(L, B, W, INFINITY)->parameter, "d4");
    const auto crossing = eggProblem(L, B, W, 0.1);  // so small a D pulls the profile through the axis
    ASSERT_TRUE(crossing);
    EXPECT_EQ(crossing->parameter, "d4");
    EXPECT_NE(crossing->message.find("crosses the axis"), std::string::npos) << crossing->message;
    EXPECT_LE(universalEggFactor(L, B, W, 0.1, 1.0), 0.0);
}
