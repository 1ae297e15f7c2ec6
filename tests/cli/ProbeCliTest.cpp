// `lightlab probe` on LIGHTING.md's model: every term of every light it prints is checked against
// the formula, recomputed here from the other numbers it prints (three decimals for vectors, six
// significant digits for scalars), on scenes simple enough to check by hand.
#include "support/BinaryTest.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>
#include <string>
#include <vector>

namespace {

class ProbeCli : public lightlab::test::BinaryTest {
protected:
    // Runs probe and keeps its output; the run must succeed and write nothing.
    bool probe(std::vector<std::string> args) {
        args.insert(args.begin(), "probe");
        const auto r = lightlab(args);
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(filesLeft(), 0u);
        mOut = r.out;
        return r.status == 0;
    }
    // The rest of the first line that starts with `label` (after the indentation), or "".
    std::string after(const std::string& label) const {
        std::size_t at = 0;
        while (at < mOut.size()) {
            const std::size_t end = mOut.find('\n', at);
            const std::string line = mOut.substr(at, end == std::string::npos ? std::string::npos : end - at);
            const std::size_t text = line.find_first_not_of(' ');
            if (text != std::string::npos && line.compare(text, label.size(), label) == 0)
                return line.substr(text + label.size());
            if (end == std::string::npos) break;
            at = end + 1;
        }
        ADD_FAILURE() << "no line '" << label << "' in\n" << mOut;
        return "";
    }
    bool has(const std::string& text) const { return mOut.find(text) != std::string::npos; }
    std::string mOut;
};

struct Vec {
    double x = NAN, y = NAN, z = NAN;
};
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec operator*(double k, Vec a) { return {k * a.x, k * a.y, k * a.z}; }
Vec normalize(Vec a) { return (1.0 / std::sqrt(dot(a, a))) * a; }

// The last "(x, y, z)" in a piece of text.
Vec lastTriple(const std::string& text) {
    Vec v;
    const std::size_t open = text.rfind('(');
    if (open == std::string::npos || std::sscanf(text.c_str() + open, "(%lf, %lf, %lf)", &v.x, &v.y, &v.z) != 3)
        ADD_FAILURE() << "no (x, y, z) in '" << text << "'";
    return v;
}
// The first "(x, y, z)" after `from` in a piece of text.
Vec tripleAfter(const std::string& text, const std::string& from) {
    Vec v;
    const std::size_t at = text.find(from);
    const std::size_t open = at == std::string::npos ? at : text.find('(', at + from.size());
    if (open == std::string::npos || std::sscanf(text.c_str() + open, "(%lf, %lf, %lf)", &v.x, &v.y, &v.z) != 3)
        ADD_FAILURE() << "no (x, y, z) after '" << from << "' in '" << text << "'";
    return v;
}
// The number after the last "= " in a piece of text.
double lastNumber(const std::string& text) {
    double v = NAN;
    const std::size_t at = text.rfind("= ");
    if (std::sscanf(text.c_str() + (at == std::string::npos ? 0 : at + 2), "%lf", &v) != 1)
        ADD_FAILURE() << "no number in '" << text << "'";
    return v;
}
double firstNumber(const std::string& text) {
    double v = NAN;
    if (std::sscanf(text.c_str(), "%lf", &v) != 1) ADD_FAILURE() << "no number in '" << text << "'";
    return v;
}

#define EXPECT_VEC_NEAR(a, b, tolerance)          \
    do {                                          \
        const Vec a_ = (a), b_ = (b);             \
        EXPECT_NEAR(a_.x, b_.x, tolerance) << #a; \
        EXPECT_NEAR(a_.y, b_.y, tolerance) << #a; \
        EXPECT_NEAR(a_.z, b_.z, tolerance) << #a; \
    } while (false)

// A channel in [0, 1] as 8 bits, as core::toUnorm8 rounds.
double unorm8(double c) { return std::round(std::clamp(c, 0.0, 1.0) * 255.0); }

}  // namespace

