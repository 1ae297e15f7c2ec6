// Every reader of what a user writes takes time in proportion to its input (issue 19): twice the
// input takes at most about twice the time. Measured on sizes where the time is clear (tens of
// milliseconds), the best of a few runs, with room for a noisy machine (3 x, where a quadratic
// reader takes 4 x and the address parser that re-read its items took 13 x from 1,000 to 4,000).
#include "app/Address.h"
#include "core/Species.h"
#include "core/Text.h"
#include "io/PatternFile.h"
#include "io/SceneFile.h"
#include "core/SceneBuild.h"

#include <chrono>
#include <functional>
#include <gtest/gtest.h>
#include <string>

namespace {

using namespace lightlab;

// The best of five runs of work(n), in seconds.
double seconds(const std::function<void(std::size_t)>& work, std::size_t n) {
    double best = 1e9;
    for (int i = 0; i < 5; ++i) {
        const auto start = std::chrono::steady_clock::now();
        work(n);
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return best;
}

// Doubles n from `n` until work(n) takes 30 ms (so that the clock's grain is no part of it), then
// holds work(2n) to at most 3 times work(n): the smallest ratio of three rounds, each measuring n
// and 2n one after the other, so that a burst of load on a shared machine (the tests run two at a
// time) does not decide it.
void expectLinear(const char* what, const std::function<void(std::size_t)>& work, std::size_t n) {
    while (seconds(work, n) < 0.03 && n < (std::size_t(1) << 26)) n *= 2;
    double once = 0, twice = 0, ratio = 1e9;
    for (int round = 0; round < 3 && ratio >= 3.0; ++round) {
        const double a = seconds(work, n), b = seconds(work, 2 * n);
        if (b / a < ratio) ratio = b / a, once = a, twice = b;
    }
    EXPECT_LT(ratio, 3.0) << what << ": " << n << " took " << once << " s, " << 2 * n << " took " << twice << " s";
}

std::string repeated(const std::string& item, std::size_t n, const std::string& separator) {
    std::string out;
    out.reserve((item.size() + separator.size()) * n);
    for (std::size_t i = 0; i < n; ++i) out.append(i ? separator : "").append(item);
    return out;
}

TEST(LinearTime, TheAddress) {
    // The same parameter again and again, distinct unknown ones, and lights past the eighth.
    expectLinear("rotate-x=N repeated", [](std::size_t n) { app::loadQuery(repeated("rotate-x=30", n, "&")); }, 1000);
    expectLinear("unknown items", [](std::size_t n) {
        std::string query;
        for (std::size_t i = 0; i < n; ++i) query.append("&x").append(std::to_string(i)).append("=1");
        app::loadQuery(query);
    }, 1000);
    expectLinear("lights", [](std::size_t n) { app::loadQuery(repeated("light=type:point;position:1,2,3", n, "&")); }, 1000);
    expectLinear("one long value", [](std::size_t n) { app::loadQuery("egg-species=" + std::string(n, 'u')); }, 10000);
}

TEST(LinearTime, SceneAndPatternFiles) {
    expectLinear("a scene file's comments", [](std::size_t n) {
        try {
            io::parseScene(repeated("# a comment", n, "\n") + "\nstage = \"spot\"\n", "s.toml", ".");
        } catch (const io::SceneError&) {
        }
    }, 1000);
    expectLinear("a scene file's long string", [](std::size_t n) {
        try {
            core::buildScene(io::parseScene("object = \"pisanka\"\negg-species = \"" + std::string(n, 'y') + "\"\n", "s.toml", "."),
                             [](const std::string&, const std::string&) -> core::PatternChoice { throw core::ParameterError("none"); });
        } catch (const std::exception&) {
        }
    }, 10000);
    expectLinear("a pattern file's layers", [](std::size_t n) {
        try {
            io::parsePattern(repeated("[[layer]]\ncolor = [1, 1, 1]\nmotifs = [ { kind = \"band\", s = 0.5, width = 0.1 } ]", n, "\n"),
                             "p.toml");
        } catch (const io::PatternError&) {
        }
    }, 100);
}

TEST(LinearTime, NamesAndSuggestions) {
    expectLinear("the nearest species", [](std::size_t n) { core::nearestSpecies(std::string(n, 'z')); }, 10000);
    expectLinear("a suggestion", [](std::size_t n) { core::closest(std::string(n, 's'), {"stage", "object", "ambient"}); }, 10000);
    expectLinear("a species found", [](std::size_t n) { core::findSpecies(std::string(n, 'u')); }, 10000);
}

}  // namespace
