#pragma once

// A scratch directory for one test, named after it.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fleet::testing {

/// A fresh directory `fleet_<suite>_<test>_<pid>` under the system's temporary directory,
/// removed with everything in it when this object goes (ctest runs tests in parallel: the
/// name is unique to the running test).
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "fleet_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                       std::to_string(getpid());
    for (char& c : name)
      if (c == '/') c = '_';  // parameterised tests: Suite/Test/0
    root_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
  }
  ~TempDir() { std::filesystem::remove_all(root_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  /// Writes `text` to `name` (a relative path; missing directories are made); its full path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = root_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  /// The full path of `name` in the directory (nothing is created).
  std::string path(const std::string& name) const { return (root_ / name).string(); }

 private:
  std::filesystem::path root_;
};

}  // namespace fleet::testing
