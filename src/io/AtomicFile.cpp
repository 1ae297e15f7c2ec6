#include "io/AtomicFile.h"

#include "core/Text.h"
#include "core/Translate.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace lightlab::io {
namespace {

// The temporary file of the fallback, for the signal handler: a fixed buffer, as a handler may
// touch nothing else.
char gTempPath[4096];
std::atomic<bool> gTempLive{false};
constexpr int CLEANUP_SIGNALS[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void removeTempAndDie(int signal) {
    if (gTempLive.load()) unlink(gTempPath);
    std::signal(signal, SIG_DFL);
    raise(signal);
}

// Removes the temporary file if a cleanup signal arrives while it exists.
class TempGuard {
public:
    // Inert for an unnamed file (an empty path); a signal that is ignored (nohup, trap '') stays so.
    explicit TempGuard(const std::string& path) {
        if (path.empty() || path.size() >= sizeof gTempPath) return;
        std::memcpy(gTempPath, path.c_str(), path.size() + 1);
        gTempLive.store(true);
        for (std::size_t i = 0; i < std::size(CLEANUP_SIGNALS); ++i) {
            sigaction(CLEANUP_SIGNALS[i], nullptr, &mPrevious[i]);
            if (mPrevious[i].sa_handler == SIG_IGN) continue;
            struct sigaction action {};
            action.sa_handler = removeTempAndDie;
            sigemptyset(&action.sa_mask);
            sigaction(CLEANUP_SIGNALS[i], &action, nullptr);
        }
        mArmed = true;
    }
    ~TempGuard() {
        if (!mArmed) return;
        for (std::size_t i = 0; i < std::size(CLEANUP_SIGNALS); ++i) sigaction(CLEANUP_SIGNALS[i], &mPrevious[i], nullptr);
        gTempLive.store(false);
    }
    TempGuard(const TempGuard&) = delete;
    TempGuard& operator=(const TempGuard&) = delete;

private:
    struct sigaction mPrevious[std::size(CLEANUP_SIGNALS)] {};
    bool mArmed = false;
};

// Holds SIGINT, SIGTERM and SIGHUP back for the few system calls that give the file its name.
class SignalsHeld {
public:
    SignalsHeld() {
        sigset_t set;
        sigemptyset(&set);
        for (int s : CLEANUP_SIGNALS) sigaddset(&set, s);
        sigprocmask(SIG_BLOCK, &set, &mPrevious);
    }
    ~SignalsHeld() { sigprocmask(SIG_SETMASK, &mPrevious, nullptr); }
    SignalsHeld(const SignalsHeld&) = delete;
    SignalsHeld& operator=(const SignalsHeld&) = delete;

private:
    sigset_t mPrevious;
};

std::string shortTempName(const std::filesystem::path& dir) {
    static std::mt19937 random{std::random_device{}()};
    char name[32];
    std::snprintf(name, sizeof name, ".lightlab-%08x", unsigned(random()));
    return (dir / name).string();
}

// Names the unnamed file `fd`: straight at the target when it does not exist, else under a
// temporary name renamed over the target (replacing it atomically). Returns 0 or an errno.
int nameUnnamedFile(int fd, const std::filesystem::path& dir, const std::filesystem::path& target) {
    const std::string proc = "/proc/self/fd/" + std::to_string(fd);
    auto link = [&](const std::string& to) {
        if (linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, to.c_str(), AT_SYMLINK_FOLLOW) == 0) return 0;
        int e = errno;
        if (e == ENOENT && access("/proc/self/fd", F_OK) != 0) {  // no /proc: the other way (needs privilege)
            if (linkat(fd, "", AT_FDCWD, to.c_str(), AT_EMPTY_PATH) == 0) return 0;
            e = errno;
        }
        return e;
    };
    const SignalsHeld held;
    int e = link(target.string());
    if (e != EEXIST) return e;
    for (int attempt = 0; attempt < 16; ++attempt) {
        const std::string temp = shortTempName(dir);
        e = link(temp);
        if (e == EEXIST) continue;
        if (e != 0) return e;
        if (std::rename(temp.c_str(), target.c_str()) != 0) {
            e = errno;
            unlink(temp.c_str());
            return e;
        }
        return 0;
    }
    return EEXIST;
}

}  // namespace

std::filesystem::path folderOf(const std::filesystem::path& file) {
    return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
}

