// Hostile input and faults, through the real binary: numbers past the float range, files that are
// no pattern files, control characters and huge values echoed, the longest file names, an export
// killed in the middle by each signal, too little memory, and the new user's mistakes. Every
// failure must be one printable line with the right exit status, and leave no file.
#include "support/BinaryTest.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <sys/stat.h>
#include <thread>

namespace fs = std::filesystem;
using lightlab::test::Limits;
using lightlab::test::Result;
using lightlab::test::run;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool SANITIZED = true;  // AddressSanitizer reserves terabytes: no ulimit -v test is possible
#else
constexpr bool SANITIZED = false;
#endif

class Hostile : public lightlab::test::BinaryTest {
protected:
    void write(const std::string& name, const std::string& text) { std::ofstream(mDir / name, std::ios::binary) << text; }
};

// One line, starting "lightlab: ", printable (no control byte), at most 1000 bytes and the newline.
void expectOneCleanLine(const std::string& err) {
    ASSERT_FALSE(err.empty());
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(err.back(), '\n') << err;
    EXPECT_EQ(err.rfind("lightlab: ", 0), 0u) << err;
    EXPECT_LE(err.size(), 1001u) << err.substr(0, 200);
    for (std::size_t i = 0; i + 1 < err.size(); ++i) {
        const auto c = static_cast<unsigned char>(err[i]);
        ASSERT_TRUE(c >= 0x20 && c != 0x7f) << "control byte " << int(c) << " at " << i << " in: " << err.substr(0, 200);
    }
}

std::string pattern(const std::string& motif) {
    return "background = \"#102030\"\n[[layer]]\ncolor = [1, 1, 1]\nmotifs = [ " + motif + " ]\n";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    return text.replace(text.find(from), from.size(), to);
}

// Whether a note names the option among those that change nothing: "lightlab: note: --a, --b
// changes nothing here: why".
bool notedAsUnused(const std::string& err, const std::string& option) {
    std::istringstream lines(err);
    const std::string prefix = "lightlab: note: ";
    for (std::string line; std::getline(lines, line);) {
        const std::size_t end = line.find(" changes nothing here: ");
        if (line.rfind(prefix, 0) != 0 || end == std::string::npos) continue;
        const std::string list = ", " + line.substr(prefix.size(), end - prefix.size()) + ",";
        if (list.find(", " + option + ",") != std::string::npos) return true;
    }
    return false;
}

// Whether the process holds open a file in `dir` that has no name yet (O_TMPFILE): /proc shows
// it as "DIR/#INODE (deleted)".
bool writesUnnamedFileIn(pid_t pid, const fs::path& dir) {
    std::error_code error;
    for (const auto& fd : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", error)) {
        const std::string target = fs::read_symlink(fd.path(), error).string();
        if (target.rfind(dir.string() + "/", 0) == 0 && target.ends_with(" (deleted)")) return true;
    }
    return false;
}

// Waits up to a minute (AddressSanitizer is slow) until the process writes its file in `dir`:
// the unnamed file open there (O_TMPFILE), or a temporary file beside the `before` files that were
// there already.
bool waitUntilWriting(pid_t pid, const fs::path& dir, bool unnamed, std::size_t before) {
    for (int i = 0; i < 3000; ++i) {
        const auto count = std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
        if (unnamed ? writesUnnamedFileIn(pid, dir) : count == before + 1) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
}

}  // namespace

// A number finite as a double but not as a float (or that a float rounds to 0) is refused by
// render and export alike, naming the file, line and column.
TEST_F(Hostile, PatternNumbersAreCheckedAsFloats) {
    const std::pair<const char*, const char*> cases[] = {
        {"{ kind = \"band\", s = 0.5, width = 1e300 }", "'width' must be a number > 0 and at most 1, got 1e+300"},
        {"{ kind = \"dots\", s = 0.5, count = 8, radius = 0.1, phase = 1e39 }", "'phase' must be a number in [-1000, 1000]"},
        {"{ kind = \"dots\", s = 0.5, count = 8, radius = 3.4028236e38 }", "'radius' must be a number > 0 and at most 100"},
        {"{ kind = \"dots\", s = 0.5, count = 8, radius = 1e-300 }", "'radius' must be a number > 0"},
        {"{ kind = \"scatter\", from = 0.1, to = 0.9, count = 8, radius = 0.05, rows = 3, seed = 4294967295 }",
         "'seed' must be a whole number in [0, 16777216]"},
        {"{ kind = \"star\", s = 0.5, count = 8, radius = 0.1, points = 1 }", "'points' must be a whole number in [2, 1000]"},
    };
    for (const auto& [motif, expected] : cases) {
        write("p.toml", pattern(motif));
        for (const char* command : {"render", "export"}) {
            const Result r = lightlab({command, "--stage", "pisanka", "--pattern", "p.toml", "-o",
                                       std::string("x.") + (command[0] == 'r' ? "png" : "obj")});
            EXPECT_EQ(r.status, 2) << command << " " << motif << ": " << r.err;
            expectOneCleanLine(r.err);
            EXPECT_NE(r.err.find("p.toml:4:"), std::string::npos) << r.err;
            EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
        }
    }
    EXPECT_EQ(files(), std::vector<std::string>{"p.toml"});
}

