// The parameter table: every row is complete and consistent, values are parsed and checked
// against their ranges in the float they are drawn with, formatting reads back exactly, and
// buildScene applies settings in the table's order with the stage first.
#include "core/EggPresets.h"
#include "core/Parameters.h"
#include "core/LightSpec.h"
#include "core/NumberText.h"
#include "core/SceneBuild.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <random>
#include <set>
#include <type_traits>

namespace {

using namespace lightlab::core;

PatternLoader noPatterns() {
    return [](const std::string& text, const std::string&) -> PatternChoice {
        throw ParameterError("no patterns in this test: " + text);
    };
}

SceneState build(std::initializer_list<std::pair<const char*, const char*>> given) {
    SceneInput input;
    for (const auto& [name, text] : given) {
        const Parameter* p = findParameter(name);
        EXPECT_NE(p, nullptr) << name;
        input.add({p, parseParameter(*p, text), std::string("--") + name, text});
    }
    return buildScene(input, noPatterns());
}

TEST(Parameters, EveryRowIsCompleteAndNamedOnce) {
    std::set<std::string_view> names;
    for (const Parameter& p : parameters()) {
        EXPECT_TRUE(names.insert(p.name).second) << p.name << " twice";
        EXPECT_FALSE(p.help.empty()) << p.name;
        EXPECT_NE(p.get, nullptr) << p.name;
        if (p.type != ParameterType::Path) {
            EXPECT_NE(p.set, nullptr) << p.name;
        }
        if (p.type != ParameterType::Flag) {
            EXPECT_FALSE(p.valueName.empty()) << p.name;
        }
        EXPECT_TRUE(allowedText(p).starts_with("must be ")) << p.name;
        if (p.type == ParameterType::Choice || p.type == ParameterType::List) {
            EXPECT_FALSE(p.choices.empty()) << p.name;
        }
    }
    // The options the issue names, each one row.
    for (const char* name : {"specular", "shininess", "specular-model", "shading", "light-pos", "attenuation", "spot-dir",
                             "spot-angles", "eye", "gamma", "terms", "background", "stage", "ambient", "two-sided"})
        EXPECT_NE(findParameter(name), nullptr) << name;
    EXPECT_EQ(parameters().front().name, "stage");  // applied first: it brings its defaults
}

TEST(Parameters, EggPresetChoicesAreThePresets) {
    const Parameter* p = findParameter("egg-preset");
    ASSERT_NE(p, nullptr);
    ASSERT_EQ(p->choices.size(), eggPresets().size());
    for (std::size_t i = 0; i < p->choices.size(); ++i) EXPECT_EQ(p->choices[i], eggPresets()[i].name);
}

TEST(Parameters, RangesAreCheckedWithTheirWords) {
    const auto error = [](const char* name, const std::string& text) {
        try {
            parseParameter(*findParameter(name), text);
        } catch (const ParameterError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_EQ(error("stacks", "2"), "must be an integer in [3, 4096]");
    EXPECT_EQ(error("stacks", "3.0"), "must be an integer in [3, 4096]");
    EXPECT_EQ(error("ambient", "10.001"), "must be a number in [-10, 10]");
    EXPECT_EQ(error("ambient", "1.1"), "accepted");  // six presses of F2 without a clamp
    EXPECT_EQ(error("ambient", "-0.3"), "accepted");
    EXPECT_EQ(error("ambient", "0x1"), "must be a number in [-10, 10]");
    EXPECT_EQ(error("ambient", "nan"), "must be a number in [-10, 10]");
    EXPECT_EQ(error("light-color", "1,1"), "must be R,G,B with each a number in [0, 10]");
    EXPECT_EQ(error("light-color", "1.5,1,1"), "accepted");
    EXPECT_EQ(error("light-dir", "0,0,0"), "must be X,Y,Z, three numbers not all zero");
    EXPECT_EQ(error("attenuation", "0,0,0"), "must be C,L,Q, three numbers in [0, 1000], not all zero");
    EXPECT_EQ(error("spot-angles", "30,20"), "must be INNER,OUTER, two numbers in [0, 90), the first <= the second");
    EXPECT_EQ(error("spot-angles", "0,90"), "must be INNER,OUTER, two numbers in [0, 90), the first <= the second");
    EXPECT_EQ(error("eye", "0,0,0"), "must be X,Y,Z, three numbers in [-50, 50], not all zero");
    EXPECT_EQ(error("gamma", "3.5"), "must be a number in [1, 3]");
    EXPECT_EQ(error("shininess", "0"), "must be a number in [1, 1024]");
    EXPECT_EQ(error("terms", "ambient,,diffuse"), "must be a comma-separated list of ambient, diffuse, specular, emission (at least one)");
    EXPECT_EQ(error("specular-model", "blinn"), "must be one of phong, blinn-phong");
    // Checked as the float it is stored in: these would pass in double.
    EXPECT_EQ(error("eye", "1e-50,0,0"), "must be X,Y,Z, three numbers in [-50, 50], not all zero");
    EXPECT_EQ(error("attenuation", "0,0,1e-50"), "must be C,L,Q, three numbers in [0, 1000], not all zero");
    EXPECT_EQ(error("spot-angles", "10,89.999999999"), "must be INNER,OUTER, two numbers in [0, 90), the first <= the second");
    EXPECT_EQ(error("ambient", "1.00000001"), "accepted");  // 1 as a float
    EXPECT_EQ(std::get<double>(parseParameter(*findParameter("ambient"), "0.1")), double(0.1f));
    EXPECT_EQ(std::get<double>(parseParameter(*findParameter("egg-length"), "0.1")), 0.1);  // the egg's in double
    EXPECT_EQ(error("spot-angles", "20,20"), "accepted");  // a hard edge
    EXPECT_EQ(error("spot-angles", "0,89.9"), "accepted");
    EXPECT_EQ(error("terms", "specular,ambient,specular"), "accepted");
}

TEST(Parameters, FormattingReadsBackToTheSameValue) {
    for (const Parameter& p : parameters()) {
        const SceneState s = build({{"stage", "lights"}, {"egg-preset", "pear"}, {"stacks", "7"}, {"object-color", "0.1,0.2,0.3"},
                                    {"normals", "flat"}, {"object", "pisanka"}});
        const auto value = p.get(s);
        if (!value || p.type == ParameterType::Path) continue;
        ParameterValue back = parseParameter(p, formatParameter(p, *value));
        EXPECT_EQ(formatParameter(p, back), formatParameter(p, *value)) << p.name;
        if (p.name == "stage" || p.name == "egg-preset" || p.name == "spot-dir" || p.name == "light-pos") continue;
        SceneState again = s;
        p.set(again, back);  // the same value, read back from its text
        EXPECT_EQ(again, s) << p.name << " " << formatParameter(p, *value);
    }
    EXPECT_EQ(shortestNumber(0.1f), "0.1");
    EXPECT_EQ(shortestNumber(double(0.1f), true), "0.10000000149011612");
    EXPECT_EQ(float(*decimalNumber(shortestNumber(1.0f / 3.0f))), 1.0f / 3.0f);
}

// shortestNumber is written without std::to_chars (the browser's C++ library has no floating-point
// one): here, where the library has it, it must write exactly what to_chars writes.
TEST(Parameters, ShortestNumberIsWhatToCharsWrites) {
    std::mt19937_64 random(20261215);
    const auto same = [](auto v) {
        char text[64];
        const std::string expected(text, std::to_chars(text, text + sizeof text, v).ptr);
        EXPECT_EQ(shortestNumber(double(v), std::is_same_v<decltype(v), double>), expected);
        return shortestNumber(double(v), std::is_same_v<decltype(v), double>) == expected;
    };
    int wrong = 0;
    for (int i = 0; i < 10000 && wrong < 10; ++i) {
        const std::uint64_t bits = random();
        const float f = std::bit_cast<float>(std::uint32_t(bits));
        const double d = std::bit_cast<double>(bits);
        if (std::isfinite(f)) wrong += !same(f);
        if (std::isfinite(d)) wrong += !same(d);
        // The numbers a user types: a few decimals, over a range of sizes.
        const double typed = double(std::int64_t(bits % 2000001) - 1000000) * std::pow(10.0, int(bits >> 60) - 8);
        wrong += !same(float(typed)) + !same(typed);
    }
    for (int e = -149; e <= 127; ++e) wrong += !same(std::ldexp(1.0f, e));  // the powers of two, near them
    for (int e = -1074; e <= 1023; ++e) wrong += !same(std::ldexp(1.0, e));
    for (float f : {0.0f, -0.0f, 1e5f, 1e-5f, 123456.0f, 1e15f, 0.001f, 100.0f, 1e16f, 3.4028235e38f, 1e-45f})
        wrong += !same(f);
    EXPECT_EQ(wrong, 0);
}

TEST(Parameters, TheStageComesFirstAndBringsItsLights) {
    // Given after --ambient, the stage still comes first: the ambient given stays.
    SceneInput input;
    input.add({findParameter("ambient"), 0.2, "--ambient", "'0.2'"});
    input.add({findParameter("stage"), std::string("lights"), "--stage", "'lights'"});
    const SceneState s = buildScene(input, noPatterns());
    EXPECT_EQ(s.stage, Stage::Lights);
    ASSERT_EQ(s.lights.size(), 3u);
    EXPECT_EQ(s.lights[0].ambient, 0.2f);
    EXPECT_EQ(s.lights[1].kind, LightKind::Point);
    EXPECT_EQ(s.lights[2].kind, LightKind::Spot);
    EXPECT_GT(s.specular, 0.0f);
}

TEST(Parameters, LightZeroBecomesPointThenSpot) {
    SceneState s = build({{"light-pos", "0,3,0"}});
    EXPECT_EQ(s.lights[0].kind, LightKind::Point);
    EXPECT_EQ(s.lights[0].position, glm::vec3(0, 3, 0));
    s = build({{"spot-dir", "0,-2,0"}, {"light-pos", "1,3,0"}, {"spot-angles", "10,15"}});
    EXPECT_EQ(s.lights[0].kind, LightKind::Spot);
    EXPECT_EQ(s.lights[0].direction, glm::vec3(0, -1, 0));
    EXPECT_EQ(s.lights[0].innerDegrees, 10.0f);
    EXPECT_EQ(s.lights[0].outerDegrees, 15.0f);
    try {
        build({{"spot-dir", "0,-1,0"}});
        FAIL() << "--spot-dir without a position was accepted";
    } catch (const ParameterError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("--spot-dir needs a position for light 0 (--light-pos X,Y,Z)", 0), 0u) << e.what();
    }
    // The spot stage's light 0 has a position already: --spot-dir turns it.
    s = build({{"stage", "spot"}, {"spot-dir", "1,-1,0"}});
    EXPECT_NEAR(s.lights[0].direction.x, 0.70710678f, 1e-6f);
}

TEST(Parameters, EggParametersApplyInTheirOrder) {
    // The preset is scaled to the length, whatever order they were given in; then breadth overrides.
    const SceneState s = build({{"egg-breadth", "1.5"}, {"egg-preset", "pear"}, {"egg-length", "3"}});
    EXPECT_EQ(s.egg.length, 3.0);
    EXPECT_EQ(s.egg.breadth, 1.5);
    EXPECT_EQ(s.eggPreset, "pear");
    EXPECT_EQ(s.egg.shift, scaledEgg(*findEggPreset("pear"), 3.0).shift);
    // A measured preset is its species' egg at the length: the breadth given changes nothing.
    const SceneState hen = build({{"egg-breadth", "1.5"}, {"egg-preset", "hen"}, {"egg-length", "3"}});
    EXPECT_EQ(hen.egg, scaledEgg(*findEggPreset("hen"), 3.0));
    EXPECT_EQ(hen.egg.species, "Gallus gallus");
    try {
        build({{"egg-shift", "1.4"}});
        FAIL() << "a shift past L/2 was accepted";
    } catch (const ParameterError& e) {
        EXPECT_STREQ(e.what(), "--egg-shift must be a number in [0, L/2) = [0, 1.3), got 1.4");
    }
}

TEST(Parameters, TermsAndFlags) {
    SceneState s = build({{"terms", "specular,diffuse"}, {"two-sided", "true"}, {"no-axes", "true"}});
    EXPECT_EQ(s.terms, (Terms{false, true, true, false}));  // emission not listed: left out
    EXPECT_TRUE(s.twoSided);
    EXPECT_FALSE(s.axes);
    s = build({{"stage", "ambient"}, {"terms", "ambient,specular"}});
    EXPECT_EQ(s.effectiveTerms(), (Terms{true, false, false, false}));  // the ambient stage is eq. 1
    EXPECT_EQ(build({{"terms", "emission,diffuse"}}).terms, (Terms{false, true, false, true}));
}

TEST(Parameters, LightFieldsCoverTheKinds) {
    for (const char* name : {"type", "color", "ambient", "position", "direction", "attenuation", "angles"})
        EXPECT_NE(findLightField(name), nullptr) << name;
    EXPECT_EQ(findLightField("position")->kinds, 6u);  // point and spot
    EXPECT_EQ(findLightField("angles")->kinds, 4u);    // spot
    EXPECT_EQ(parseLightKind("spot"), LightKind::Spot);
    EXPECT_EQ(lightKindName(LightKind::Point), "point");
    EXPECT_FALSE(parseLightKind("area"));
}

}  // namespace

// stageParameters() names exactly what a stage sets besides the lights: each of them set to a
// value of its own is taken back by applyStage, every other parameter is kept.
TEST(Parameters, AStageSetsExactlyItsParameters) {
    const auto stageOwned = stageParameters();
    int owned = 0, kept = 0;
    for (const Parameter& p : parameters()) {
        if (p.lightZero || p.name == "stage" || !p.get) continue;
        std::vector<std::string> candidates;
        switch (p.type) {
            case ParameterType::Number:
            case ParameterType::Integer: candidates = {"3", "0.25", "7", "200"}; break;
            case ParameterType::Choice: candidates.assign(p.choices.rbegin(), p.choices.rend()); break;
            case ParameterType::Triple: candidates = {"0.25,0.5,0.75", "1,2,3"}; break;
            case ParameterType::Flag: candidates = {"true"}; break;
            case ParameterType::Pair: candidates = {"2,3"}; break;
            case ParameterType::Name:
                if (p.name == "egg-species") continue;
                candidates = {"grid"};  // a lighting map
                break;
            default: continue;
        }
        for (const std::string& text : candidates) {
            SceneState s;
            if (p.name.starts_with("texture-")) s.textures.diffuse = {"checker", builtinTexture("checker")};  // a map's sampling shows with a map
            try {
                p.set(s, parseParameter(p, text));
            } catch (const ParameterError&) {
                continue;
            }
            const auto before = p.get(s);
            if (!before || before == p.get(SceneState{})) continue;  // the default: shows nothing
            applyStage(s, Stage::Diffuse);
            const bool isOwned = std::find(stageOwned.begin(), stageOwned.end(), p.name) != stageOwned.end();
            SceneState fresh;
            applyStage(fresh, Stage::Diffuse);
            if (isOwned) EXPECT_EQ(p.get(s), p.get(fresh)) << p.name << " " << text;
            else EXPECT_EQ(p.get(s), before) << p.name << " " << text << ": a stage sets it, but stageParameters() does not say so";
            ++(isOwned ? owned : kept);
            break;
        }
    }
    EXPECT_EQ(owned, int(stageOwned.size()));
    EXPECT_GT(kept, 15);
}

// Export's notes come from the rows: what a mesh holds is marked in its row.
TEST(Parameters, TheMeshRowsAreTheShapeAndItsColours) {
    std::vector<std::string> mesh;
    for (const Parameter& p : parameters())
        if (p.mesh) mesh.emplace_back(p.name);
    EXPECT_EQ(mesh, (std::vector<std::string>{"stage", "object", "object-color", "material", "ambient-color", "diffuse-color", "specular-color", "emission", "texture", "specular-map", "emission-map", "egg-a", "egg-b", "egg-length", "egg-preset",
                                              "egg-species", "egg-breadth", "egg-shift", "egg-d4", "pattern", "stacks",
                                              "slices", "normals", "mistake"}));
}

TEST(Parameters, HintsForValuesNearARightOne) {
    const Parameter& stage = *findParameter("stage");
    EXPECT_EQ(valueHint(stage, std::string("pisnka")), " (did you mean 'pisanka'?)");
    EXPECT_EQ(valueHint(stage, std::string("zzzzzzzz")), "");
    EXPECT_EQ(valueHint(*findParameter("terms"), std::vector<std::string>{"ambient", "difuse"}), " (did you mean 'diffuse'?)");
    EXPECT_EQ(valueHint(*findParameter("light-color"), std::vector<double>{255, 0, 127.5}),
              " (a colour's parts are fractions of 1, not 0-255: write 1,0,0.5)");
    EXPECT_EQ(valueHint(*findParameter("light-color"), std::vector<double>{0.5, 0, 1}), "");
    EXPECT_EQ(valueHint(*findParameter("light-dir"), std::vector<double>{255, 0, 0}), "");  // not a colour
    try {
        parseParameter(stage, "pisnka");
        FAIL();
    } catch (const ParameterError& e) {
        EXPECT_EQ(e.hint, " (did you mean 'pisanka'?)");
    }
}
