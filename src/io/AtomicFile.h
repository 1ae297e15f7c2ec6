#pragma once
// Writes a file so that a failed or killed run leaves nothing behind and never a half-written
// file: on Linux the content goes into an unnamed file in the target's folder (O_TMPFILE), which
// gets its name only once everything was written and flushed (linkat), so even SIGKILL leaves
// nothing. Where the file system lacks O_TMPFILE, a temporary file beside the target (a short
// fixed name, so any name the file system accepts works) is renamed into place; it is removed on
// any failure and when SIGINT, SIGTERM or SIGHUP arrive while it exists. A target that is a
// symbolic link is written through: the file it names is replaced, and the link stays.
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

namespace lightlab::io {

// Calls write(file) on the unnamed or temporary file; write may throw. Throws std::runtime_error
// "cannot write PATH: REASON, WHAT TO DO" when the file cannot be created, written or named.
// The environment variable LIGHTLAB_NO_TMPFILE=1 forces the temporary-file way (for tests).
void writeFileAtomically(const std::filesystem::path& target, const std::function<void(std::FILE*)>& write);

// The file a name stands for: itself, or where its symbolic links lead (the last one's target,
// which need not exist yet).
std::filesystem::path linkTarget(const std::filesystem::path& file);

// The folder a file goes into: its parent, or "." for a bare name.
std::filesystem::path folderOf(const std::filesystem::path& file);

// Why a file could not be written, from errno, with what to do ("the disk is full: free some
// space or write elsewhere").
std::string writeFailureReason(int error, const std::filesystem::path& target);

}  // namespace lightlab::io
