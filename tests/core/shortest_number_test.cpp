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

// the significant digits of a number's text (no sign, point, leading zeros or exponent)
std::string digitsOf(const std::string& text) {
  std::string d;
  for (char c : text) {
    if (c == 'e') break;
    if (c >= '0' && c <= '9' && !(d.empty() && c == '0')) d += c;
  }
  while (d.size() > 1 && d.back() == '0') d.pop_back();
  return d;
}

bool isPowerOfTwo(double v) {
  int exponent = 0;
  return v != 0.0 && std::frexp(std::abs(v), &exponent) == 0.5;
}

// the text reads back as v; off powers of two and subnormals it is the definition itself
// (the nearest digits of the shortest length that reads back). At a power of two the doubles
// below are spaced half as far as those above, and among subnormals an ulp is large against
// %g's 6 digits: there the shortest digits may be fewer than the definition's (2^-24: 16
// where %g needs 17; the smallest subnormal is 5e-324, not 4.94066e-324)
void expectShortest(double v) {
  const std::string text = formatShortest(v);
  ASSERT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
  const std::string definition = reference(v);
  if (isPowerOfTwo(v) || std::abs(v) < std::numeric_limits<double>::min())
    ASSERT_LE(digitsOf(text).size(), digitsOf(definition).size()) << text << " " << definition;
  else
    ASSERT_EQ(text, definition) << std::bit_cast<std::uint64_t>(v);
}

TEST(ShortestNumber, EveryPowerOfTwoAndItsNeighboursReadBackWithTheFewestDigits) {
  for (int k = -1074; k <= 1023; ++k) {
    const double v = std::ldexp(1.0, k);
    for (double x : {v, -v, std::nextafter(v, 0.0), std::nextafter(v, HUGE_VAL)}) {
      SCOPED_TRACE(k);
      expectShortest(x);
    }
  }
  // Python's repr (shortest round trip, David Gay's algorithm) gives the same digits
  EXPECT_EQ(formatShortest(std::ldexp(1.0, -24)), "5.960464477539063e-08");
  EXPECT_EQ(formatShortest(std::ldexp(1.0, -20)), "9.5367431640625e-07");
  EXPECT_EQ(formatShortest(std::ldexp(1.0, 60)), "1.152921504606847e+18");
  EXPECT_EQ(formatShortest(std::ldexp(1.0, 53)), "9007199254740992");
  EXPECT_EQ(formatShortest(std::numeric_limits<double>::denorm_min()), "5e-324");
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
    expectShortest(v);
  }
}

}  // namespace
}  // namespace fleet
