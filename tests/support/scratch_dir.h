#pragma once
// A folder of a test's own under the system's temporary directory, named by
// the test and the process (ctest runs tests side by side), made empty and
// removed again with the object — unless the test has failed: then it stays,
// to be looked at.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace windbob::test_support {

class ScratchDir {
 public:
  // <tmp>/windbob_<suite>_<test>_<pid>[_<tag>]; the tag tells apart two
  // folders of one test. Outside a test it is named by the tag alone.
  explicit ScratchDir(const std::string& tag = "") {
    std::string name = "windbob";
    if (const auto* test = ::testing::UnitTest::GetInstance()->current_test_info())
      name += std::string("_") + test->test_suite_name() + "_" + test->name();
    name += "_" + std::to_string(::getpid());
    if (!tag.empty()) name += "_" + tag;
    for (char& c : name)
      if (c == '/') c = '_';  // parameterised tests' names hold slashes
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    if (::testing::UnitTest::GetInstance()->current_test_info() && ::testing::Test::HasFailure())
      return;
    std::error_code ignored;  // nothing to do about a file that will not go
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // A file in it, as the string stores and stages take.
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string operator/(const std::string& name) const { return file(name); }

 private:
  std::filesystem::path path_;
};

// A fixture whose every test gets a fresh folder, scratch_.
class ScratchDirTest : public ::testing::Test {
 protected:
  ScratchDir scratch_;
};

}  // namespace windbob::test_support
