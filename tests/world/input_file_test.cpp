// Reading the files a world names: only regular files up to the size limit, never blocking.

#include "fleet/world/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fleet/core/diagnostic.hpp"
#include "fleet/world/limits.hpp"
#include "support/thrown_error.hpp"

namespace fleet {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("fleet_input_file_" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::string readError(const std::string& path) {
  return testing::thrownError([&] { readInputFile(path); });
}

TEST(InputFile, ReadsARegularFileWhole) {
  const std::string path = scratch("a.txt").string();
  const std::string text(200000, 'x');
  std::ofstream(path, std::ios::binary) << text << "\n";
  EXPECT_FALSE(inputFileProblem(path));
  EXPECT_EQ(readInputFile(path), text + "\n");
  std::filesystem::remove_all(scratch("").parent_path());
}

TEST(InputFile, RefusesDevicesFifosDirectoriesAndMissingFiles) {
  const std::string fifo = scratch("f").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(inputFileProblem(fifo), "is a FIFO, not a regular file");  // and does not block
  EXPECT_EQ(readError(fifo), fifo + ": is a FIFO, not a regular file");
  EXPECT_EQ(inputFileProblem("/dev/zero"), "is a character device, not a regular file");
  EXPECT_EQ(inputFileProblem("/"), "is a directory, not a regular file");
  EXPECT_EQ(inputFileProblem("/nonexistent/fleet/x"), "cannot open file");
  EXPECT_EQ(readError("/nonexistent/fleet/x"), "/nonexistent/fleet/x: cannot open file");
  std::filesystem::remove_all(scratch("").parent_path());
}

TEST(InputFile, RefusesFilesOverTheLimit) {
  const std::string big = scratch("big").string();
  std::ofstream(big).close();
  std::filesystem::resize_file(big, limits::kMaxInputFileBytes);  // sparse: nothing written
  EXPECT_FALSE(inputFileProblem(big));
  std::filesystem::resize_file(big, limits::kMaxInputFileBytes + 1);
  EXPECT_EQ(readError(big), big + ": is " + std::to_string(limits::kMaxInputFileBytes + 1) +
                                " bytes, more than the limit of 96 MiB");
  std::filesystem::remove_all(scratch("").parent_path());
}

}  // namespace
}  // namespace fleet
