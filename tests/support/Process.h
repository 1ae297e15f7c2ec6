#pragma once
// Runs a program with arguments (no shell), in a working directory, and returns its exit
// status with what it wrote to stdout and stderr; or starts it, to signal it on the way.
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <csignal>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace lightlab::test {

struct Result {
    int status = -1;  // the exit code, or 128 + signal
    std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// How a child runs: a wall-clock limit (SIGALRM survives exec, so a hang ends as 128 + 14) and,
// where given, an address-space limit (ulimit -v) in bytes.
struct Limits {
    unsigned seconds = 120;
    rlim_t addressSpace = RLIM_INFINITY;
    rlim_t fileSize = RLIM_INFINITY;  // ulimit -f, in bytes
    bool ignoreHangup = false;        // as nohup starts it
};

// Starts the program with stdout and stderr into files beside each other in `outputs`; returns
// the child's pid.
inline pid_t spawn(const std::string& program, const std::vector<std::string>& args, const std::filesystem::path& cwd,
                   const std::filesystem::path& outPath, const std::filesystem::path& errPath, Limits limits = {}) {
    const pid_t pid = fork();
    if (pid == 0) {
        if (chdir(cwd.c_str()) != 0) _exit(126);
        const int out = open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(out, 1);
        dup2(err, 2);
        if (limits.addressSpace != RLIM_INFINITY) {
            const rlimit limit{limits.addressSpace, limits.addressSpace};
            setrlimit(RLIMIT_AS, &limit);
        }
        if (limits.fileSize != RLIM_INFINITY) {
            const rlimit limit{limits.fileSize, limits.fileSize};
            setrlimit(RLIMIT_FSIZE, &limit);
        }
        if (limits.ignoreHangup) signal(SIGHUP, SIG_IGN);
        alarm(limits.seconds);
        std::vector<char*> argv{const_cast<char*>(program.c_str())};
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(program.c_str(), argv.data());
        _exit(127);
    }
    return pid;
}

inline int waitFor(pid_t pid) {
    int raw = 0;
    waitpid(pid, &raw, 0);
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

// The output files live outside cwd, so that a test can count what the program left in it.
inline Result run(const std::string& program, const std::vector<std::string>& args, const std::filesystem::path& cwd,
                  Limits limits = {}) {
    std::filesystem::path outPath = cwd.parent_path() / ".", errPath;
    outPath += cwd.filename();
    errPath = outPath;
    outPath += ".stdout";
    errPath += ".stderr";
    Result r;
    r.status = waitFor(spawn(program, args, cwd, outPath, errPath, limits));
    r.out = slurp(outPath);
    r.err = slurp(errPath);
    std::filesystem::remove(outPath);
    std::filesystem::remove(errPath);
    return r;
}

}  // namespace lightlab::test