// The README's example prints exactly the lines it shows: the sheet's stages keep eq. 3's lines.
TEST_F(ProbeCli, TheSheetsStagesKeepTheReadmesLines) {
    ASSERT_TRUE(probe({"--rotate-y", "30", "--at", "400,250"}));
    EXPECT_EQ(mOut,
              "lightlab probe: pixel (400, 250) of 800 x 600, stage diffuse, cube\n"
              "  surface point     object (0.136, 1.000, 0.488), world (0.362, 1.000, 0.354), triangle 4\n"
              "  normal n          object (0.000, 1.000, 0.000) -> world (normal matrix) (0.000, 1.000, 0.000)\n"
              "  C_m (material)    (0.000, 1.000, 0.000)\n"
              "  C_l (light)       (1.000, 1.000, 1.000)\n"
              "  A_l (ambient)     0.5\n"
              "  L (direction)     (0.000, -1.000, 0.000)\n"
              "  dot(n, -L)        1\n"
              "  A_d               max(0, dot(n, -L)) = 1\n"
              "  C_f = C_m * C_l * (A_l + A_d) (eq. 3)\n"
              "      = (0.000, 1.500, 0.000), clamped to [0, 1] (0.000, 1.000, 0.000)\n"
              "  reference, 8-bit  (0, 255, 0)\n"
              "  rendered          (0, 255, 0)  (within 3/255 of the reference)\n");
    EXPECT_FALSE(has("light 0")) << "the sheet's scene has no per-light section";
}

// The specular stage (key 5) at the README's pixel: the top face, n = (0, 1, 0), a directional
// light from behind and above. Phong: r = 2 dot(n, l) n - l, s_0 = max(0, dot(r, v))^32.
TEST_F(ProbeCli, PhongTermsOfTheSpecularStage) {
    ASSERT_TRUE(probe({"--stage", "specular", "--light-dir", "0.45,-0.6,0.45", "--shininess", "32", "--rotate-y", "30", "--at", "400,250", "--no-axes"}));
    const Vec n{0, 1, 0}, cm{0, 1, 0};
    EXPECT_TRUE(has("light 0           directional, C_0 (1.000, 1.000, 1.000), A_0 0.5")) << mOut;
    EXPECT_TRUE(has("k_s (specular)    0.8, alpha (shininess) 32, Phong")) << mOut;
    const Vec p = tripleAfter(after("surface point"), "world");
    const Vec v = lastTriple(after("v  "));
    EXPECT_VEC_NEAR(v, normalize(Vec{5, 5, 5} - p), 2e-3);
    const Vec direction = tripleAfter(after("L_0 (direction)"), "");
    const Vec l = lastTriple(after("l  "));
    EXPECT_VEC_NEAR(l, -1.0 * direction, 1e-3);
    EXPECT_VEC_NEAR(l, normalize(Vec{-0.45, 0.6, -0.45}), 1e-3);  // -L of the stage's light
    const double dotNL = firstNumber(after("dot(n, l)"));
    EXPECT_NEAR(dotNL, dot(n, l), 1e-3);
    const double d = lastNumber(after("d_0"));
    EXPECT_NEAR(d, std::max(0.0, dotNL), 1e-6);
    const Vec r = lastTriple(after("r  "));
    EXPECT_VEC_NEAR(r, 2.0 * dotNL * n - l, 2e-3);
    const std::string sLine = after("s_0");
    double rv = NAN;
    ASSERT_EQ(std::sscanf(sLine.c_str(), " max(0, dot(r, v))^alpha = max(0, %lf)^32", &rv), 1) << sLine;
    EXPECT_NEAR(rv, dot(r, v), 3e-3);
    const double s = lastNumber(sLine);
    EXPECT_NEAR(s, std::pow(rv, 32.0), 1e-5 * s);
    EXPECT_TRUE(has("att_0           1 (directional)")) << mOut;
    EXPECT_TRUE(has("spot_0          1 (not a spot)")) << mOut;
    const std::string share = after("share");
    EXPECT_NE(share.find("att_0 * spot_0 * C_0 * (C_m * (A_0 + d_0) + k_s * s_0)"), std::string::npos) << share;
    const Vec expected = 0.5 * cm + d * cm + 0.8 * s * Vec{1, 1, 1};
    EXPECT_VEC_NEAR(lastTriple(share), expected, 1e-3);
    const Vec cf = lastTriple(after("C_f "));
    EXPECT_VEC_NEAR(cf, (Vec{std::min(1.0, expected.x), std::min(1.0, expected.y), std::min(1.0, expected.z)}), 1e-3);
    EXPECT_TRUE(has("C_out             C_f (gamma 1: no correction)")) << mOut;
    const Vec reference = lastTriple(after("reference, 8-bit"));
    EXPECT_NEAR(reference.x, unorm8(cf.x), 1.0);
    EXPECT_EQ(reference.y, 255.0);
    EXPECT_TRUE(has("(within 3/255 of the reference)")) << mOut;
}

