#pragma once
// What the subcommands share: paths for messages, the out-of-memory guard and its advice, a
// progress line for long work, a text file written whole, and numbered file names.
#include "core/Translate.h"
#include "core/SceneState.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace lightlab::app {

// A path for a message: absolute, with control characters escaped.
std::string absolute(const std::string& path);
// "12 MiB", rounded up.
std::string megabytes(std::size_t bytes);
// The memory the object's mesh takes (vertices and indices), for messages before and after.
std::size_t meshBytes(const core::SceneState& s);
// "try smaller --stacks and --slices (now ...)"; "try a smaller --width and --height (now ...)".
std::string meshAdvice(const core::SceneState& s);
std::string pictureAdvice(const core::SceneState& s);

// Runs `work`; out of memory there becomes one line saying what ran out and what to do.
template <class Work>
auto withMemory(const std::string& what, std::size_t bytes, const std::string& advice, Work work) {
    try {
        return work();
    } catch (const std::bad_alloc&) {
        throw std::runtime_error(bytes ? core::fill(core::tr("out of memory %s (about %s); %s"), {what, megabytes(bytes), advice})
                                       : core::fill(core::tr("out of memory %s; %s"), {what, advice}));
    }
}

// The next free lightlab-KIND-NNN.EXT in dir; with a FILE given (-o, --scene-out), FILE first,
// then FILE's stem numbered (shot.png, shot-002.png, ...), so that no file overwrites another.
std::string nextNumberedPath(const std::string& dir, const std::string& given, const std::string& kind,
                             const std::string& extension);
// Writes the text to path atomically (a temporary file, then a rename): whole or not at all.
void writeTextFile(const std::string& path, const std::string& text);

// A progress line on stderr for work of `total` steps: overwritten at each step on a terminal,
// else written `reports` times (and at the last step), so that a log is not flooded.
class ProgressLine {
public:
    ProgressLine(std::size_t total, std::size_t reports)
        : mTotal(total), mEvery(std::max<std::size_t>(1, total / reports)), mTerminal(isatty(fileno(stderr))) {}
    // After step `done` (1 to total): "lightlab: " and the text.
    void report(std::size_t done, const std::string& text) const {
        const bool last = done == mTotal;
        if (mTerminal) std::cerr << "\rlightlab: " << text << (last ? "\n" : "") << std::flush;
        else if (done % mEvery == 0 || last) std::cerr << "lightlab: " << text << std::endl;
    }

private:
    std::size_t mTotal, mEvery;
    bool mTerminal;
};

}  // namespace lightlab::app