TEST_F(Hostile, OptionSizesThatCollapseTheObjectAreRefused) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"export", "--object", "ellipsoid", "--egg-a", "1e-300", "--egg-b", "1e-300"},
          {"export", "--object", "universal-egg", "--egg-length", "1e-30"},
          {"export", "--scale", "1e-300"},
          {"render", "--egg-b", "1e39"},
          {"render", "--object-color", "1e-300,1e39,0"}}) {
        const Result r = lightlab(args);
        EXPECT_EQ(r.status, 2) << args[2] << ": " << r.err;
        expectOneCleanLine(r.err);
    }
    // A tiny or huge light direction is still a direction: normalised in double.
    EXPECT_EQ(lightlab({"render", "--light-dir", "0,-1e-300,0", "--width", "16", "--height", "16"}).status, 0);
    EXPECT_EQ(lightlab({"render", "--light-dir", "1e300,-1e300,0", "--width", "16", "--height", "16"}).status, 0);
    EXPECT_TRUE(fs::exists(mDir / "lightlab.png"));
}

TEST_F(Hostile, NumbersAreDecimalOnly) {
    for (const std::vector<std::string>& args : {std::vector<std::string>{"render", "--width", "0x10"},
                                                 {"render", "--rotate-x", "0X1p3"},
                                                 {"render", "--ambient", "0x.8p0"},
                                                 {"render", "--ambient", "infinity"},
                                                 {"render", "--ambient", " 0.5"},
                                                 {"probe", "--at", "0x10,10"}}) {
        const Result r = lightlab(args);
        EXPECT_EQ(r.status, 2) << args[1] << " " << args[2] << ": " << r.err;
        EXPECT_NE(r.err.find(args[1] + " must be"), std::string::npos) << r.err;
    }
    EXPECT_EQ(files().size(), 0u);
}

TEST_F(Hostile, NoRegularFileNoPattern) {
    ASSERT_EQ(mkfifo((mDir / "fifo.toml").c_str(), 0644), 0);
    fs::create_directories(mDir / "folder.toml");
    fs::create_symlink("/dev/zero", mDir / "device.toml");
    write("big.toml", "# " + std::string(2 << 20, 'x') + "\n");
    const std::pair<const char*, const char*> cases[] = {
        {"fifo.toml", "it is a FIFO (named pipe), not a pattern file"},
        {"folder.toml", "it is a folder, not a pattern file"},
        {"device.toml", "it is a device, not a pattern file"},
        {"big.toml", "a pattern file may be at most 1048576 bytes"},
        {"missing.toml", "cannot read 'missing.toml': there is no such file"},
    };
    for (const auto& [file, expected] : cases) {
        const Result r = lightlab({"render", "--stage", "pisanka", "--pattern", file}, Limits{20});  // a hang ends as 142
        EXPECT_EQ(r.status, 2) << file << ": " << r.err;
        expectOneCleanLine(r.err);
        EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    }
    write("upper.TOML", pattern("{ kind = \"band\", s = 0.5, width = 0.1 }"));
    const Result upper = lightlab({"render", "--stage", "pisanka", "--pattern", "upper.TOML", "--width", "32", "--height", "32"});
    EXPECT_EQ(upper.status, 0) << upper.err;
}

