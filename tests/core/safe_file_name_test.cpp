#include "fleet/core/safe_file_name.hpp"

#include <gtest/gtest.h>

#include <string>

namespace fleet {
namespace {

TEST(SafeFileName, SafeNamesAreKeptOthersSanitisedWithAHash) {
  EXPECT_EQ(safeFileName("crossing"), "crossing");
  EXPECT_EQ(safeFileName("random-32-32-10_n5_o0"), "random-32-32-10_n5_o0");
  const std::string escaped = safeFileName("../../escaped_world");
  EXPECT_EQ(escaped.find('/'), std::string::npos);
  EXPECT_NE(escaped.front(), '.');
  EXPECT_EQ(escaped.rfind("_._.._escaped_world-", 0), 0u) << escaped;
  EXPECT_NE(safeFileName("x y"), safeFileName("x_y"));
  EXPECT_EQ(safeFileName("x_y"), "x_y");
  for (const std::string& odd : {std::string(""), std::string("."), std::string(".."),
                                 std::string("/"), std::string(".hidden")}) {
    const std::string s = safeFileName(odd);
    EXPECT_FALSE(s.empty()) << odd;
    EXPECT_NE(s, ".");
    EXPECT_NE(s, "..");
    EXPECT_NE(s.front(), '.') << odd;
    EXPECT_NE(s.front(), '-') << odd;
  }
  // bounded: 64 bytes kept, then the hash suffix; two long names sharing a prefix differ
  const std::string a = safeFileName(std::string(300, 'a'));
  const std::string b = safeFileName(std::string(300, 'a') + "b");
  EXPECT_EQ(a.size(), 64u + 9u);
  EXPECT_NE(a, b);
  // non-ASCII bytes are replaced (the hash keeps names apart)
  EXPECT_NE(safeFileName("Jäy"), safeFileName("Jöy"));
  EXPECT_EQ(safeFileName("J\xc3\xa4y").rfind("J__y-", 0), 0u);
}

TEST(SafeFileName, TheHashSuffixIsTheNamesSha256Prefix) {
  // "a b" -> "a_b-" + the first 8 hex digits of sha256("a b")
  const std::string s = safeFileName("a b");
  ASSERT_EQ(s.size(), 3u + 1u + 8u);
  EXPECT_EQ(s.substr(0, 4), "a_b-");
  EXPECT_EQ(s.find_first_not_of("0123456789abcdef", 4), std::string::npos) << s;
  EXPECT_EQ(safeFileName("a b"), s);  // the same name, the same file name
}

}  // namespace
}  // namespace fleet