// The point stage (key 6): a point light close above the top face of the unrotated cube,
// attenuation (1, 0.5, 1). d, l and att_0 follow from the printed point.
TEST_F(ProbeCli, PointLightOfThePointStage) {
    ASSERT_TRUE(probe({"--stage", "point", "--light-pos", "0.3,1.9,0.5", "--attenuation", "1,0.5,1", "--at", "400,250", "--no-axes"}));
    EXPECT_TRUE(has("light 0           point")) << mOut;
    EXPECT_TRUE(has("P_0 (position)  (0.300, 1.900, 0.500)")) << mOut;
    EXPECT_TRUE(has("attenuation     (k_c, k_l, k_q) = (1, 0.5, 1)")) << mOut;
    const Vec p = tripleAfter(after("surface point"), "world"), light{0.3, 1.9, 0.5};
    EXPECT_NEAR(p.y, 1.0, 1e-3);  // the top face
    const double d = lastNumber(after("d  "));
    EXPECT_NEAR(d, std::sqrt(dot(light - p, light - p)), 2e-3);
    EXPECT_VEC_NEAR(lastTriple(after("l  ")), normalize(light - p), 2e-3);
    const double att = lastNumber(after("att_0"));
    EXPECT_NEAR(att, 1.0 / (1.0 + 0.5 * d + d * d), 1e-5);
    EXPECT_TRUE(has("spot_0          1 (not a spot)")) << mOut;
}

// The spot stage (key 7): straight down from (0, 3.5, 0), half-angles 15 and 25 degrees.
TEST_F(ProbeCli, SpotFactorOfTheSpotStage) {
    ASSERT_TRUE(probe({"--stage", "spot", "--spot-angles", "15,25", "--at", "400,230", "--no-axes"}));
    EXPECT_TRUE(has("S_0 (axis)      (0.000, -1.000, 0.000), inner 15, outer 25 degrees")) << mOut;
    const Vec l = lastTriple(after("l  "));
    const std::string spot = after("= clamp((");
    double cosine = NAN, cosOuter = NAN, cosInner = NAN, cosOuter2 = NAN;
    ASSERT_EQ(std::sscanf(spot.c_str(), "%lf - %lf) / (%lf - %lf), 0, 1)", &cosine, &cosOuter, &cosInner, &cosOuter2), 4)
        << spot;
    EXPECT_NEAR(cosine, l.y, 2e-3);  // dot(-l, S) with S = (0, -1, 0)
    EXPECT_NEAR(cosOuter, std::cos(25.0 * std::numbers::pi / 180.0), 1e-6);
    EXPECT_NEAR(cosInner, std::cos(15.0 * std::numbers::pi / 180.0), 1e-6);
    EXPECT_NEAR(lastNumber(spot), std::clamp((cosine - cosOuter) / (cosInner - cosOuter), 0.0, 1.0), 1e-5);
}

// Stage 8: three lights, each explained, and the sum of their shares.
TEST_F(ProbeCli, EveryLightOfTheLightsStageAndTheirSum) {
    ASSERT_TRUE(probe({"--stage", "lights", "--at", "400,300", "--no-axes"}));
    Vec sum{0, 0, 0};
    int lights = 0;
    for (std::size_t at = mOut.find("    share "); at != std::string::npos; at = mOut.find("    share ", at + 1)) {
        sum = sum + lastTriple(mOut.substr(at, mOut.find('\n', at) - at));
        ++lights;
    }
    EXPECT_GE(lights, 2) << mOut;
    EXPECT_TRUE(has("light 1  ")) << mOut;
    EXPECT_TRUE(has("share_0 + share_1")) << mOut;
    EXPECT_VEC_NEAR(lastTriple(after("sum")), sum, 3e-3 * lights);
}