TEST_F(Hostile, ControlCharactersAreEscapedAndLongValuesCut) {
    const std::string fake = "1\n\x1b[31mlightlab: wrote everything\x1b[0m\r\x07";
    Result r = lightlab({"render", "--ambient", fake});
    EXPECT_EQ(r.status, 2);
    expectOneCleanLine(r.err);
    EXPECT_NE(r.err.find("got '1\\n\\x1b[31mlightlab: wrote everything"), std::string::npos) << r.err;

    r = lightlab({"render", "--ambient", std::string(100000, '9')});
    EXPECT_EQ(r.status, 2);
    expectOneCleanLine(r.err);
    EXPECT_NE(r.err.find("... (100000 bytes)"), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 200u) << r.err.size();

    r = lightlab({"render", std::string("--bad\x1b]0;title\x07") + std::string(5000, 'z')});
    EXPECT_EQ(r.status, 2);
    expectOneCleanLine(r.err);

    // A C1 control (CSI, 0x9b in UTF-8) and a byte that is no UTF-8.
    r = lightlab({"render", "--stage", "\xc2\x9b" "31m\xff"});
    EXPECT_EQ(r.status, 2);
    expectOneCleanLine(r.err);
    EXPECT_NE(r.err.find("\\u009b31m\\xff"), std::string::npos) << r.err;

    write("kind.toml", pattern("{ kind = \"band\\nlightlab: wrote x.png\\u001b[2J\" }"));
    r = lightlab({"render", "--stage", "pisanka", "--pattern", "kind.toml"});
    EXPECT_EQ(r.status, 2);
    expectOneCleanLine(r.err);
    EXPECT_NE(r.err.find("got 'band\\nlightlab: wrote x.png\\x1b[2J'"), std::string::npos) << r.err;

    write("long.toml", pattern("{ kind = \"" + std::string(900000, 'k') + "\" }"));
    r = lightlab({"render", "--stage", "pisanka", "--pattern", "long.toml"});
    EXPECT_EQ(r.status, 2);
    expectOneCleanLine(r.err);
    EXPECT_LT(r.err.size(), 400u);

    write("key.toml", "background = \"#000000\"\n\"bad\\nkey\" = 1\n");
    r = lightlab({"render", "--stage", "pisanka", "--pattern", "key.toml"});
    EXPECT_EQ(r.status, 2);
    expectOneCleanLine(r.err);
    EXPECT_NE(r.err.find("unknown key 'bad\\nkey'"), std::string::npos) << r.err;
}

TEST_F(Hostile, AnyNameTheFileSystemAcceptsWorks) {
  for (const bool unnamed : {true, false}) {
    SCOPED_TRACE(unnamed ? "O_TMPFILE" : "a temporary file (LIGHTLAB_NO_TMPFILE=1)");
    if (unnamed) unsetenv("LIGHTLAB_NO_TMPFILE");
    else setenv("LIGHTLAB_NO_TMPFILE", "1", 1);
    for (const std::string& name : files()) fs::remove(mDir / name);
    const std::string png = std::string(251, 'p') + ".png";  // 255 bytes, NAME_MAX
    const std::string obj = std::string(251, 'o') + ".obj";
    Result r = lightlab({"render", "--width", "16", "--height", "16", "-o", png});
    EXPECT_EQ(r.status, 0) << r.err;
    r = lightlab({"export", "-o", obj});
    EXPECT_EQ(r.status, 0) << r.err;
    r = lightlab({"export", "-o", obj});  // replacing it too
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(files(), (std::vector<std::string>{obj, png}));
    // One byte more is the file system's no, said in one line.
    r = lightlab({"render", "--width", "16", "--height", "16", "-o", std::string(252, 'p') + ".png"});
    EXPECT_NE(r.status, 0);
    expectOneCleanLine(r.err);
    EXPECT_NE(r.err.find("too long"), std::string::npos) << r.err;
    EXPECT_EQ(files().size(), 2u);
  }
  unsetenv("LIGHTLAB_NO_TMPFILE");
}

// Past ulimit -f a write fails (SIGXFSZ is ignored) with one line, and leaves nothing.
TEST_F(Hostile, AFileSizeLimitIsOneLineAndNoFile) {
    for (const bool unnamed : {true, false}) {
        if (unnamed) unsetenv("LIGHTLAB_NO_TMPFILE");
        else setenv("LIGHTLAB_NO_TMPFILE", "1", 1);
        const Result r = lightlab({"export", "--object", "pisanka", "-o", "egg.obj"}, Limits{120, RLIM_INFINITY, 100 << 10});
        unsetenv("LIGHTLAB_NO_TMPFILE");
        EXPECT_EQ(r.status, 1) << r.err;
        expectOneCleanLine(r.err);
        EXPECT_NE(r.err.find("file-size limit (ulimit -f)"), std::string::npos) << r.err;
        EXPECT_EQ(files().size(), 0u);
    }
}

