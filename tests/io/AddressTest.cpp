// The web page's address: a query holds a state, read through the command line's parser (the
// same messages for a bad value), one bad item leaving the rest, and written so that it reads
// back to the same state.
#include "app/Address.h"
#include "app/Options.h"
#include "support/RandomState.h"

#include <gtest/gtest.h>

namespace {

using namespace lightlab;

// The message `lightlab render ARGS` gives.
std::string commandLineMessage(std::vector<std::string> args) {
    args.insert(args.begin(), {"lightlab", "render"});
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    try {
        app::parseCommandLine(int(argv.size()), argv.data());
    } catch (const app::UsageError& e) {
        return e.what();
    }
    return "";
}

core::SceneState commandLineState(std::vector<std::string> args) {
    args.insert(args.begin(), {"lightlab", "render"});
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    return app::parseCommandLine(int(argv.size()), argv.data())->state;
}

TEST(Address, QueryItemsArePercentDecoded) {
    const auto items = app::parseQuery("?stage=spot&light=type%3Apoint%3Bposition%3A1%2C2%2C3&x=a+b&&flag");
    ASSERT_EQ(items.size(), 4u);
    EXPECT_EQ(items[0].name, "stage");
    EXPECT_EQ(items[0].value, "spot");
    EXPECT_EQ(items[1].value, "type:point;position:1,2,3");
    EXPECT_EQ(items[2].value, "a b");
    EXPECT_EQ(items[3].name, "flag");
    EXPECT_EQ(items[3].value, "");
}

TEST(Address, TheIssuesExampleIsTheCommandLinesState) {
    const auto loaded = app::loadQuery("?stage=spot&rotate-x=30&eye=6,4,5&pattern=hutsul&width=640&height=480");
    EXPECT_TRUE(loaded.errors.empty());
    EXPECT_EQ(loaded.state, commandLineState({"--stage", "spot", "--rotate-x", "30", "--eye", "6,4,5", "--pattern", "hutsul",
                                              "--width", "640", "--height", "480"}));
    EXPECT_EQ(loaded.state.width, 640);
    EXPECT_FLOAT_EQ(loaded.state.eye.x, 6.0f);

    const auto flags = app::loadQuery("two-sided=1&no-axes=1");
    EXPECT_TRUE(flags.errors.empty());
    EXPECT_TRUE(flags.state.twoSided);
    EXPECT_FALSE(flags.state.axes);
    EXPECT_FALSE(app::loadQuery("stage=diffuse&two-sided=1&two-sided=0").state.twoSided);  // the last one counts

    const auto lights = app::loadQuery(
        "stage=lights&light=type:spot;color:1,1,1;ambient:0.1;position:0,4,0;direction:0,-1,0;attenuation:1,0.1,0;angles:15,25"
        "&light=type:point;position:2,1,2;color:1,0,0");
    EXPECT_TRUE(lights.errors.empty());
    ASSERT_EQ(lights.state.lights.size(), 2u);
    EXPECT_EQ(lights.state.lights[0].kind, core::LightKind::Spot);
    EXPECT_FLOAT_EQ(lights.state.lights[0].outerDegrees, 25.0f);
    EXPECT_EQ(lights.state.lights[1].kind, core::LightKind::Point);
    EXPECT_EQ(lights.state.lights[1].ambient, 0.0f);
}

TEST(Address, ABadItemGivesTheCommandLinesMessageAndTheRestStillLoads) {
    const auto loaded = app::loadQuery("rotate-x=30&ambient=20&stage=nope&width=640&height=480&light=type:sun&foo=1");
    ASSERT_EQ(loaded.errors.size(), 4u);
    EXPECT_EQ(loaded.errors[0].first, "ambient");
    EXPECT_EQ(loaded.errors[0].second, commandLineMessage({"--ambient", "20"}));
    EXPECT_EQ(loaded.errors[1].second, commandLineMessage({"--stage", "nope"}));
    EXPECT_EQ(loaded.errors[2].second, commandLineMessage({"--light", "type:sun"}));
    EXPECT_EQ(loaded.errors[3].second, commandLineMessage({"--foo", "1"}));
    EXPECT_EQ(loaded.state, commandLineState({"--rotate-x", "30", "--width", "640", "--height", "480"}));
    // A spot axis before the position it needs is taken once the position is there.
    const auto spot = app::loadQuery("spot-dir=0,-1,0&light-pos=0,4,0");
    EXPECT_TRUE(spot.errors.empty()) << spot.errors[0].second;
    EXPECT_EQ(spot.state.lights[0].kind, core::LightKind::Spot);
    // Alone, it is the command line's usage error.
    const auto alone = app::loadQuery("spot-dir=0,-1,0");
    ASSERT_EQ(alone.errors.size(), 1u);
    EXPECT_EQ(alone.errors[0].second, commandLineMessage({"--spot-dir", "0,-1,0"}));
}

TEST(Address, AStateWrittenAndReadBackIsTheSameState) {
    std::mt19937 random(11);
    for (int i = 0; i < 200; ++i) {
        const core::SceneState s = test::randomState(random);
        const std::string query = app::writeQuery(s);
        const auto back = app::loadQuery(query);
        EXPECT_TRUE(back.errors.empty()) << query << ": " << back.errors[0].second;
        EXPECT_EQ(back.state, s) << "state " << i << ": " << query << "\nread back: " << app::writeQuery(back.state);
        if (back.state != s) break;
    }
    // The stage's own values are not written; light 0's changes are its own parameters.
    core::SceneState s = commandLineState({"--stage", "specular", "--ambient", "0.8", "--rotate-x", "10"});
    EXPECT_EQ(app::writeQuery(s), "stage=specular&rotate-x=10&ambient=0.8&width=800&height=600");
    EXPECT_EQ(app::loadQuery(app::writeQuery(s)).state, s);
}


TEST(Address, OnlyThePicturesParametersAreTaken) {
    // The command line's own options are refused, and nothing is printed (help=1 printed the help).
    ::testing::internal::CaptureStdout();
    const auto loaded = app::loadQuery("help=1&output=x.png&fps=3&save-scene=s.toml&show-vectors=1,1&scene=a.toml&turntable=4"
                                       "&json=1&rotate-x=30");
    EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
    ASSERT_EQ(loaded.errors.size(), 8u);
    for (const auto& [name, message] : loaded.errors)
        EXPECT_NE(message.find("is an option of the command line, not a parameter of the picture"), std::string::npos)
            << name << ": " << message;
    EXPECT_EQ(loaded.state, commandLineState({"--rotate-x", "30"}));
    // A flag is 1 or 0 in an address, and nothing else.
    for (const char* value : {"yes", "true", "2", "", "-1"}) {
        const auto flag = app::loadQuery(std::string("two-sided=") + value);
        ASSERT_EQ(flag.errors.size(), 1u) << value;
        EXPECT_EQ(flag.errors[0].second, "two-sided takes 1 or 0 in an address (two-sided=1), got '" + std::string(value) + "'");
        EXPECT_FALSE(flag.state.twoSided);
    }
    // The last of a repeated parameter counts; a ninth light is refused; unknown names get the
    // command line's message, in the address's order.
    EXPECT_FLOAT_EQ(app::loadQuery("rotate-x=10&rotate-x=20&rotate-x=40").state.rotateX, 40.0f);
    std::string nine;
    for (int i = 0; i < 9; ++i) nine += "&light=type:point;position:" + std::to_string(i) + ",1,1";
    const auto lights = app::loadQuery(nine);
    ASSERT_EQ(lights.errors.size(), 1u);
    EXPECT_NE(lights.errors[0].second.find("at most 8 lights"), std::string::npos);
    EXPECT_EQ(lights.state.lights.size(), 8u);
    const auto order = app::loadQuery("ambient=20&rotat-x=3&stage=nope");
    ASSERT_EQ(order.errors.size(), 3u);
    EXPECT_EQ(order.errors[0].first, "ambient");
    EXPECT_EQ(order.errors[1].second, commandLineMessage({"--rotat-x", "3"}));
    EXPECT_EQ(order.errors[2].first, "stage");
}

}  // namespace
