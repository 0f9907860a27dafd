#include "fleet/core/shortest_number.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace fleet {

// One std::to_chars call gives the shortest digits d1..dn that read back as v and the
// exponent X; they are laid out as %g lays them out: fixed notation when -4 <= X < p with
// p = max(n, 6), else d1.d2..dn e±XX (at least two exponent digits); no trailing zeros.
void appendShortest(std::string& out, double v) {
  char buffer[64];
  if (!std::isfinite(v)) {
    const int n = std::snprintf(buffer, sizeof buffer, "%g", v);
    out.append(buffer, static_cast<std::size_t>(n));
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