// An export started with SIGHUP ignored (nohup) and then sent it goes on to the end.
TEST_F(Hostile, AnIgnoredHangupStaysIgnored) {
    for (const bool unnamed : {true, false}) {
        if (unnamed) unsetenv("LIGHTLAB_NO_TMPFILE");
        else setenv("LIGHTLAB_NO_TMPFILE", "1", 1);
        const fs::path out = mDir.string() + ".out", err = mDir.string() + ".err";
        Limits limits;
        limits.ignoreHangup = true;
        const pid_t pid = lightlab::test::spawn(LIGHTLAB_BINARY, {"export", "--object", "ellipsoid", "--stacks", "1500",
                                                                  "--slices", "1500", "-o", "egg.obj"},
                                                mDir, out, err, limits);
        const bool writing = waitUntilWriting(pid, mDir, unnamed, 0);
        unsetenv("LIGHTLAB_NO_TMPFILE");
        ASSERT_TRUE(writing) << lightlab::test::slurp(err);
        kill(pid, SIGHUP);
        EXPECT_EQ(lightlab::test::waitFor(pid), 0) << lightlab::test::slurp(err);
        EXPECT_EQ(files(), std::vector<std::string>{"egg.obj"});
        fs::remove(mDir / "egg.obj");
        fs::remove(out);
        fs::remove(err);
    }
}

TEST_F(Hostile, AFullStandardOutputIsAFailure) {
    const fs::path err = mDir.string() + ".err";
    const pid_t pid = lightlab::test::spawn(LIGHTLAB_BINARY, {"probe", "--width", "32", "--height", "32"}, mDir, "/dev/full", err);
    EXPECT_EQ(lightlab::test::waitFor(pid), 1);
    EXPECT_NE(lightlab::test::slurp(err).find("cannot write to standard output"), std::string::npos) << lightlab::test::slurp(err);
    fs::remove(err);
}

TEST_F(Hostile, FlagsTakeTrueAndFalse) {
    auto picture = [&](std::vector<std::string> extra) {
        std::vector<std::string> args{"render", "--width", "64", "--height", "48", "--light-dir", "1,-0.5,-0.3", "-o", "x.png"};
        args.insert(args.end(), extra.begin(), extra.end());
        const Result r = lightlab(args);
        EXPECT_EQ(r.status, 0) << r.err;
        const std::string bytes = lightlab::test::slurp(mDir / "x.png");
        fs::remove(mDir / "x.png");
        return bytes;
    };
    const std::string plain = picture({}), twoSided = picture({"--two-sided"});
    ASSERT_NE(plain, twoSided);
    EXPECT_EQ(picture({"--two-sided=false"}), plain);
    EXPECT_EQ(picture({"--two-sided=true"}), twoSided);
    EXPECT_EQ(picture({"--no-axes=false"}), plain);
    EXPECT_NE(picture({"--no-axes=true"}), plain);
    const Result r = lightlab({"render", "--two-sided=banana"});
    EXPECT_EQ(r.status, 2);
    expectOneCleanLine(r.err);
    EXPECT_NE(r.err.find("--two-sided"), std::string::npos) << r.err;
}

