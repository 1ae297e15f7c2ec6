// libFuzzer target: the command-line parser. The input is the arguments after "lightlab",
// separated by NUL bytes (at most MAX_ARGS of them; the rest is dropped).
//   - a UsageError is the expected end of a bad command line: its message must be one printable
//     line of at most 1000 bytes (FuzzCheck.h);
//   - the notes it returns (CommandLine::notes), and whatever it writes to std::cerr, must be one
//     printable line each (std::cerr lines starting "lightlab: "); std::cout (--help, --version)
//     is captured and dropped;
//   - an accepted command line must hold a scene the program can use: numbers finite (as the
//     floats they become, positive lengths not rounded to zero), within the documented ranges;
//   - without a command, the options are the window's: the same arguments after "view" must give
//     the same scene (the README: "lightlab (or lightlab view) opens it");
//   - a call that takes more than HANG_SECONDS is a hang (a FIFO opened for reading blocks
//     forever): a watchdog thread aborts it. libFuzzer's own -timeout cannot see such a hang,
//     because its SIGALRM interrupts the blocking open() (EINTR, "cannot read"), so SIGALRM is
//     held back while the parser runs and libFuzzer checks the time after the call instead;
//   - any other exception escapes and is a crash.
// --pattern reads files: LLVMFuzzerInitialize makes a few awkward ones at fixed paths (FIXTURES)
// so that inputs in the corpus can name them: a directory, a FIFO, a file over 1 MB, an empty
// file, a dangling symbolic link and a valid pattern, each named *.toml.
#include "FuzzCheck.h"
#include "app/Options.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <glm/geometric.hpp>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <set>
#include <string>
#include <thread>
#include <vector>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

using namespace lightlab;

constexpr std::size_t MAX_ARGS = 64;
constexpr const char* FIXTURES = "/tmp/lightlab-fuzz-fixtures";
constexpr int HANG_SECONDS = 5;

const char* const VALID_PATTERN = R"(name = "ok"
background = "#1a1a1a"
[[layer]]
color = "#f4efe2"
motifs = [ { kind = "band", s = 0.5, width = 0.02 } ]
)";

void makeFixtures() {
    const std::string dir = FIXTURES;
    if (::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) {
        std::fprintf(stderr, "lightlab fuzz: cannot make %s: %s (fixtures left out)\n", dir.c_str(), std::strerror(errno));
        return;
    }
    ::mkdir((dir + "/dir.toml").c_str(), 0755);
    ::mkfifo((dir + "/fifo.toml").c_str(), 0644);
    ::symlink((dir + "/nowhere/missing.toml").c_str(), (dir + "/dangling.toml").c_str());
    std::ofstream(dir + "/empty.toml", std::ios::binary | std::ios::trunc);
    std::ofstream(dir + "/ok.toml", std::ios::binary | std::ios::trunc) << VALID_PATTERN;
    struct stat big {};
    if (::stat((dir + "/big.toml").c_str(), &big) != 0 || big.st_size < (2 << 20)) {
        // Over the 1 MB a pattern file may have: a pattern whose kind is a 2 MiB string.
        std::ofstream out(dir + "/big.toml", std::ios::binary | std::ios::trunc);
        out << "background = \"#1a1a1a\"\n[[layer]]\ncolor = \"#f4efe2\"\nmotifs = [ { kind = \""
            << std::string(2 << 20, 'x') << "\" } ]\n";
    }
}

// Aborts the process when one call runs longer than HANG_SECONDS (libFuzzer then saves the input).
class Watchdog {
public:
    Watchdog() {
        sigset_t alarm;
        sigemptyset(&alarm);
        sigaddset(&alarm, SIGALRM);
        sigset_t old;
        pthread_sigmask(SIG_BLOCK, &alarm, &old);  // the thread starts with SIGALRM held back
        std::thread([this] { watch(); }).detach();
        pthread_sigmask(SIG_SETMASK, &old, nullptr);
    }
    void begin() {
        std::lock_guard lock(mMutex);
        ++mCall;
        mBusy = true;
        mDeadline = std::chrono::steady_clock::now() + std::chrono::seconds(HANG_SECONDS);
        mWake.notify_one();
    }
    void end() {
        std::lock_guard lock(mMutex);
        mBusy = false;
        mWake.notify_one();
    }

private:
    void watch() {
        std::unique_lock lock(mMutex);
        for (;;) {
            mWake.wait(lock, [this] { return mBusy; });
            const unsigned long call = mCall;
            if (!mWake.wait_until(lock, mDeadline, [&] { return !mBusy || mCall != call; }))
                fuzz::fail("parseCommandLine ran longer than " + std::to_string(HANG_SECONDS) +
                               " s: a hang (a FIFO or a device opened for reading?)",
                           "");
        }
    }
    std::mutex mMutex;
    std::condition_variable mWake;
    bool mBusy = false;
    unsigned long mCall = 0;
    std::chrono::steady_clock::time_point mDeadline;
};

