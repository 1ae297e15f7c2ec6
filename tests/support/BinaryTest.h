#pragma once
// A test that runs the lightlab binary in a fresh folder of its own, removed afterwards, so that
// it can count what a run left there.
#include "support/Process.h"

#include <algorithm>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace lightlab::test {

class BinaryTest : public ::testing::Test {
protected:
    void SetUp() override {
        mDir = std::filesystem::temp_directory_path() /
               ("lightlab-" + std::to_string(getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(mDir);
        std::filesystem::create_directories(mDir);
    }
    void TearDown() override { std::filesystem::remove_all(mDir); }
    Result lightlab(const std::vector<std::string>& args, Limits limits = {}) { return run(LIGHTLAB_BINARY, args, mDir, limits); }
    // The names in the folder, sorted.
    std::vector<std::string> files() const {
        std::vector<std::string> names;
        for (const auto& entry : std::filesystem::directory_iterator(mDir)) names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
    std::size_t filesLeft() const { return files().size(); }
    std::filesystem::path mDir;
};

}  // namespace lightlab::test
