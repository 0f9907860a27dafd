// UTF-8 validation and the rules for world and robot names.

#include "fleet/world/text_rules.hpp"

#include <gtest/gtest.h>

#include <string>

namespace fleet {
namespace {

TEST(TextRules, Utf8Validation) {
  EXPECT_FALSE(invalidUtf8At(""));
  EXPECT_FALSE(invalidUtf8At("plain ascii"));
  EXPECT_FALSE(invalidUtf8At("\xc3\xa9t\xc3\xa9 \xe2\x82\xac \xf0\x9f\xa4\x96"));  // été € 🤖
  EXPECT_EQ(invalidUtf8At("ab\xff"), 2u);            // never a lead byte
  EXPECT_EQ(invalidUtf8At("\x80"), 0u);              // a lone continuation byte
  EXPECT_EQ(invalidUtf8At("x\xc3"), 1u);             // truncated
  EXPECT_EQ(invalidUtf8At("\xc3x"), 0u);             // not followed by a continuation
  EXPECT_EQ(invalidUtf8At("\xc0\xaf"), 0u);          // overlong '/'
  EXPECT_EQ(invalidUtf8At("\xe0\x80\xaf"), 0u);      // overlong '/' in three bytes
  EXPECT_EQ(invalidUtf8At("\xed\xa0\x80"), 0u);      // U+D800, a surrogate
  EXPECT_EQ(invalidUtf8At("\xf4\x90\x80\x80"), 0u);  // U+110000, beyond Unicode
  EXPECT_FALSE(invalidUtf8At("\xf4\x8f\xbf\xbf"));   // U+10FFFF, the last code point
}

TEST(TextRules, CodePoints) {
  EXPECT_EQ(codePointCount(""), 0u);
  EXPECT_EQ(codePointCount("abc"), 3u);
  EXPECT_EQ(codePointCount("\xc3\xa9t\xc3\xa9"), 3u);
  EXPECT_EQ(codePointCount("\xf0\x9f\xa4\x96"), 1u);
}

TEST(TextRules, Names) {
  EXPECT_FALSE(nameProblem("Jay"));
  EXPECT_EQ(nameProblem(""), "must not be empty");
  EXPECT_EQ(nameProblem("a\xff"), "is not valid UTF-8");
  EXPECT_EQ(nameProblem(std::string(65, 'a')), "is 65 characters long, longer than 64 characters");
  std::string e64;
  for (int i = 0; i < 64; ++i) e64 += "\xc3\xa9";
  EXPECT_FALSE(nameProblem(e64));
  EXPECT_EQ(nameProblem(std::string("a\0b", 3)), "must not contain control characters");
  EXPECT_EQ(nameProblem("a\x1f"), "must not contain control characters");
  EXPECT_EQ(nameProblem("a\x7f"), "must not contain control characters");
  EXPECT_FALSE(nameProblem("a b,c\"d"));  // robots may be called anything printable
  EXPECT_FALSE(nameProblem("a/b"));
  EXPECT_TRUE(worldNameProblem("a/b"));
  EXPECT_TRUE(worldNameProblem("a\\b"));
  EXPECT_TRUE(worldNameProblem("."));
  EXPECT_TRUE(worldNameProblem(".."));
  EXPECT_FALSE(worldNameProblem("..."));
  EXPECT_FALSE(worldNameProblem("warehouse v2"));
  EXPECT_EQ(worldNameProblem(""), "must not be empty");
}

}  // namespace
}  // namespace fleet
