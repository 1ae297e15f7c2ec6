// The same rules everywhere, from the parameter table (issue 20), through the real binary: every
// choice's misspelling gets the nearest names, every option without its value our own message,
// a repeated option a note, a colour in 0-255 a hint, and export a note for what its format
// drops and for an STL's size.
#include "core/Parameters.h"
#include "support/BinaryTest.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

using lightlab::test::Result;
namespace core = lightlab::core;

namespace {

class SameRules : public lightlab::test::BinaryTest {
protected:
    void write(const std::string& name, const std::string& text) { std::ofstream(mDir / name, std::ios::binary) << text; }
};

std::string option(const core::Parameter& p) { return std::string("--").append(p.name); }

// Every choice of every Choice and List row, misspelt by one letter left out, is refused with
// that choice suggested (lists: as one item of the list).
TEST_F(SameRules, EveryMisspeltChoiceGetsTheNearestName) {
    int tried = 0;
    for (const core::Parameter& p : core::parameters()) {
        if (p.type != core::ParameterType::Choice && p.type != core::ParameterType::List) continue;
        for (std::string_view choice : p.choices) {
            if (choice.size() < 5) continue;
            std::string typo(choice);
            typo.erase(typo.size() / 2, 1);
            if (std::find(p.choices.begin(), p.choices.end(), typo) != p.choices.end()) continue;
            const Result r = lightlab({"render", option(p), typo, "-o", "x.png"});
            EXPECT_EQ(r.status, 2) << option(p) << " " << typo;
            EXPECT_NE(r.err.find(std::string("got '").append(typo).append("' (did you mean '")), std::string::npos) << r.err;
            EXPECT_NE(r.err.find(std::string("'").append(choice).append("'")), std::string::npos) << r.err;
            ++tried;
        }
    }
    EXPECT_GT(tried, 30);
    // A word held in a longer name: the names that hold it.
    const Result r = lightlab({"render", "--mistake", "normals"});
    EXPECT_NE(r.err.find("(did you mean 'inward-normals'?)"), std::string::npos) << r.err;
}

// Every option of the table that takes a value, given last or before another option, is our
// own message naming what it takes (not CLI11's "1 required S missing").
TEST_F(SameRules, EveryOptionWithoutItsValueSaysWhatItTakes) {
    for (const core::Parameter& p : core::parameters()) {
        if (p.type == core::ParameterType::Flag) continue;
        for (const std::vector<std::string>& args :
             {std::vector<std::string>{"render", option(p)}, std::vector<std::string>{"render", option(p), "--zoom", "2"}}) {
            const Result r = lightlab(args);
            EXPECT_EQ(r.status, 2) << option(p);
            const std::string allowed = core::allowedText(p).substr(8);  // after "must be "
            EXPECT_EQ(r.err, std::string("lightlab: ").append(option(p)).append(" needs a value: ").append(allowed).append("\n"));
        }
    }
    for (const char* name : {"--scene", "-o", "--compare"}) {
        const Result r = lightlab({"render", name});
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.err.find("required"), std::string::npos) << r.err;
        EXPECT_EQ(r.err.rfind(std::string("lightlab: ") + name + " needs a value: ", 0), 0u) << r.err;
    }
    const Result eggs = lightlab({"eggs", "--sort"});
    EXPECT_EQ(eggs.err, "lightlab: --sort needs a value: COLUMN\n");
}

