// `--param NAME=SPEC` parsing and the grid of configurations.

#include <gtest/gtest.h>

#include <set>

#include "fleet/core/diagnostic.hpp"
#include "fleet/sweep/sweep_params.hpp"
#include "support/thrown_error.hpp"

namespace fleet {
namespace {

std::string errorOf(const std::string& text) {
  return testing::thrownError([&] { parseSweepParam(text); });
}

TEST(SweepParams, ListsAreCanonicalised) {
  const SweepParam p = parseSweepParam("weights.turn=0, 0.50,1e0,velocity");
  EXPECT_EQ(p.name, "weights.turn");
  EXPECT_EQ(p.values, (std::vector<std::string>{"0", "0.5", "1", "velocity"}));
}

TEST(SweepParams, RangeIncludesTheEndWithoutFloatDrift) {
  EXPECT_EQ(parseSweepParam("a.b=0:2:0.25").values.size(), 9u);
  EXPECT_EQ(parseSweepParam("a.b=0:0.3:0.1").values,
            (std::vector<std::string>{"0", "0.1", "0.2", "0.3"}));
  EXPECT_EQ(parseSweepParam("a.b=0:1:0.3").values,
            (std::vector<std::string>{"0", "0.3", "0.6", "0.9"}));  // 1 is not on the grid
  EXPECT_EQ(parseSweepParam("a.b=1:1:0.5").values, (std::vector<std::string>{"1"}));
}

TEST(SweepParams, BadSpecsNameTheParameter) {
  EXPECT_NE(errorOf("weights.turn").find("expected NAME=SPEC"), std::string::npos);
  EXPECT_NE(errorOf("weights.turn=").find("--param weights.turn"), std::string::npos);
  EXPECT_NE(errorOf("weights.turn=0:1").find("START:END:STEP"), std::string::npos);
  EXPECT_NE(errorOf("weights.turn=0:1:0").find("step must be > 0"), std::string::npos);
  EXPECT_NE(errorOf("weights.turn=2:1:1").find("below its start"), std::string::npos);
  EXPECT_NE(errorOf("weights.turn=0:x:1").find("must be a number"), std::string::npos);
  EXPECT_NE(errorOf("weights.turn=random(1,0)").find("LO < HI"), std::string::npos);
  EXPECT_NE(errorOf("weights.turn=1,,2").find("empty value"), std::string::npos);
  EXPECT_NE(errorOf("weights.turn=1,1.0").find("listed twice"), std::string::npos);
  EXPECT_NE(errorOf("weights..turn=1").find("dotted key"), std::string::npos);
  EXPECT_NE(errorOf("name=a,b").find("cannot be swept"), std::string::npos);
}

TEST(SweepParams, GridIsTheCartesianProductFirstParameterSlowest) {
  const auto configs =
      expandConfigurations({parseSweepParam("a.x=1,2"), parseSweepParam("a.y=0:1:0.5")}, 0, 1);
  ASSERT_EQ(configs.size(), 6u);
  EXPECT_EQ(configs[0], (std::vector<std::string>{"1", "0"}));
  EXPECT_EQ(configs[1], (std::vector<std::string>{"1", "0.5"}));
  EXPECT_EQ(configs[5], (std::vector<std::string>{"2", "1"}));
}

TEST(SweepParams, RandomDrawsAreSeededJointAndInRange) {
  const std::vector<SweepParam> params{parseSweepParam("a.x=random(0,2)"),
                                       parseSweepParam("a.y=random(-1,1)"),
                                       parseSweepParam("a.z=1,2")};
  const auto first = expandConfigurations(params, 5, 42);
  EXPECT_EQ(first, expandConfigurations(params, 5, 42));
  EXPECT_NE(first, expandConfigurations(params, 5, 43));
  ASSERT_EQ(first.size(), 10u);  // 5 joint draws x 2 listed values
  std::set<std::string> xs;
  for (const auto& c : first) {
    double x = 0, y = 0;
    ASSERT_TRUE(parseFullNumber(c[0], x));
    ASSERT_TRUE(parseFullNumber(c[1], y));
    EXPECT_TRUE(x >= 0 && x < 2);
    EXPECT_TRUE(y >= -1 && y < 1);
    EXPECT_EQ(canonicalValue(c[0]), c[0]);  // printed shortest round-trip
    xs.insert(c[0]);
  }
  EXPECT_EQ(xs.size(), 5u);
  EXPECT_THROW(expandConfigurations(params, 0, 1), InputError);  // random needs --samples
}

TEST(SweepParams, ValuesOrderNumericallyThenAsText) {
  EXPECT_TRUE(valueLess("2", "10"));
  EXPECT_TRUE(valueLess("-1", "0.5"));
  EXPECT_TRUE(valueLess("10", "combined"));
  EXPECT_TRUE(valueLess("combined", "velocity"));
}

}  // namespace
}  // namespace fleet
