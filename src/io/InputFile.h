#pragma once
// Files lightlab reads (scene and pattern files, screenshots): opened without ever blocking, and
// refused at once, with the true reason, when they are no regular file or too large.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace lightlab::io {

// A file that cannot be read: "cannot read 'f.toml': it is a FIFO (named pipe), not a pattern file".
struct FileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// An open file descriptor of a regular file of at most `limit` bytes (a FIFO, a device, a socket,
// a folder or a missing file refused before anything is read); `kind` names what it should be
// ("a pattern file"). Throws FileError. The caller closes it.
int openRegularFile(const std::string& path, std::size_t limit, const std::string& kind);

// The whole file, with openRegularFile's checks (and the limit held while reading).
std::string readSmallFile(const std::string& path, std::size_t limit, const std::string& kind);

}  // namespace lightlab::io
