#include "fleet/core/diagnostic.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace fleet {
namespace {

TEST(Diagnostic, FormatsFileLineColumnField) {
  const Diagnostic d{{"worlds/x.yaml", 7, 5}, "robots[1].goal", "cell (25,3) is outside"};
  EXPECT_EQ(d.format(), "worlds/x.yaml:7:5: robots[1].goal: cell (25,3) is outside");
}

TEST(Diagnostic, OmitsUnknownLineAndEmptyField) {
  EXPECT_EQ((Diagnostic{{"a.map", 0, 0}, "", "cannot open file"}.format()),
            "a.map: cannot open file");
}

TEST(EditDistance, CountsInsertionsDeletionsSubstitutions) {
  EXPECT_EQ(editDistance("", ""), 0);
  EXPECT_EQ(editDistance("speed", "sped"), 1);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);
}

TEST(NearestWord, SuggestsCloseKeysOnly) {
  const std::vector<std::string> keys{"speed", "size", "priority", "sensor_range"};
  EXPECT_EQ(nearestWord("sped", keys), "speed");
  EXPECT_EQ(nearestWord("prioirty", keys), "priority");
  EXPECT_EQ(nearestWord("zzzzzzzzzzzz", keys), std::nullopt);
}

}  // namespace
}  // namespace fleet
