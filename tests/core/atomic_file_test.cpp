#include "fleet/core/atomic_file.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/read_text.hpp"
#include "support/temp_dir.hpp"

namespace fleet {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// the message of the runtime_error `f` throws ("" if none)
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(AtomicFile, ReplacesTheFileWholeAndLeavesNoTemporaryBehind) {
  testing::TempDir dir;
  const std::string path = dir.path("out.json");
  writeFileAtomically(path, "first, longer text\n");
  writeFileAtomically(path, "two");
  EXPECT_EQ(testing::readText(path), "two");
  writeFileAtomically(path, "");
  EXPECT_EQ(testing::readText(path), "");
  EXPECT_EQ(entries(dir.path("")), std::vector<std::string>{"out.json"});
}

TEST(AtomicFile, TheFileGetsTheModeFopenWouldGive) {
  testing::TempDir dir;
  const mode_t mask = ::umask(022);
  const std::string path = dir.path("f.txt");
  writeFileAtomically(path, "x");
  ::umask(mask);
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);  // not mkstemp's 0600
}

TEST(AtomicFile, AMissingDirectoryIsAnErrorNamingThePath) {
  testing::TempDir dir;
  const std::string path = dir.path("no/such/dir/f.txt");
  const std::string message = errorOf([&] { writeFileAtomically(path, "x"); });
  EXPECT_EQ(message, path + ": cannot write: No such file or directory");
  EXPECT_TRUE(entries(dir.path("")).empty());
}

TEST(AtomicFile, AFailedRenameLeavesNothingBehind) {
  // the target is a directory with a file in it: rename(2) refuses to replace it
  testing::TempDir dir;
  dir.write("target/inside.txt", "keep");
  const std::string path = dir.path("target");
  const std::string message = errorOf([&] { writeFileAtomically(path, "text"); });
  EXPECT_NE(message.find(path + ": cannot rename into place: "), std::string::npos) << message;
  EXPECT_EQ(entries(dir.path("")), std::vector<std::string>{"target"});
  EXPECT_EQ(testing::readText(dir.path("target/inside.txt")), "keep");
}

TEST(AtomicFile, AFailedWriteLeavesNothingBehindAndTheOldFileAsItWas) {
  // a file size limit makes write(2) fail part-way (EFBIG; SIGXFSZ ignored)
  testing::TempDir dir;
  const std::string path = dir.write("old.txt", "the previous content");
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previousHandler = ::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string message = errorOf([&] { writeFileAtomically(path, std::string(100000, 'x')); });
  ::setrlimit(RLIMIT_FSIZE, &saved);
  ::signal(SIGXFSZ, previousHandler);
  EXPECT_EQ(message, path + ": cannot write: File too large");
  EXPECT_EQ(entries(dir.path("")), std::vector<std::string>{"old.txt"});
  EXPECT_EQ(testing::readText(path), "the previous content");
}

}  // namespace
}  // namespace fleet
