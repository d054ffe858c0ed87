#pragma once
// A per-test scratch directory, removed afterwards (tests only).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace windbob::video::testing {

class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("windbob_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// Copies the first `fraction` of a file's bytes to another file.
void truncate_copy(const std::string& from, const std::string& to, double fraction);
// Writes bytes that are no video at all.
void write_garbage(const std::string& path, size_t n_bytes, unsigned seed = 7);

}  // namespace windbob::video::testing