Watchdog* watchdog = nullptr;

// Holds SIGALRM back in this thread for as long as it lives.
class NoAlarm {
public:
    NoAlarm() {
        sigset_t alarm;
        sigemptyset(&alarm);
        sigaddset(&alarm, SIGALRM);
        pthread_sigmask(SIG_BLOCK, &alarm, &mOld);
    }
    ~NoAlarm() { pthread_sigmask(SIG_SETMASK, &mOld, nullptr); }

private:
    sigset_t mOld;
};

// Sends std::cout, std::cerr and std::clog into strings for as long as it lives.
class Capture {
public:
    Capture()
        : mOut(std::cout.rdbuf(mOutText.rdbuf())), mErr(std::cerr.rdbuf(mErrText.rdbuf())),
          mLog(std::clog.rdbuf(mErrText.rdbuf())) {}
    ~Capture() {
        std::cout.rdbuf(mOut);
        std::cerr.rdbuf(mErr);
        std::clog.rdbuf(mLog);
    }
    std::string err() const { return mErrText.str(); }

private:
    std::ostringstream mOutText, mErrText;
    std::streambuf *mOut, *mErr, *mLog;
};

void checkStderr(const std::string& text) {
    if (text.empty()) return;
    if (text.back() != '\n') fuzz::fail("std::cerr output that does not end in a newline", text);
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        const std::string line = text.substr(start, end - start);
        if (line.rfind("lightlab: ", 0) != 0) fuzz::fail("a std::cerr line that does not start with 'lightlab: '", line);
        fuzz::checkMessage("a std::cerr line", line);
        start = end + 1;
    }
}

// A positive length that the scene uses as a float: finite, and not rounded to zero or a subnormal.
void checkLength(const char* what, double v) {
    if (!(v > 0) || !std::isfinite(float(v)) || !std::isnormal(float(v)))
        fuzz::fail(std::string("an accepted ") + what + " that is not a positive, normal float", std::to_string(v));
}

// What decides the picture or file: equal for `lightlab ARGS` and `lightlab view ARGS`.
bool sameScene(const app::CommandLine& a, const app::CommandLine& b) {
    return a.command == b.command && a.output == b.output && a.screenshotDir == b.screenshotDir && a.scale == b.scale &&
           a.saveScene == b.saveScene && a.state == b.state;
}