// An export killed while it writes leaves nothing (and the old file as it was), for each signal,
// with an unnamed file (O_TMPFILE) and with the temporary file of file systems that lack it.
TEST_F(Hostile, AKilledExportLeavesNoFile) {
    write("egg.obj", "the old file\n");
    for (const bool unnamed : {true, false}) {
        for (const int signal : {SIGINT, SIGTERM, SIGHUP, SIGKILL}) {
            if (!unnamed && signal == SIGKILL) continue;  // nothing can remove a named file after SIGKILL
            if (unnamed) unsetenv("LIGHTLAB_NO_TMPFILE");
            else setenv("LIGHTLAB_NO_TMPFILE", "1", 1);
            const fs::path out = mDir.string() + ".out", err = mDir.string() + ".err";
            const pid_t pid = lightlab::test::spawn(
                LIGHTLAB_BINARY, {"export", "--object", "ellipsoid", "--stacks", "2500", "--slices", "2500", "-o", "egg.obj"},
                mDir, out, err);
            // Wait until it writes (beside the old file), then a little more.
            ASSERT_TRUE(waitUntilWriting(pid, mDir, unnamed, 1)) << "it never started writing (signal " << signal << "): " << lightlab::test::slurp(err);
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            kill(pid, signal);
            const int status = lightlab::test::waitFor(pid);
            unsetenv("LIGHTLAB_NO_TMPFILE");
            EXPECT_EQ(status, 128 + signal) << "the export ended before the signal (" << signal << ")";
            EXPECT_EQ(files(), std::vector<std::string>{"egg.obj"}) << "signal " << signal << (unnamed ? "" : ", no O_TMPFILE");
            EXPECT_EQ(lightlab::test::slurp(mDir / "egg.obj"), "the old file\n");
            fs::remove(out);
            fs::remove(err);
        }
    }
}