TEST_F(SameRules, ARepeatedOptionIsANoteAndTheLastCounts) {
    const Result r = lightlab({"render", "--zoom", "2", "--zoom", "3", "--width", "64", "--height", "48", "-o", "x.png"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("lightlab: note: --zoom is given 2 times: the last, '3', counts"), std::string::npos) << r.err;
    const Result scenes = lightlab({"render", "--scene", "a.toml", "--scene", "b.toml"});
    EXPECT_EQ(scenes.status, 2);
    EXPECT_EQ(scenes.err, "lightlab: --scene is given 2 times: a command reads one scene file (options after it override it)\n");
    const Result eggs = lightlab({"eggs", "--sort", "name", "--sort", "length", "--search", "uria"});
    ASSERT_EQ(eggs.status, 0) << eggs.err;
    EXPECT_NE(eggs.err.find("note: --sort is given 2 times: the last, 'length', counts"), std::string::npos) << eggs.err;
    // A second file without its option: not taken for the output.
    const Result stray = lightlab({"render", "--scene", "a.toml", "b.toml"});
    EXPECT_EQ(stray.status, 2);
    EXPECT_EQ(stray.err.find("-o 'b.toml'"), std::string::npos) << stray.err;
    EXPECT_NE(stray.err.find("one scene file"), std::string::npos) << stray.err;
}

TEST_F(SameRules, AColourIn0To255IsShownAsFractions) {
    const Result r = lightlab({"render", "--light-color", "255,0,0"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("got '255,0,0' (a colour's parts are fractions of 1, not 0-255: write 1,0,0)"), std::string::npos)
        << r.err;
    const Result light = lightlab({"render", "--light", "type:point;position:0,3,0;color:255,255,0"});
    EXPECT_NE(light.err.find("write 1,1,0)"), std::string::npos) << light.err;
    write("c.toml", "background = [0, 128, 255]\n");
    const Result scene = lightlab({"render", "--scene", "c.toml"});
    EXPECT_NE(scene.err.find("write 0,0.502,1)"), std::string::npos) << scene.err;
    // Out of [0, 1] but not a colour in 0-255: no hint.
    const Result negative = lightlab({"render", "--light-color", "-1,0,0"});
    EXPECT_EQ(negative.err.find("fractions"), std::string::npos) << negative.err;
}

TEST_F(SameRules, AnSTLSaysItHasNoColourAndItsSizeInMillimetres) {
    const Result pattern = lightlab({"export", "--object", "pisanka", "--pattern", "hutsul", "--stacks", "8", "--slices", "8",
                                     "-o", "x.stl"});
    ASSERT_EQ(pattern.status, 0) << pattern.err;
    EXPECT_NE(pattern.err.find("note: --pattern changes nothing here: an STL file holds the shape alone, no colours"),
              std::string::npos)
        << pattern.err;
    const Result egg = lightlab({"export", "--object", "ellipsoid", "-o", "egg.stl"});
    EXPECT_NE(egg.err.find("note: the STL's ellipsoid is 2.6 units long, which a slicer reads as 2.6 mm"), std::string::npos)
        << egg.err;
    const Result scaled = lightlab({"export", "--object", "ellipsoid", "--scale", "10", "-o", "egg.stl"});
    EXPECT_NE(scaled.err.find("is 26 units long, which a slicer reads as 26 mm"), std::string::npos) << scaled.err;
    const Result real = lightlab({"export", "--egg-species", "Uria aalge", "--object", "hugelschaffer", "--real-size", "-o",
                                  "u.stl"});
    ASSERT_EQ(real.status, 0) << real.err;
    EXPECT_EQ(real.err.find("slicer"), std::string::npos) << real.err;
    // The other formats keep colours, and have no millimetres to speak of.
    const Result obj = lightlab({"export", "--object", "pisanka", "--pattern", "hutsul", "--stacks", "8", "--slices", "8",
                                 "-o", "x.obj"});
    EXPECT_EQ(obj.err.find("changes nothing"), std::string::npos) << obj.err;
}

}  // namespace

namespace {

// The hostile values of every number of the table, from its row: just below its lowest and just
// above its highest value, each refused in one line that names the option and its range.
TEST_F(SameRules, EveryNumberJustOutsideItsRowsRangeIsRefused) {
    int tried = 0;
    for (const core::Parameter& p : core::parameters()) {
        if ((p.type != core::ParameterType::Number && p.type != core::ParameterType::Integer) || !std::isfinite(p.lo) ||
            !p.rangeText.empty())
            continue;
        const double step = p.type == core::ParameterType::Integer ? 1.0 : std::max(1e-3, (p.hi - p.lo) * 1e-3);
        for (const double v : {p.lo - step, p.hi + step}) {
            char text[64];
            std::snprintf(text, sizeof text, "%.17g", v);
            const Result r = lightlab({"render", option(p), text});
            EXPECT_EQ(r.status, 2) << option(p) << " " << text;
            EXPECT_EQ(r.err, std::string("lightlab: ").append(option(p)).append(" ").append(core::allowedText(p))
                                 .append(", got '").append(text).append("'\n"));
            ++tried;
        }
    }
    EXPECT_GE(tried, 30);
}

}  // namespace