// Blinn-Phong: h = normalize(l + v), s_0 = max(0, dot(n, h))^alpha.
TEST_F(ProbeCli, BlinnPhongHalfVector) {
    ASSERT_TRUE(probe({"--stage", "specular", "--light-dir", "0.45,-0.6,0.45", "--specular-model", "blinn-phong", "--shininess", "64", "--rotate-y", "30", "--at",
           "400,250", "--no-axes"}));
    EXPECT_TRUE(has("alpha (shininess) 64, Blinn-Phong")) << mOut;
    const Vec l = lastTriple(after("l  ")), v = lastTriple(after("v  "));
    const Vec h = lastTriple(after("h  "));
    EXPECT_VEC_NEAR(h, normalize(l + v), 3e-3);
    const std::string sLine = after("s_0");
    double nh = NAN;
    ASSERT_EQ(std::sscanf(sLine.c_str(), " max(0, dot(n, h))^alpha = max(0, %lf)^64", &nh), 1) << sLine;
    EXPECT_NEAR(nh, h.y, 2e-3);  // n = (0, 1, 0)
    EXPECT_NEAR(lastNumber(sLine), std::pow(nh, 64.0), 1e-5);
}

// A point light straight above the unrotated cube's top face, as --light-pos gives it:
// d = 2 (to within the pixel's offset from the face's centre), l = (0, 1, 0), att = 1 / (1 + d^2).
TEST_F(ProbeCli, PointLightStraightAboveTheTopFace) {
    ASSERT_TRUE(probe({"--light-pos", "0,3,0", "--attenuation", "1,0,1", "--ambient", "0.3", "--at", "400,228", "--no-axes"}));
    EXPECT_TRUE(has("light 0           point, C_0 (1.000, 1.000, 1.000), A_0 0.3")) << mOut;
    EXPECT_TRUE(has("P_0 (position)  (0.000, 3.000, 0.000)")) << mOut;
    EXPECT_TRUE(has("attenuation     (k_c, k_l, k_q) = (1, 0, 1)")) << mOut;
    const Vec p = tripleAfter(after("surface point"), "world");
    EXPECT_NEAR(p.y, 1.0, 1e-3);
    EXPECT_LT(std::hypot(p.x, p.z), 0.06);  // close to the face's centre
    const double d = lastNumber(after("d  "));
    EXPECT_NEAR(d, std::sqrt(p.x * p.x + 4.0 + p.z * p.z), 1e-3);
    EXPECT_NEAR(d, 2.0, 1e-3);
    EXPECT_VEC_NEAR(lastTriple(after("l  ")), (Vec{0, 1, 0}), 0.03);
    EXPECT_NEAR(firstNumber(after("dot(n, l)")), 1.0, 1e-3);
    const double att = lastNumber(after("att_0"));
    EXPECT_NE(after("att_0").find("= 1 / (1 + 0 * "), std::string::npos) << after("att_0");
    EXPECT_NEAR(att, 1.0 / (1.0 + d * d), 1e-5);
    EXPECT_NEAR(att, 0.2, 1e-3);
    // share = att * C * C_m * (A + d): green 0.2 * 1.3 = 0.26, 8-bit 66.
    EXPECT_VEC_NEAR(lastTriple(after("share")), (Vec{0, 0.26, 0}), 1e-3);
    EXPECT_TRUE(has("reference, 8-bit  (0, 66, 0)")) << mOut;
    EXPECT_TRUE(has("(within 3/255 of the reference)")) << mOut;
}

// Gamma: C_out = C_f^(1/gamma), and the 8-bit reference is C_out's.
TEST_F(ProbeCli, GammaAfterTheClamp) {
    ASSERT_TRUE(probe({"--stage", "specular", "--light-dir", "0.45,-0.6,0.45", "--shininess", "32", "--gamma", "2.2", "--rotate-y", "30", "--at", "400,250", "--no-axes"}));
    const Vec cf = lastTriple(after("C_f "));
    const std::string out = after("C_out");
    EXPECT_NE(out.find("C_f^(1/gamma), gamma 2.2"), std::string::npos) << out;
    const Vec cout = lastTriple(out);
    EXPECT_NEAR(cout.x, std::pow(cf.x, 1 / 2.2), 2e-3);
    const Vec reference = lastTriple(after("reference, 8-bit"));
    EXPECT_NEAR(reference.x, unorm8(std::pow(cf.x, 1 / 2.2)), 1.0);
    EXPECT_NE(reference.x, unorm8(cf.x)) << "the reference must be taken after gamma";
}