void checkCommandLine(const app::CommandLine& c) {
    const core::SceneState& s = c.state;
    auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
    // Each value within its row's range (from the tables); then what the rows cannot say alone.
    fuzz::checkRows(s);
    if (!fuzz::finite(s.lights[0].direction) || std::abs(glm::length(s.lights[0].direction) - 1.0f) > 1e-3f)
        fuzz::fail("an accepted light direction that is not a finite unit vector", "");
    if (auto problem = core::validateLights(s.lights)) fuzz::fail("accepted lights the model cannot use", *problem);
    checkLength("--egg-a", s.eggA);
    checkLength("--egg-b", s.eggB);
    checkLength("egg length", s.egg.length);
    checkLength("egg breadth", s.egg.breadth);
    if (!in(s.egg.shift, 0, s.egg.length / 2) || !std::isfinite(float(s.egg.shift)))
        fuzz::fail("an accepted egg shift outside [0, L/2)", std::to_string(s.egg.shift));
    if (s.egg.d4) checkLength("--egg-d4", *s.egg.d4);
    checkLength("--scale", c.scale);
    for (const auto& n : {s.stacks, s.slices})
        if (n && (*n < core::MIN_SEGMENTS || *n > core::MAX_SEGMENTS)) fuzz::fail("accepted segments outside [3, 4096]", std::to_string(*n));
    if (s.width < core::MIN_SIZE || s.width > core::MAX_SIZE || s.height < core::MIN_SIZE || s.height > core::MAX_SIZE)
        fuzz::fail("an accepted picture size outside [16, 8192]", std::to_string(s.width) + " x " + std::to_string(s.height));
    if (!in(s.zoom, core::MIN_ZOOM, core::MAX_ZOOM)) fuzz::fail("an accepted zoom outside [1, 10]", std::to_string(s.zoom));
    if (c.probeX < 0 || c.probeX >= s.width || c.probeY < 0 || c.probeY >= s.height)
        fuzz::fail("an accepted --at outside the picture", std::to_string(c.probeX) + "," + std::to_string(c.probeY));
    if (c.command == app::Command::Eggs) {  // the species' listing: a known column and format
        static const std::set<std::string> columns = {"name", "family", "length", "breadth", "asymmetry", "ellipticity", "eggs", "volume"};
        if (!columns.count(c.eggsSort)) fuzz::fail("an accepted eggs --sort that is no column", c.eggsSort);
        if (c.eggsFormat != "table" && c.eggsFormat != "csv") fuzz::fail("an accepted eggs --format", c.eggsFormat);
        if (!c.eggsPlot.empty() && !core::endsWithIgnoringCase(c.eggsPlot, ".png")) fuzz::fail("an accepted --plot not a .png", c.eggsPlot);
    } else if (c.command != app::Command::View && c.output.empty()) {
        fuzz::fail("no output file for render, export or probe", "");
    }
    if (s.pattern.layers.empty()) fuzz::fail("an accepted pattern without motifs", s.patternName);
    fuzz::checkOrnament(s.pattern, "the accepted --pattern");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    makeFixtures();
    watchdog = new Watchdog;
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args;
    if (size > 0) {
        const std::string_view input(reinterpret_cast<const char*>(data), size);
        std::size_t start = 0;
        while (args.size() < MAX_ARGS) {
            const std::size_t nul = input.find('\0', start);
            args.emplace_back(input.substr(start, nul == std::string_view::npos ? std::string_view::npos : nul - start));
            if (nul == std::string_view::npos) break;
            start = nul + 1;
        }
    }
    std::vector<const char*> argv{"lightlab"};
    for (const std::string& a : args) argv.push_back(a.c_str());
    argv.push_back(nullptr);
    const int argc = int(argv.size()) - 1;

    std::optional<app::CommandLine> parsed;
    std::string err;
    {
        Capture capture;
        NoAlarm noAlarm;
        watchdog->begin();
        try {
            parsed = app::parseCommandLine(argc, argv.data());
        } catch (const app::UsageError& e) {
            watchdog->end();
            err = capture.err();
            checkStderr(err);
            fuzz::checkMessage("UsageError", e.what());
            return 0;
        }
        watchdog->end();
        err = capture.err();
    }
    checkStderr(err);
    if (!parsed) return 0;  // --help, --version
    for (const std::string& note : parsed->notes) fuzz::checkMessage("a note", note);
    checkCommandLine(*parsed);

    bool commandWord = false;
    for (const std::string& a : args) commandWord = commandWord || a == "view" || a == "help";
    if (parsed->command == app::Command::View && !commandWord) {
        std::vector<const char*> viewArgv{"lightlab", "view"};
        viewArgv.insert(viewArgv.end(), argv.begin() + 1, argv.end());
        std::optional<app::CommandLine> view;
        {
            Capture capture;
            NoAlarm noAlarm;
            watchdog->begin();
            try {
                view = app::parseCommandLine(argc + 1, viewArgv.data());
            } catch (const app::UsageError& e) {
                watchdog->end();
                fuzz::fail("lightlab ARGS is accepted but lightlab view ARGS is not", e.what());
            }
            watchdog->end();
        }
        if (!view || !sameScene(*parsed, *view))
            fuzz::fail("lightlab ARGS and lightlab view ARGS give different scenes (options without a command ignored?)", "");
    }
    return 0;
}
