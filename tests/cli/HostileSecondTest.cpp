// Hostile input, second round (issue 19), through the real binary: deep TOML nesting, outputs
// that name inputs, 16-bit screenshots, bad files among a class's, JSON of any file name, the same
// rules for every option, the true cause in each message, outputs that are links, and work
// bounded before it starts (a blank picture, a turntable too large for memory, long names).
#include "support/BinaryTest.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/stat.h>

namespace fs = std::filesystem;
using lightlab::test::Limits;
using lightlab::test::Result;
using lightlab::test::slurp;

namespace {

class HostileSecond : public lightlab::test::BinaryTest {
protected:
    void write(const std::string& name, const std::string& text) { std::ofstream(mDir / name, std::ios::binary) << text; }
    // A correct screenshot of the default scene, small (check is quicker on it).
    void screenshot(const std::string& name) {
        const Result r = lightlab({"render", "--width", "200", "--height", "150", "-o", name});
        ASSERT_EQ(r.status, 0) << r.err;
    }
    Result python(const std::vector<std::string>& args) {
        return lightlab::test::run("/usr/bin/python3", args, mDir);
    }
};

// One line, "lightlab: ...", and the newline.
void expectOneLine(const std::string& err) {
    ASSERT_FALSE(err.empty());
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(err.rfind("lightlab: ", 0), 0u) << err;
    EXPECT_LE(err.size(), 1001u) << err.substr(0, 200);
}

std::vector<nlohmann::json> jsonLines(const std::string& out) {
    std::vector<nlohmann::json> lines;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));  // throws on bad UTF-8
    return lines;
}

TEST_F(HostileSecond, DeepNestingIsOneLineWithItsPlaceNotACrash) {
    const std::string dotted = std::string("a") + [] {
        std::string s;
        for (int i = 0; i < 35000; ++i) s += ".a";
        return s;
    }() + " = 1\n";
    std::string header = "[", arrays = "x = ", inlineTables = "x = ";
    for (int i = 0; i < 3000; ++i) header += "a.", arrays += "[", inlineTables += "{a = ";
    header += "a]\n";
    arrays += std::string(3000, ']') + "\n";
    inlineTables += std::string("1") + std::string(3000, '}') + "\n";
    const std::vector<std::pair<std::string, std::string>> files{
        {"dotted.toml", std::string("# a comment first\nstage = \"diffuse\"\n") + dotted}, {"header.toml", header},
        {"arrays.toml", arrays}, {"inline.toml", inlineTables}};
    for (const auto& [name, text] : files) {
        write(name, text);
        for (const std::vector<std::string>& args :
             {std::vector<std::string>{"render", "--scene", name, "-o", "x.png"},
              std::vector<std::string>{"render", "--stage", "pisanka", "--pattern", name, "-o", "x.png"}}) {
            const Result r = lightlab(args);
            EXPECT_EQ(r.status, 2) << name << ": " << r.err;
            expectOneLine(r.err);
            EXPECT_NE(r.err.find(name + ":" + (name == "dotted.toml" ? "3:" : "1:")), std::string::npos) << r.err;  // the line
            EXPECT_NE(r.err.find("nested more than 32 levels"), std::string::npos) << r.err;                     // the limit
        }
    }
    // Under a small stack (ulimit -s 256 made 3,000 levels crash), through a shell.
    const Result small = lightlab::test::run("/bin/sh", {"-c", "ulimit -s 256 && exec \"$0\" render --scene header.toml -o x.png",
                                                         LIGHTLAB_BINARY}, mDir);
    EXPECT_EQ(small.status, 2) << small.err;
    EXPECT_NE(small.err.find("nested more than 32 levels"), std::string::npos) << small.err;
    // Nesting a file needs is read as before.
    write("fine.toml", "stage = \"lights\"\n[[light]]\ntype = \"point\"\nposition = [1, 2, 3]\ncolor = [1, 0.5, 0]\n");
    EXPECT_EQ(lightlab({"render", "--scene", "fine.toml", "-o", "x.png"}).status, 0);
    fs::remove(mDir / "x.png");
    EXPECT_FALSE(fs::exists(mDir / "x.png"));
}