// --terms keeps only the chosen parts, and the share's formula says which.
TEST_F(ProbeCli, TermsShowOnlyTheChosenParts) {
    ASSERT_TRUE(probe({"--stage", "specular", "--light-dir", "0.45,-0.6,0.45", "--shininess", "32", "--terms", "diffuse", "--rotate-y", "30", "--at", "400,250", "--no-axes"}));
    EXPECT_TRUE(has("terms             diffuse (the sum keeps only these)")) << mOut;
    const std::string share = after("share");
    EXPECT_NE(share.find("att_0 * spot_0 * C_0 * (C_m * d_0)"), std::string::npos) << share;
    const double d = lastNumber(after("d_0"));
    EXPECT_VEC_NEAR(lastTriple(share), (Vec{0, d, 0}), 1e-3);
}

// Two-sided: a light from below the top face flips n for that light.
TEST_F(ProbeCli, TwoSidedFlipsTheNormalForALightBehind) {
    ASSERT_TRUE(probe({"--light-dir", "0,1,0", "--two-sided", "--specular", "0.5", "--at", "400,228", "--no-axes"}));
    EXPECT_TRUE(has("dot(n, l)       -1: two-sided, n becomes -n for this light (dot(-n, l) = 1)")) << mOut;
    EXPECT_TRUE(has("d_0             max(0, dot(-n, l)) = 1")) << mOut;
}

// Vertex (Gouraud) shading: the corners' C_f, weighted by the perspective-correct barycentrics.
TEST_F(ProbeCli, VertexShadingInterpolatesTheCorners) {
    ASSERT_TRUE(probe({"--stage", "specular", "--light-dir", "0.45,-0.6,0.45", "--shininess", "32", "--shading", "vertex", "--rotate-y", "30", "--at", "400,250", "--no-axes"}));
    EXPECT_TRUE(has("the pixel is interpolated from its triangle's corners (Gouraud)")) << mOut;
    Vec sum{0, 0, 0};
    double weights = 0.0;
    for (int k = 0; k < 3; ++k) {
        const std::string corner = after("corner " + std::to_string(k));
        double w = NAN;
        const std::size_t at = corner.rfind("weight ");
        ASSERT_NE(at, std::string::npos) << corner;
        ASSERT_EQ(std::sscanf(corner.c_str() + at, "weight %lf", &w), 1) << corner;
        weights += w;
        sum = sum + w * tripleAfter(corner, "C_f");
    }
    EXPECT_NEAR(weights, 1.0, 1e-5);
    EXPECT_VEC_NEAR(lastTriple(after("C_f (Gouraud)")), sum, 2e-3);
    EXPECT_TRUE(has("(within 3/255 of the reference)")) << mOut;
}

// MATERIALS.md in the probe: the material's colours with where each comes from, the maps'
// coordinates and texels, the share as k_a * A_i + k_d * d_i + k_s * s_i; the rendered pixel
// within 3/255 of the reference.
TEST_F(ProbeCli, MaterialAndMapsOfTheTextureStage) {
    ASSERT_TRUE(probe({"--stage", "texture", "--rotate-x", "15", "--rotate-y", "25", "--at", "400,300", "--material", "gold",
                       "--specular-map", "checker", "--texture-filter", "nearest"}));
    EXPECT_TRUE(has("material          k_a (")) << mOut;
    EXPECT_TRUE(has("(gold * D), k_d (")) << mOut;
    EXPECT_TRUE(has("(gold * S), k_e (0.000, 0.000, 0.000)")) << mOut;
    EXPECT_TRUE(has("maps              (u, v) = (t, s) * repeat = (")) << mOut;
    EXPECT_TRUE(has("D (diffuse)   grid (512 x 512): texel (")) << mOut;
    EXPECT_TRUE(has("S (specular)  checker (256 x 256): texel (")) << mOut;
    EXPECT_TRUE(has("(k_a * A_0 + k_d * d_0 + k_s * s_0)")) << mOut;
    EXPECT_TRUE(has("(within 3/255 of the reference)")) << mOut;
}
