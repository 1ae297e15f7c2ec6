#include "io/InputFile.h"

#include "core/Text.h"
#include "core/Translate.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace lightlab::io {
namespace {

std::string kindOfFile(mode_t mode) {
    if (S_ISDIR(mode)) return core::tr("a folder");
    if (S_ISFIFO(mode)) return core::tr("a FIFO (named pipe)");
    if (S_ISCHR(mode) || S_ISBLK(mode)) return core::tr("a device");
    if (S_ISSOCK(mode)) return core::tr("a socket");
    return core::tr("not a regular file");
}

FileError refused(const std::string& path, const std::string& why) {
    return FileError(core::fill(core::tr("cannot read %s: %s"), {core::quoted(path), why}));
}

FileError tooLarge(const std::string& path, std::uintmax_t size, std::size_t limit, const std::string& kind) {
    return refused(path, core::fill(core::tr("it is %s bytes; %s may be at most %s bytes"),
                                    {std::to_string(size), kind, std::to_string(limit)}));
}

}  // namespace

int openRegularFile(const std::string& path, std::size_t limit, const std::string& kind) {
    struct stat st {};
    if (stat(path.c_str(), &st) != 0) {
        const int e = errno;
        if (e == ENOENT) throw refused(path, core::tr("there is no such file"));
        if (e == EACCES) throw refused(path, core::tr("permission denied"));
        throw refused(path, std::strerror(e));
    }
    if (!S_ISREG(st.st_mode)) throw refused(path, core::fill(core::tr("it is %s, not %s"), {kindOfFile(st.st_mode), kind}));
    if (std::uintmax_t(st.st_size) > limit) throw tooLarge(path, std::uintmax_t(st.st_size), limit, kind);
    // O_NONBLOCK: a file swapped for a FIFO between stat and open does not hang the program.
    const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) throw refused(path, errno == EACCES ? core::tr("permission denied") : std::string(std::strerror(errno)));
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        throw refused(path, core::tr("it changed into something that is not a regular file"));
    }
    return fd;
}

std::string readSmallFile(const std::string& path, std::size_t limit, const std::string& kind) {
    const int fd = openRegularFile(path, limit, kind);
    std::string text;
    try {
        char buffer[65536];
        for (;;) {
            const ssize_t n = read(fd, buffer, sizeof buffer);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) throw refused(path, std::strerror(errno));
            if (n == 0) break;
            text.append(buffer, std::size_t(n));
            if (text.size() > limit) throw tooLarge(path, text.size(), limit, kind);
        }
    } catch (...) {
        ::close(fd);
        throw;
    }
    ::close(fd);
    return text;
}

}  // namespace lightlab::io
