// Every row of the parameter table reaches every reader and writer (issue 20): for each
// parameter, a value of its own (not the default) given on the command line is the state's
// value; that state written as a scene file and as the web page's address reads back to the same
// value; the options reference (docs/options.md) names it. A reader or writer that misses a row (a new
// parameter forgotten somewhere) fails here, naming the row.
#include "app/Address.h"
#include "app/Options.h"
#include "app/OptionsReference.h"
#include "core/Parameters.h"
#include "core/SceneBuild.h"
#include "io/SceneFile.h"

#include <gtest/gtest.h>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace lightlab;
using core::ParameterType;

std::optional<core::SceneState> commandLine(const std::vector<std::string>& options) {
    std::vector<std::string> args{"lightlab", "render"};
    args.insert(args.end(), options.begin(), options.end());
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    try {
        return app::parseCommandLine(int(argv.size()), argv.data())->state;
    } catch (const app::UsageError&) {
        return std::nullopt;
    }
}

// Values to try for a row, as the command line writes them; the first the command line takes
// and that differs from the default is the row's own.
std::vector<std::string> candidates(const core::Parameter& p) {
    switch (p.type) {
        case ParameterType::Number:
        case ParameterType::Integer: return {"3", "4", "0.25", "7", "200", "48"};
        case ParameterType::Choice: return {p.choices.rbegin(), p.choices.rend()};
        case ParameterType::Triple: return {"0.25,0.5,0.75", "1,2,3"};
        case ParameterType::Pair: return {"10,40", "0.5,2"};
        case ParameterType::Flag: return {"true"};
        case ParameterType::List: return {"diffuse"};
        case ParameterType::Path: return {"hutsul"};
        case ParameterType::Name: return p.name == "egg-species" ? std::vector<std::string>{"Uria aalge"} : std::vector<std::string>{"grid"};
    }
    return {};
}

// The options that give the row a value: some need another first (a spot axis needs a position;
// an egg's sizes need an egg).
std::vector<std::string> context(const core::Parameter& p) {
    const std::string_view n = p.name;
    if (n == "spot-dir") return {"--light-pos", "0,4,0"};
    if (n == "spot-angles") return {"--light-pos", "0,4,0", "--spot-dir", "0,-1,0"};
    if (n == "attenuation") return {"--light-pos", "0,4,0"};
    if (n.starts_with("egg-") && n != "egg-a" && n != "egg-b") return {"--object", "universal-egg"};
    if (n == "pattern" || n == "ornament-edges") return {"--object", "pisanka"};
    if (n.starts_with("texture-")) return {"--texture", "checker"};  // a map's sampling is written with a map
    return {};
}

struct Case {
    const core::Parameter* p;
    std::vector<std::string> options;
    core::SceneState state;
};

std::vector<Case> everyRow() {
    std::vector<Case> cases;
    for (const core::Parameter& p : core::parameters()) {
        const std::vector<std::string> before = context(p);
        const std::optional<core::SceneState> plain = commandLine(before);
        for (const std::string& text : candidates(p)) {
            std::vector<std::string> options = before;
            options.push_back(std::string("--").append(p.name));
            if (p.type != ParameterType::Flag) options.push_back(text);
            const std::optional<core::SceneState> s = commandLine(options);
            if (!s || !plain || p.get(*s) == p.get(*plain)) continue;
            cases.push_back({&p, options, *s});
            break;
        }
    }
    return cases;
}

TEST(EveryRow, EachParameterHasAValueOfItsOwnOnTheCommandLine) {
    const std::vector<Case> cases = everyRow();
    std::vector<std::string> missing;
    for (const core::Parameter& p : core::parameters()) {
        bool found = false;
        for (const Case& c : cases) found = found || c.p == &p;
        if (!found) missing.emplace_back(p.name);
    }
    EXPECT_TRUE(missing.empty()) << "no value of their own: " << ::testing::PrintToString(missing);
}

TEST(EveryRow, EachValueIsWrittenAndReadBackByASceneFile) {
    for (const Case& c : everyRow()) {
        const std::string text = io::writeScene(c.state, ".");
        const core::SceneState back = core::buildScene(io::parseScene(text, "row.toml", "."), [](const std::string& name, const std::string&) {
            core::PatternChoice choice;
            choice.name = name;
            return choice;
        });
        if (c.p->type == ParameterType::Path) continue;  // a pattern's ornament: loaded by the caller
        EXPECT_EQ(c.p->get(back), c.p->get(c.state)) << c.p->name << ": the scene file\n" << text;
    }
}

TEST(EveryRow, EachValueIsWrittenAndReadBackByTheAddress) {
    for (const Case& c : everyRow()) {
        const std::string query = app::writeQuery(c.state);
        const app::LoadedQuery back = app::loadQuery(query);
        EXPECT_TRUE(back.errors.empty()) << c.p->name << ": " << query;
        EXPECT_EQ(c.p->get(back.state), c.p->get(c.state)) << c.p->name << ": the address " << query;
    }
}

TEST(EveryRow, TheOptionsReferenceNamesEachRow) {
    const std::string reference = app::optionsReference();
    for (const core::Parameter& p : core::parameters())
        EXPECT_NE(reference.find(std::string("| `--").append(p.name)), std::string::npos) << p.name << " is not in docs/options.md";
}

}  // namespace