TEST_F(HostileSecond, NoOutputIsWrittenOverAnInput) {
    screenshot("s.png");
    const std::string before = slurp(mDir / "s.png");
    // The screenshot itself, another spelling of it, a hard link and a symbolic link to it.
    fs::create_hard_link(mDir / "s.png", mDir / "hard.png");
    fs::create_symlink("s.png", mDir / "soft.png");
    for (const std::string out : {"s.png", "./s.png", "hard.png", "soft.png"}) {
        const Result r = lightlab({"check", "s.png", "-o", out});
        EXPECT_EQ(r.status, 2) << out << ": " << r.err;
        expectOneLine(r.err);
        EXPECT_NE(r.err.find("over the screenshot 's.png'"), std::string::npos) << r.err;
        EXPECT_EQ(r.out, "") << "nothing checked before the refusal";
    }
    EXPECT_EQ(slurp(mDir / "s.png"), before);
    // A name the folder of differences would make: a-check.png is a submission too.
    fs::create_directories(mDir / "ow");
    fs::copy_file(mDir / "s.png", mDir / "ow/a.png");
    fs::copy_file(mDir / "s.png", mDir / "ow/a-check.png");
    Result r = lightlab({"check", "ow/a.png", "ow/a-check.png", "-o", "ow"});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("the differences of 'ow/a.png'"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(mDir / "ow/a-check.png"), before);
    // The scene file: a hard link named .png, and --save-scene over it.
    write("scene.toml", "stage = \"specular\"\n");
    const std::string scene = slurp(mDir / "scene.toml");
    fs::create_hard_link(mDir / "scene.toml", mDir / "scene.png");
    r = lightlab({"render", "--scene", "scene.toml", "-o", "scene.png"});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("over the scene file (--scene) 'scene.toml'"), std::string::npos) << r.err;
    r = lightlab({"render", "--scene", "scene.toml", "--save-scene", "./scene.toml", "-o", "x.png"});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(slurp(mDir / "scene.toml"), scene);
    EXPECT_FALSE(fs::exists(mDir / "x.png")) << "refused before any work";
    // A pattern file read by export.
    write("p.toml", "background = \"#102030\"\n[[layer]]\ncolor = [1, 1, 1]\nmotifs = [ { kind = \"band\", s = 0.5, "
                    "width = 0.1 } ]\n");
    const std::string pattern = slurp(mDir / "p.toml");
    fs::create_hard_link(mDir / "p.toml", mDir / "p.obj");
    r = lightlab({"export", "--object", "pisanka", "--pattern", "p.toml", "-o", "p.obj"});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("over the pattern file"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(mDir / "p.toml"), pattern);
}

TEST_F(HostileSecond, SixteenBitScreenshotsAreReadAsAViewerShowsThem) {
    screenshot("s.png");
    const std::vector<std::vector<std::string>> kinds{{}, {"--alpha"}, {"--gama", "45455"}, {"--alpha", "--gama", "45455"},
                                                      {"--srgb"}, {"--iccp"}, {"--linear"}};
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        const std::string name = std::string("s16-") + std::to_string(i) + ".png";
        std::vector<std::string> args{LIGHTLAB_SOURCE_DIR "/tests/cli/png16.py", "s.png", name};
        args.insert(args.end(), kinds[i].begin(), kinds[i].end());
        const Result made = python(args);
        ASSERT_EQ(made.status, 0) << made.err;
        const Result r = lightlab({"check", name});
        EXPECT_EQ(r.status, 0) << name << " (" << (kinds[i].empty() ? "no gamma chunk" : kinds[i][0]) << "): " << r.out << r.err;
        EXPECT_NE(r.out.find(": right."), std::string::npos) << r.out;
    }
}

TEST_F(HostileSecond, OneBadFileInAClassIsARecordOfItsOwnAndTheOthersAreChecked) {
    screenshot("good.png");
    ASSERT_EQ(mkfifo((mDir / "fifo.png").c_str(), 0644), 0);
    fs::create_symlink("/dev/zero", mDir / "zero.png");
    fs::create_directories(mDir / "folder.png");
    write("text.png", "not a picture\n");
    const std::vector<std::pair<std::string, std::string>> bad{
        {"fifo.png", "it is a FIFO (named pipe), not a picture"}, {"/dev/zero", "it is a device, not a picture"},
        {"/dev/null", "it is a device, not a picture"},          {"zero.png", "it is a device, not a picture"},
        {"folder.png", "it is a folder, not a picture"},         {"missing.png", "there is no such file"},
        {"text.png", "it is neither a PNG nor a JPEG file"}};
    std::vector<std::string> args{"check", "--json"};
    for (const auto& [file, why] : bad) args.push_back(file);
    args.push_back("good.png");
    const Result r = lightlab(args, Limits{30});
    EXPECT_EQ(r.status, 2) << r.err;
    const std::vector<nlohmann::json> lines = jsonLines(r.out);
    ASSERT_EQ(lines.size(), bad.size() + 1) << r.out;
    for (std::size_t i = 0; i < bad.size(); ++i) {
        EXPECT_EQ(lines[i]["file"], bad[i].first);
        EXPECT_EQ(lines[i]["verdict"], "error");
        EXPECT_NE(lines[i]["message"].get<std::string>().find(bad[i].second), std::string::npos) << lines[i].dump();
        EXPECT_NE(r.err.find("check: cannot read '" + bad[i].first + "': " + bad[i].second), std::string::npos) << r.err;
    }
    EXPECT_EQ(lines.back()["file"], "good.png");
    EXPECT_EQ(lines.back()["verdict"], "correct");
}