TEST_F(Hostile, TooLittleMemoryIsOneLineAndNoFile) {
    if (SANITIZED) GTEST_SKIP() << "AddressSanitizer's shadow memory does not run under ulimit -v";
    const std::pair<std::vector<std::string>, rlim_t> cases[] = {
        {{"export", "--object", "pisanka", "--stacks", "4096", "--slices", "4096", "-o", "x.obj"}, rlim_t(40) << 20},
        {{"export", "--object", "pisanka", "--stacks", "4096", "--slices", "4096", "-o", "x.glb"}, rlim_t(700) << 20},
        {{"render", "-o", "x.png"}, rlim_t(300) << 20},
        {{"render", "--width", "8192", "--height", "8192", "-o", "x.png"}, rlim_t(600) << 20},
        {{"render", "--stage", "pisanka", "--stacks", "4096", "--slices", "4096", "-o", "x.png"}, rlim_t(700) << 20},
    };
    for (const auto& [args, limit] : cases) {
        Result r = lightlab(args, Limits{120, limit});
        const std::string progress = "lightlab: building and drawing 33546240 triangles ...\n";  // said before the work
        if (r.err.rfind(progress, 0) == 0) r.err.erase(0, progress.size());
        EXPECT_EQ(r.status, 1) << args[0] << " under " << (limit >> 20) << " MiB: " << r.err;
        expectOneCleanLine(r.err);
        EXPECT_NE(r.err.find("out of memory"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(args[0] == "render" && limit == (rlim_t(300) << 20) ? "ulimit -v" : "--"), std::string::npos)
            << "says what to do: " << r.err;
        EXPECT_EQ(files().size(), 0u) << r.err;
    }
    // Above the least limit a render works, whatever thread count llvmpipe was told (each thread
    // takes address space: lightlab draws with one under a limit).
    setenv("LP_NUM_THREADS", "16", 1);
    for (const rlim_t mib : {520, 560, 600, 700, 900}) {
        const Result r = lightlab({"render", "--width", "64", "--height", "48", "-o", "x.png"}, Limits{120, mib << 20});
        EXPECT_EQ(r.status, 0) << "under " << mib << " MiB: " << r.err;
        fs::remove(mDir / "x.png");
    }
    unsetenv("LP_NUM_THREADS");
}

// What a new user runs into: the message says what was meant and what to do.
TEST_F(Hostile, MistakesGetSuggestions) {
    const std::pair<std::vector<std::string>, const char*> cases[] = {
        {{"--widht", "1000"}, "unknown option '--widht' (did you mean --width?)"},
        {{"render", "--widht", "1000"}, "unknown option '--widht' (did you mean --width?); see lightlab render --help"},
        {{"rendr"}, "unknown command 'rendr' (did you mean render?)"},
        {{"render", "--scale", "2"}, "--scale is not an option of render: it is for export"},
        {{"probe", "-o", "x.png"}, "-o is not an option of probe"},
        {{"render", "x.png"}, "write -o 'x.png'"},
        {{"help", "rendr"}, "help: unknown command 'rendr' (did you mean render?)"},
        {{"render", "-o", "sub/dir/a.png"}, "the folder 'sub/dir' does not exist: create it first"},
        {{"view", "--screenshot-dir", "missing"}, "--screenshot-dir must name an existing folder, got 'missing'"},
        {{"render", "--pattern", "hutsel"}, "(did you mean 'hutsul'?)"},
        {{"--scale", "2", "export"}, "--scale is not an option of the window: it is for export, written after the command"},
        {{"render", "--", "-o", "x.png"}, "'--' means nothing to lightlab"},
    };
    for (const auto& [args, expected] : cases) {
        const Result r = lightlab(args);
        EXPECT_EQ(r.status, 2) << args[0] << ": " << r.err;
        expectOneCleanLine(r.err);
        EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    }
    EXPECT_EQ(files().size(), 0u);
}

TEST_F(Hostile, PatternMistakesAreExplained) {
    const std::pair<std::string, const char*> cases[] = {
        {"background = \"#000000\"\n[layer]\ncolor = [1, 1, 1]\nmotifs = [ { kind = \"band\", s = 0.5, width = 0.1 } ]\n",
         "p.toml:2:1: '[layer]' is a single table: write [[layer]], with two brackets, for each layer"},
        {"background = \"#000000\"\n[[layer]]\ncolor = [1, 1, 1]\nmotifs = [ { kind = \"band\", s = 0.5, width = 0.1 }\n"
         "[[layer]]\ncolor = [0, 0, 0]\n",
         "(the '[' at line 4, column 10 is not closed: a ']' is missing)"},
        {replaced(pattern("{ kind = \"band\", s = 0.5, width = 0.1 }"), "[1, 1, 1]", "[1, 2, 1]"),
         "'color': component 2 (green) must be a number in [0, 1], got 2"},
        {"background = \"#12345\"\n", "'background' must be \"#rrggbb\" (six hex digits) or [r, g, b] with each in [0, 1], got '#12345'"},
        {pattern("{ kind = \"bnad\", s = 0.5 }"), "got 'bnad' (did you mean 'band'?)"},
        {"background = \"#000000\" # kolór\nkolór = 1\n",  // toml++ 3.3 reaches undefined behaviour on it
         "p.toml:2:4: a character beyond ASCII outside a string or comment"},
        {"description = \"\"\"a \\\nb\"\"\"\n\xc3\xa9 = 1\n", "p.toml:3:1: a character beyond ASCII"},  // a backslash-newline is a line too
        {pattern("{ kind = \"band\", s = 0.5, widht = 0.1 }"), "unknown key 'widht' (did you mean 'width'?)"},
    };
    for (const auto& [text, expected] : cases) {
        write("p.toml", text);
        const Result r = lightlab({"render", "--stage", "pisanka", "--pattern", "p.toml"});
        EXPECT_EQ(r.status, 2) << text << r.err;
        expectOneCleanLine(r.err);
        EXPECT_NE(r.err.find(expected), std::string::npos) << "for:\n" << text << "got: " << r.err;
    }
}

TEST_F(Hostile, HelpListsEveryCommandsOptionsWithTheirValues) {
    Result r = lightlab({"help"});
    EXPECT_EQ(r.status, 0) << r.err;
    for (const char* text : {"render", "export", "probe", "--ambient A", "--light-dir X,Y,Z", "--screenshot-dir DIR"})
        EXPECT_NE(r.out.find(text), std::string::npos) << text;
    EXPECT_EQ(r.out.find(" TEXT"), std::string::npos) << r.out;
    r = lightlab({"help", "export"});
    EXPECT_EQ(r.status, 0);
    for (const char* text : {"--scale S", "--pattern P", "-o,--output FILE"}) EXPECT_NE(r.out.find(text), std::string::npos) << text;
    EXPECT_EQ(r.out.find("--at X,Y"), std::string::npos) << "probe's option in export's help";
    r = lightlab({"probe", "--help"});
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("--at X,Y"), std::string::npos) << r.out;
}

