#include "fleet/world/color.hpp"

#include <gtest/gtest.h>

#include <set>
#include <tuple>

namespace fleet {
namespace {

TEST(Color, EveryDocumentedNameParses) {
  for (const char* name : {"red", "green", "blue", "yellow", "orange", "purple", "pink", "cyan",
                           "magenta", "brown", "gray", "grey", "black", "white"})
    EXPECT_TRUE(parseColor(name).has_value()) << name;
  EXPECT_EQ(parseColor("black"), (Rgb{0, 0, 0}));
  EXPECT_EQ(parseColor("white"), (Rgb{255, 255, 255}));
  EXPECT_EQ(parseColor("gray"), parseColor("grey"));
  EXPECT_EQ(parseColor("gray"), (Rgb{128, 128, 128}));  // ObstacleSpec's default colour
}

TEST(Color, NamesAreCaseInsensitive) {
  EXPECT_EQ(parseColor("Red"), parseColor("red"));
  EXPECT_EQ(parseColor("PURPLE"), parseColor("purple"));
}

TEST(Color, HexIsCaseInsensitive) {
  EXPECT_EQ(parseColor("#ff8000"), (Rgb{255, 128, 0}));
  EXPECT_EQ(parseColor("#FF8000"), (Rgb{255, 128, 0}));
  EXPECT_EQ(parseColor("#0a0B0c"), (Rgb{10, 11, 12}));
}

TEST(Color, RejectsOtherText) {
  for (const char* text : {"", "rde", "#12345", "#1234567", "#gg0000", "ff0000", "red ", "#"})
    EXPECT_FALSE(parseColor(text).has_value()) << '"' << text << '"';
}

TEST(Color, DefaultRobotColorsStartRedGreenAndStayDistinct) {
  EXPECT_EQ(defaultRobotColor(0), parseColor("red"));
  EXPECT_EQ(defaultRobotColor(1), parseColor("green"));
  std::set<std::tuple<int, int, int>> seen;
  for (std::size_t i = 0; i < 32; ++i) {
    const Rgb c = defaultRobotColor(i);
    EXPECT_TRUE(seen.insert({c.r, c.g, c.b}).second) << "robot " << i;
    EXPECT_NE(c, (Rgb{255, 255, 255}));  // never invisible on a white background
  }
  EXPECT_EQ(defaultRobotColor(40), defaultRobotColor(40));
}

}  // namespace
}  // namespace fleet