std::string writeFailureReason(int error, const std::filesystem::path& target) {
    const std::string folder = core::quoted(folderOf(target).string());
    switch (error) {
        case ENOENT: {
            std::error_code e;
            if (std::filesystem::is_directory(folderOf(target), e))  // /proc, /sys: no file can be made there
                return core::fill(core::tr("the folder %s takes no new files (a special file system): write elsewhere"),
                                  {folder});
            return core::fill(core::tr("the folder %s does not exist: create it first, or write elsewhere"), {folder});
        }
        case ENOTDIR: return core::fill(core::tr("a part of %s is not a folder: write elsewhere"), {folder});
        case EACCES:
        case EPERM:
            return core::fill(core::tr("permission denied in the folder %s: write into a folder of your own"), {folder});
        case EROFS: return core::fill(core::tr("the folder %s is on a read-only file system: write elsewhere"), {folder});
        case ENOSPC:
        case EDQUOT: return core::tr("the disk is full: free some space, or write elsewhere");
        case EISDIR: return core::tr("it is a folder: name a file");
        case ENAMETOOLONG: return core::tr("the name is too long for the file system: choose a shorter one");
        case EFBIG: return core::tr("the file is larger than the file-size limit (ulimit -f) or the file system allows: raise the "
                                    "limit, write elsewhere, or make it smaller");
        case EIO: return core::tr("an input/output error on the disk: write elsewhere");
        default: return std::strerror(error);
    }
}

std::filesystem::path linkTarget(const std::filesystem::path& file) {
    std::filesystem::path path = file;
    for (int hops = 0; hops < 40; ++hops) {  // the kernel's own limit of links in a row
        std::error_code error;
        if (!std::filesystem::is_symlink(path, error)) return path;
        const std::filesystem::path next = std::filesystem::read_symlink(path, error);
        if (error) return path;
        path = next.is_absolute() ? next : folderOf(path) / next;
    }
    return path;
}

void writeFileAtomically(const std::filesystem::path& named, const std::function<void(std::FILE*)>& write) {
    auto failure = [&](int error) {
        const std::string why = writeFailureReason(error, named);
        return std::runtime_error(core::fill(core::tr("cannot write %s: %s"), {core::quoted(named.string()), why}));
    };
    if (named.filename().empty())
        throw std::runtime_error(core::fill(core::tr("cannot write %s: %s"),
                                            {core::quoted(named.string()), core::tr("the path names no file")}));
    // A symbolic link is written through: the file it names is replaced, the link stays a link.
    const std::filesystem::path target = linkTarget(named);
    const std::filesystem::path dir = folderOf(target);
    struct stat existing {};
    if (stat(target.c_str(), &existing) == 0 && S_ISDIR(existing.st_mode)) throw failure(EISDIR);

    const char* forced = std::getenv("LIGHTLAB_NO_TMPFILE");
    const bool tryUnnamed = !(forced && std::string(forced) == "1");
    int fd = tryUnnamed ? open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666) : -1;
    const bool unnamed = fd >= 0;
    std::string temp;
    std::optional<SignalsHeld> creating;  // from creating the temporary file until its guard is armed
    if (!unnamed) {
        if (tryUnnamed && errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL) throw failure(errno);
        creating.emplace();
        for (int attempt = 0; attempt < 16 && fd < 0; ++attempt) {
            temp = shortTempName(dir);
            fd = open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
            if (fd < 0 && errno != EEXIST) throw failure(errno);
        }
        if (fd < 0) throw failure(EEXIST);
    }
    const TempGuard guard(temp);  // inert for an unnamed file
    creating.reset();             // a signal that came meanwhile arrives now, and the guard removes the file
    auto discard = [&] {
        if (!unnamed) unlink(temp.c_str());
    };
    std::FILE* file = fdopen(fd, "wb");
    if (!file) {
        const int e = errno;
        ::close(fd);
        discard();
        throw failure(e);
    }
    try {
        write(file);
        if (std::fflush(file) != 0 || std::ferror(file)) throw failure(errno ? errno : EIO);
    } catch (...) {
        std::fclose(file);
        discard();
        throw;
    }
    if (unnamed) {
        const int e = nameUnnamedFile(fd, dir, target);
        std::fclose(file);
        if (e != 0) throw failure(e);
        return;
    }
    if (std::fclose(file) != 0) {
        const int e = errno;
        discard();
        throw failure(e);
    }
    const SignalsHeld held;
    if (std::rename(temp.c_str(), target.c_str()) != 0) {
        const int e = errno;
        discard();
        throw failure(e);
    }
}

}  // namespace lightlab::io
