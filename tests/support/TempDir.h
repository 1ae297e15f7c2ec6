#pragma once
// A fresh, empty folder per test, removed with everything in it afterwards.
#include <atomic>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace lightlab::test {

class TempDir {
public:
    explicit TempDir(const std::string& kind = "io") {
        static std::atomic<int> counter{0};
        mPath = std::filesystem::temp_directory_path() /
                ("lightlab-" + kind + "-test-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
        std::filesystem::remove_all(mPath);
        std::filesystem::create_directories(mPath);
    }
    ~TempDir() {
        std::error_code ignored;
        std::filesystem::remove_all(mPath, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return mPath; }

private:
    std::filesystem::path mPath;
};

}  // namespace lightlab::test
