#include "fleet/core/shortest_number.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

namespace fleet {
namespace {

// %.{p}g for the smallest p in 6..17 that reads back as v, the definition itself:
// std::to_chars with a precision prints what printf's %.{p}g prints
void appendByDefinition(std::string& out, double v) {
  char buffer[64];
  char* end = buffer;
  for (int precision = 6; precision <= 17; ++precision) {
    end =
        std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, precision).ptr;
    double back = 0.0;
    std::from_chars(buffer, end, back);
    if (back == v) break;
  }
  out.append(buffer, end);
}

// true for a power of two: the doubles just below it are spaced half as far apart as those
// above, so the shortest digits can lie further from v than the nearest ones of that length
bool powerOfTwo(double v) {
  constexpr std::uint64_t kMantissa = (std::uint64_t{1} << 52) - 1;
  return (std::bit_cast<std::uint64_t>(v) & kMantissa) == 0;
}

}  // namespace

// One std::to_chars call in the usual case: the shortest round-trip digits d1..dn and
// exponent X, laid out as %g lays them out. %.{p}g with p = max(n, 6) prints exactly those
// digits (padded with zeros it then strips): with p = n the correctly rounded n digits are the
// shortest ones (the nearest n-digit number is at least as close as the shortest, and the
// interval that reads back as v is symmetric), and with p > n the value lies within half an
// ulp of the n-digit number, far from any rounding boundary at p <= 17 digits. Powers of two
// (asymmetric interval) and subnormals (an ulp is not tiny against 6 digits) take the
// definition itself. %g chooses fixed notation when -4 <= X < p, else d1.d2..dn e±XX (at
// least two exponent digits); no trailing zeros.
void appendShortest(std::string& out, double v) {
  char buffer[64];
  if (!std::isfinite(v)) {
    const int n = std::snprintf(buffer, sizeof buffer, "%g", v);
    out.append(buffer, static_cast<std::size_t>(n));
    return;
  }
  const double magnitude = std::abs(v);
  // a power of two from 1 to 2^53 is an integer of at most 16 digits, printed exactly either way
  const bool exactInteger = magnitude >= 1.0 && magnitude <= 0x1p53;
  if (v != 0.0 &&
      ((powerOfTwo(v) && !exactInteger) || magnitude < std::numeric_limits<double>::min())) {
    appendByDefinition(out, v);
    return;
  }
  const char* end =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::scientific).ptr;
  // buffer: [-]d[.ddd]e(+|-)XX[X]
  const char* c = buffer;
  const bool negative = *c == '-';
  if (negative) ++c;
  char digits[20];
  int n = 0;
  for (; *c != 'e'; ++c)
    if (*c != '.') digits[n++] = *c;
  ++c;  // 'e'
  const bool negativeExponent = *c == '-';
  ++c;
  int exponent = 0;
  for (; c != end; ++c) exponent = exponent * 10 + (*c - '0');
  if (negativeExponent) exponent = -exponent;
  const int precision = std::max(n, 6);

  char text[64];
  char* t = text;
  if (negative) *t++ = '-';
  if (exponent >= -4 && exponent < precision) {
    if (exponent >= 0) {
      for (int i = 0; i <= exponent; ++i) *t++ = i < n ? digits[i] : '0';
      if (n > exponent + 1) {
        *t++ = '.';
        for (int i = exponent + 1; i < n; ++i) *t++ = digits[i];
      }
    } else {
      *t++ = '0';
      *t++ = '.';
      for (int i = -1; i > exponent; --i) *t++ = '0';
      for (int i = 0; i < n; ++i) *t++ = digits[i];
    }
  } else {
    *t++ = digits[0];
    if (n > 1) {
      *t++ = '.';
      for (int i = 1; i < n; ++i) *t++ = digits[i];
    }
    *t++ = 'e';
    *t++ = exponent < 0 ? '-' : '+';
    const int e = exponent < 0 ? -exponent : exponent;
    if (e >= 100) *t++ = static_cast<char>('0' + e / 100);
    *t++ = static_cast<char>('0' + e / 10 % 10);
    *t++ = static_cast<char>('0' + e % 10);
  }
  out.append(text, static_cast<std::size_t>(t - text));
}

std::string formatShortest(double v) {
  std::string out;
  appendShortest(out, v);
  return out;
}

}  // namespace fleet
