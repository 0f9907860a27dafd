#include "fleet/core/shortest_number.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace fleet {
namespace {

// the definition: the smallest %.{6..17}g that reads back exactly
std::string reference(double v) {
  char buffer[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  return buffer;
}

TEST(ShortestNumber, KnownValues) {
  EXPECT_EQ(formatShortest(0.0), "0");
  EXPECT_EQ(formatShortest(-0.0), "-0");
  EXPECT_EQ(formatShortest(1.0), "1");
  EXPECT_EQ(formatShortest(0.1), "0.1");
  EXPECT_EQ(formatShortest(0.1 * 3), "0.30000000000000004");
  EXPECT_EQ(formatShortest(1.0 / 60.0), "0.016666666666666666");
  EXPECT_EQ(formatShortest(123456.0), "123456");
  EXPECT_EQ(formatShortest(1234567.0), "1234567");  // 7 digits: fixed while X < p
  EXPECT_EQ(formatShortest(1e6), "1e+06");          // 1 digit, p = 6: X = 6 is not < 6
  EXPECT_EQ(formatShortest(1e-5), "1e-05");
  EXPECT_EQ(formatShortest(0.0001), "0.0001");
  EXPECT_EQ(formatShortest(1e21), "1e+21");
  EXPECT_EQ(formatShortest(1.5e-300), "1.5e-300");
  EXPECT_EQ(formatShortest(-267.9), "-267.9");
  EXPECT_EQ(formatShortest(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(formatShortest(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(formatShortest(std::numeric_limits<double>::quiet_NaN()), "nan");
}

TEST(ShortestNumber, AppendsToWhatIsThere) {
  std::string out = "x=";
  appendShortest(out, 2.5);
  out += ',';
  appendShortest(out, -1e100);
  EXPECT_EQ(out, "x=2.5,-1e+100");
}

// powers of two: the doubles below are spaced half as far as those above, where the shortest
// digits (std::to_chars) and the nearest ones of that length (%g) can part (2^-24 is
// 5.9604644775390625e-08 by %g, not to_chars' 16 digits)
TEST(ShortestNumber, EveryPowerOfTwoAndItsNeighboursMatchTheDefinition) {
  for (int k = -1074; k <= 1023; ++k) {
    const double v = std::ldexp(1.0, k);
    for (double x : {v, -v, std::nextafter(v, 0.0), std::nextafter(v, HUGE_VAL)})
      ASSERT_EQ(formatShortest(x), reference(x)) << "2^" << k;
  }
  EXPECT_EQ(formatShortest(std::ldexp(1.0, -24)), "5.9604644775390625e-08");
}

TEST(ShortestNumber, RandomBitPatternsSubnormalsAndStepsMatchTheDefinition) {
  std::mt19937_64 rng(3);
  std::vector<double> values;
  for (int i = 0; i < 5000; ++i) values.push_back(std::bit_cast<double>(rng()));
  for (int i = 0; i < 500; ++i) values.push_back(std::bit_cast<double>(rng() >> 12));  // subnormal
  for (int i = 0; i < 1500; ++i) {
    values.push_back(i / 60.0);
    values.push_back(i * 0.05);
    values.push_back(i * 1e5 + 0.5);
  }
  for (double base : {1e-5, 1e-4, 1e5, 1e6, 1e16, 1e17})
    for (double f : {0.999999, 0.9999995, 1.000001, 9.999999999999999}) values.push_back(base * f);
  for (double v : values) {
    if (std::isnan(v)) continue;  // %g's sign of a NaN is not the point here
    ASSERT_EQ(formatShortest(v), reference(v)) << std::bit_cast<std::uint64_t>(v);
    ASSERT_EQ(std::strtod(formatShortest(v).c_str(), nullptr), v);
  }
}

}  // namespace
}  // namespace fleet
