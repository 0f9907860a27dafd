// The content hash of input files: the FNV-1a 64 reference values, files and refusals.

#include "fleet/core/content_hash.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "fleet/core/diagnostic.hpp"

namespace fleet {
namespace {

TEST(ContentHash, Fnv1aReferenceValues) {
  EXPECT_EQ(hex64(fnv1a64("")), "cbf29ce484222325");
  EXPECT_EQ(hex64(fnv1a64("a")), "af63dc4c8601ec8c");
  EXPECT_EQ(hex64(fnv1a64("foobar")), "85944171f73967e8");
  // continuing from a seed hashes the concatenation
  EXPECT_EQ(fnv1a64("bar", fnv1a64("foo")), fnv1a64("foobar"));
}

TEST(ContentHash, FilesByTheirBytes) {
  const std::string path =
      ::testing::TempDir() + "content_hash_test_" + std::to_string(getpid()) + ".map";
  std::ofstream(path, std::ios::binary) << "foobar";
  EXPECT_EQ(contentHash(path), "85944171f73967e8");
  // one byte more than the 64 KiB read buffer, and a NUL inside
  std::string big(65537, 'x');
  big[100] = '\0';
  std::ofstream(path, std::ios::binary | std::ios::trunc) << big;
  EXPECT_EQ(contentHash(path), hex64(fnv1a64(big)));
  big[65536] = 'y';
  std::ofstream(path, std::ios::binary | std::ios::trunc) << big;
  EXPECT_EQ(contentHash(path), hex64(fnv1a64(big)));
  std::remove(path.c_str());
}

TEST(ContentHash, RefusesMissingAndNonRegularFiles) {
  EXPECT_THROW(contentHash(::testing::TempDir() + "content_hash_missing.map"), InputError);
  EXPECT_THROW(contentHash(::testing::TempDir()), InputError);  // a directory
  try {
    contentHash("/dev/zero");  // would never end if read
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/zero: is not a regular file");
  }
}

}  // namespace
}  // namespace fleet