TEST_F(HostileSecond, JsonIsValidUtf8EscapedAsTheText) {
    screenshot("s.png");
    const std::string csi = "a\xc2\x9b" "2J.png", invalid = "b\xff.png", quote = "c\"\\.png";
    for (const std::string& name : {csi, invalid, quote}) fs::copy_file(mDir / "s.png", mDir / name);
    const Result text = lightlab({"check", csi, invalid, quote});
    const Result json = lightlab({"check", "--json", csi, invalid, quote});
    ASSERT_EQ(json.status, 0) << json.err;
    const std::vector<nlohmann::json> lines = jsonLines(json.out);
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_EQ(lines[0]["file"], "a\\u009b2J.png");
    EXPECT_EQ(lines[1]["file"], "b\\xff.png");
    EXPECT_EQ(lines[2]["file"], "c\"\\\\.png");
    for (const nlohmann::json& line : lines)  // the same escaping as the words give
        EXPECT_NE(text.out.find(line["file"].get<std::string>() + ": right."), std::string::npos) << text.out;
}

TEST_F(HostileSecond, TheSameRulesForEveryOption) {
    // The last of a repeated option counts, in eggs as everywhere.
    Result r = lightlab({"eggs", "--sort", "name", "--sort", "length", "--format", "table", "--format", "csv"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.rfind("name,museum_name", 0), 0u) << r.out.substr(0, 100);
    EXPECT_EQ(lightlab({"eggs", "--sort", "length"}).out.substr(0, 2000),
              lightlab({"eggs", "--sort", "name", "--sort", "length"}).out.substr(0, 2000));
    r = lightlab({"eggs", "--search", "nothing-at-all", "--search", "uria"});
    EXPECT_EQ(r.status, 0) << r.err;
    // Empty values are refused, with the option and what it takes.
    for (const std::vector<std::string>& args : {std::vector<std::string>{"eggs", "--sort", ""}, {"eggs", "--format", ""},
                                                 {"eggs", "--plot", ""}, {"eggs", "--search", ""}, {"render", "--scene", ""},
                                                 {"render", "--compare", ""}, {"render", "--fps", ""}}) {
        r = lightlab(args);
        EXPECT_EQ(r.status, 2) << args[1] << ": " << r.err;
        expectOneLine(r.err);
        EXPECT_NE(r.err.find(args[1]), std::string::npos) << r.err;
    }
    // A flag's value is true or false, exactly.
    for (const std::string value : {"yes", "2", "TRUE", "", "-1", "1", "on"}) {
        r = lightlab({"render", std::string("--two-sided=") + value, "-o", "x.png"});
        EXPECT_EQ(r.status, 2) << value << ": " << r.err;
        EXPECT_NE(r.err.find("--two-sided takes true or false"), std::string::npos) << r.err;
    }
    screenshot("s.png");
    r = lightlab({"check", "s.png", "--json=false"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.find('{'), std::string::npos) << "--json=false prints words: " << r.out;
    EXPECT_EQ(lightlab({"check", "s.png", "--json=maybe"}).status, 2);
    EXPECT_FALSE(fs::exists(mDir / "x.png"));
    // Options that are dropped are said.
    r = lightlab({"render", "--object", "pisanka", "--egg-preset", "hen", "--egg-species", "Uria aalge", "-o", "x.png"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("note: --egg-preset changes nothing here: --egg-species"), std::string::npos) << r.err;
    r = lightlab({"render", "--compare", "width=100,200", "-o", "x.png"});
    EXPECT_NE(r.err.find("note: --compare width changes nothing here"), std::string::npos) << r.err;
    r = lightlab({"render", "--compare", "egg-species=Uria aalge|Gallus gallus", "-o", "x.png"});
    EXPECT_NE(r.err.find("note: --compare egg-species changes nothing here"), std::string::npos) << r.err;
    r = lightlab({"render", "--compare", "ambient=0.2,0.8", "-o", "x.png"});
    EXPECT_EQ(r.err.find("changes nothing"), std::string::npos) << r.err;
    // A key in another case gets its suggestion.
    write("upper.toml", "STAGE = \"diffuse\"\n");
    r = lightlab({"render", "--scene", "upper.toml", "-o", "x.png"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("did you mean 'stage'"), std::string::npos) << r.err;
    EXPECT_NE(lightlab({"render", "--STAGE", "diffuse"}).err.find("did you mean --stage"), std::string::npos);
}

TEST_F(HostileSecond, MessagesNameTheTrueCause) {
    for (const std::vector<std::string>& args : {std::vector<std::string>{"render", "-o", "/proc/x.png"},
                                                 {"render", "--save-scene", "/proc/s.toml", "-o", "x.png"}}) {
        const Result r = lightlab(args);
        EXPECT_NE(r.status, 0);
        EXPECT_NE(r.err.find("the folder '/proc' takes no new files"), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("does not exist"), std::string::npos) << r.err;
    }
    // A GIF cut by the file-size limit names the limit, as PNG and WebP do.
    const Result r = lightlab({"render", "--stage", "pisanka", "--turntable", "4", "-o", "t.gif"}, Limits{120, RLIM_INFINITY, 20000});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("file-size limit (ulimit -f)"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(mDir / "t.gif"));
}

TEST_F(HostileSecond, AnOutputThatIsALinkIsWrittenThrough) {
    fs::create_directories(mDir / "real");
    fs::create_symlink("real/picture.png", mDir / "link.png");  // dangling until written
    Result r = lightlab({"render", "--width", "64", "--height", "48", "-o", "link.png"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(mDir / "link.png"));
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(mDir / "real/picture.png")));
    const std::string first = slurp(mDir / "real/picture.png");
    r = lightlab({"render", "--width", "80", "--height", "48", "-o", "link.png"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(mDir / "link.png")) << "the link stays a link";
    EXPECT_NE(slurp(mDir / "real/picture.png"), first) << "its target was written";
}

TEST_F(HostileSecond, WorkIsBoundedBeforeItStarts) {
    // A blank picture and a dot on one: turned away before pictures of their size are drawn.
    Result made = python({"-c", "from PIL import Image\n"
                                "Image.new('RGB', (4096, 4096)).save('blank.png')\n"
                                "im = Image.new('RGB', (4096, 4096)); im.putpixel((2000, 2000), (255, 255, 255)); im.save('dot.png')\n"});
    ASSERT_EQ(made.status, 0) << made.err;
    Result r = lightlab({"check", "blank.png", "dot.png", "--json"}, Limits{60});
    EXPECT_EQ(r.status, 1) << r.err;
    const std::vector<nlohmann::json> lines = jsonLines(r.out);
    ASSERT_EQ(lines.size(), 2u) << r.out;
    EXPECT_NE(lines[0]["message"].get<std::string>().find("nothing is drawn"), std::string::npos) << lines[0].dump();
    EXPECT_NE(lines[1]["message"].get<std::string>().find("draws almost nothing"), std::string::npos) << lines[1].dump();
    const std::size_t drawnAt = r.err.rfind(" pictures drawn");
    ASSERT_NE(drawnAt, std::string::npos) << r.err;
    const std::size_t from = r.err.rfind('(', drawnAt) + 1;
    EXPECT_LE(std::stoi(r.err.substr(from, drawnAt - from)), 17) << "small pictures only, one a hypothesis: " << r.err;
    // A turntable that cannot fit: refused before its first frame, with what to do.
    r = lightlab({"render", "--turntable", "720", "--width", "8192", "--height", "8192", "-o", "o.gif"}, Limits{20});
    EXPECT_EQ(r.status, 1) << r.err;
    expectOneLine(r.err);
    EXPECT_NE(r.err.find("out of memory: 720 frames of 8192 x 8192 into a GIF need about"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("or write .webp"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(mDir / "o.gif"));
    // Long names: refused by their length, not searched character by character.
    const std::string longName(100000, 'x');
    r = lightlab({"render", "--egg-species", longName, "-o", "x.png"}, Limits{10});
    EXPECT_EQ(r.status, 2) << r.err.substr(0, 300);
    EXPECT_NE(r.err.find("at most 100 characters"), std::string::npos) << r.err.substr(0, 300);
    write("long.toml", std::string("object = \"pisanka\"\negg-species = \"") + std::string(1000000 - 100, 'y') + "\"\n");
    r = lightlab({"render", "--scene", "long.toml", "-o", "x.png"}, Limits{10});
    EXPECT_EQ(r.status, 2) << r.err.substr(0, 300);
    r = lightlab({"eggs", "--search", longName}, Limits{10});
    EXPECT_EQ(r.status, 1) << r.err.substr(0, 300);
    EXPECT_NE(r.err.find("no species of the table matches"), std::string::npos) << r.err.substr(0, 300);
    EXPECT_FALSE(fs::exists(mDir / "x.png"));
}

}  // namespace
