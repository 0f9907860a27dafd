#include "fleet/core/content_hash.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "fleet/core/diagnostic.hpp"

namespace fleet {
namespace {

TEST(ContentHash, Sha256MatchesTheFipsVectors) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // a million 'a': many blocks, and padding that needs a block of its own at 55/56/64 bytes
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  EXPECT_EQ(sha256Hex(std::string(55, 'a')),
            "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(sha256Hex(std::string(64, 'a')),
            "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}

TEST(ContentHash, FileHashIsTheHashOfItsBytesAndRefusesNonRegularFiles) {
  const std::string path = ::testing::TempDir() + "content_hash_file.txt";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::fputs("abc", f);
  std::fclose(f);
  EXPECT_EQ(sha256OfFile(path), sha256Hex("abc"));
  EXPECT_THROW(sha256OfFile("/dev/zero"), std::runtime_error);  // would never end
  EXPECT_THROW(sha256OfFile(path + ".missing"), std::runtime_error);
}

TEST(ContentHash, InputFilesByTheirBytesOrAnInputError) {
  const std::string path =
      ::testing::TempDir() + "content_hash_test_" + std::to_string(getpid()) + ".map";
  std::ofstream(path, std::ios::binary) << "abc";
  EXPECT_EQ(contentHash(path), sha256Hex("abc"));
  // one byte more than the 64 KiB read buffer, and a NUL inside
  std::string big(65537, 'x');
  big[100] = '\0';
  std::ofstream(path, std::ios::binary | std::ios::trunc) << big;
  EXPECT_EQ(contentHash(path), sha256Hex(big));
  std::remove(path.c_str());
  EXPECT_THROW(contentHash(::testing::TempDir() + "content_hash_missing.map"), InputError);
  EXPECT_THROW(contentHash(::testing::TempDir()), InputError);  // a directory
  try {
    contentHash("/dev/zero");  // would never end if read
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/zero: not a regular file");
  }
}

}  // namespace
}  // namespace fleet