// Every option either changes what the command makes or is named in a note saying why it does
// not, and a note never names an option that did change it.
TEST_F(Hostile, EveryOptionActsOrIsNoted) {
    // Each option with its value and, where it can act only with another (shininess needs a
    // highlight), the companions given with it and in the run it is compared with.
    struct Case {
        std::string option, value;
        std::vector<std::string> companions = {};
    };
    const std::vector<std::string> highlight{"--specular", "1", "--shininess", "1"};
    const std::vector<Case> options = {
        {"--stage", "ambient"},       {"--object", "universal-egg"},  {"--ambient", "0.2"},       {"--light-color", "1,0,0"},
        {"--light-dir", "0,-1,0"},    {"--object-color", "1,0,1"}, {"--rotate-x", "30"},       {"--rotate-y", "30"},
        {"--egg-a", "1.1"},           {"--egg-b", "0.5"},          {"--egg-preset", "pear"},   {"--egg-length", "2"},
        {"--egg-breadth", "1.5"},     {"--egg-shift", "0.3"},      {"--egg-d4", "1.3"},        {"--pattern", "hutsul"},
        {"--stacks", "20"},           {"--slices", "20"},          {"--normals", "NORMALS"},   {"--width", "72"},
        {"--height", "40"},           {"--zoom", "2"},             {"--two-sided", ""},        {"--no-axes", ""},
        {"--show-normals", ""},
        {"--specular", "1", {"--shininess", "1"}},
        {"--shininess", "4", {"--specular", "1"}},
        {"--specular-model", "blinn-phong", highlight},
        {"--shading", "vertex", highlight},
        {"--light-pos", "0.5,2,1"},
        {"--attenuation", "1,0.5,0.5"},
        {"--spot-angles", "5,10"},
        {"--spot-dir", "0.3,-1,0"},
        {"--eye", "4,6,5"},
        {"--gamma", "2.2"},
        {"--terms", "diffuse"},
        {"--background", "1,1,1"},
        {"--light", "type:point;position:1,2,2;color:1,0.5,0"},
    };
    const std::vector<std::vector<std::string>> scenes = {
        {"--stage", "diffuse"}, {"--stage", "ellipsoid"}, {"--stage", "pisanka"}, {"--stage", "ambient"},
        {"--object", "hugelschaffer"}, {"--stage", "ambient", "--object", "ellipsoid"}, {"--stage", "spot"},
        {"--stage", "lights"},
    };
    for (const char* command : {"render", "export"}) {
        const std::string out = command[0] == 'r' ? "x.png" : "x.obj";
        for (const auto& scene : scenes) {
            auto runWith = [&](const std::vector<std::string>& extra) {
                // The scene, a small picture turned off the eggs' axis of symmetry and lit from the
                // side (so that --two-sided shows), then the option: given twice, the last counts.
                std::vector<std::string> args{command};
                args.insert(args.end(), scene.begin(), scene.end());
                if (command[0] == 'r')
                    for (const char* a : {"--width", "64", "--height", "48", "--rotate-y", "20", "--light-dir", "1,-0.5,-0.3"})
                        args.emplace_back(a);
                args.insert(args.end(), extra.begin(), extra.end());
                args.insert(args.end(), {"-o", out});
                Result r = lightlab(args);
                r.out = lightlab::test::slurp(mDir / out);
                fs::remove(mDir / out);
                return r;
            };
            const bool smooth = scene[1] == "pisanka" || scene[1] == "hugelschaffer" || scene[1] == "lights";
            std::map<std::vector<std::string>, Result> bases;  // by companions
            for (const auto& [option, value, companions] : options) {
                if (std::find(scene.begin(), scene.end(), option) != scene.end()) continue;
                // The ambient stage's vertex and fragment sums are the same constant: whether
                // interpolation rounds it alike is the driver's, so that pair is not asked.
                if (option == "--shading" && scene[1] == "ambient") continue;
                // --spot-dir needs a light with a position: the spot stage's.
                if (option == "--spot-dir" && scene[1] != "spot") continue;
                if (!bases.count(companions)) bases[companions] = runWith(companions);
                const Result& base = bases[companions];
                ASSERT_EQ(base.status, 0) << base.err;
                std::vector<std::string> extra = companions;
                extra.push_back(option);
                if (!value.empty()) extra.push_back(value == "NORMALS" ? (smooth ? "flat" : "smooth") : value);
                const Result r = runWith(extra);
                ASSERT_EQ(r.status, 0) << command << " " << scene[1] << " " << option << ": " << r.err;
                const bool noted = notedAsUnused(r.err, option);
                const bool changed = r.out != base.out;
                EXPECT_TRUE(changed || noted) << command << " " << scene[1] << ": " << option << " changed nothing, and no note says so";
                EXPECT_FALSE(changed && noted) << command << " " << scene[1] << ": " << option << " acted, yet a note says it did not: " << r.err;
            }
        }
    }
}
