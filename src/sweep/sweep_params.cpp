#include "fleet/sweep/sweep_params.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "fleet/core/diagnostic.hpp"
#include "fleet/core/shortest_number.hpp"

namespace fleet {
namespace {

constexpr std::size_t kMaxValuesPerParam = 100000;

[[noreturn]] void specError(const std::string& param, const std::string& message) {
  throw InputError(Diagnostic{{"fleet", 0, 0}, "--param " + param, message});
}

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t") - begin + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t at = s.find(sep, begin);
    parts.push_back(
        trim(s.substr(begin, at == std::string::npos ? std::string::npos : at - begin)));
    if (at == std::string::npos) return parts;
    begin = at + 1;
  }
}

double numberOf(const std::string& param, const std::string& text, const std::string& what) {
  double v = 0;
  if (!parseFullNumber(text, v)) specError(param, what + " must be a number, got \"" + text + "\"");
  return v;
}

// lo:hi:step, end included when it lands on it (within 1e-9 of a step)
std::vector<std::string> rangeValues(const std::string& param, const std::string& spec) {
  const std::vector<std::string> p = split(spec, ':');
  if (p.size() != 3) specError(param, "a range is START:END:STEP, got \"" + spec + "\"");
  const double lo = numberOf(param, p[0], "range start");
  const double hi = numberOf(param, p[1], "range end");
  const double step = numberOf(param, p[2], "range step");
  if (!(step > 0)) specError(param, "range step must be > 0, got " + p[2]);
  if (hi < lo) specError(param, "range end " + p[1] + " is below its start " + p[0]);
  const double steps = (hi - lo) / step;
  if (steps >= static_cast<double>(kMaxValuesPerParam))
    specError(param, "range " + spec + " has more than 100000 values");
  const auto n = static_cast<long>(std::floor(steps + 1e-9));
  std::vector<std::string> values;
  for (long k = 0; k <= n; ++k) {
    double v = lo + static_cast<double>(k) * step;
    if (std::fabs(v - hi) <= 1e-9 * std::max(1.0, std::fabs(step))) v = hi;  // land on the end
    // drop float drift (0.1 * 3 = 0.30000000000000004): 12 significant digits are kept
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.12g", v);
    values.push_back(shortestNumber(std::strtod(buffer, nullptr)));
  }
  return values;
}

}  // namespace

bool parseFullNumber(const std::string& text, double& value) {
  if (text.empty() || text.find_first_of(" \t\n") != std::string::npos) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value) &&
         text.find_first_of("xXnNiI") == std::string::npos;  // no hex, nan, inf
}

std::string shortestNumber(double v) {
  std::string s = formatShortest(v);
  return s == "-0" ? "0" : s;
}

std::string canonicalValue(const std::string& text) {
  double v = 0;
  return parseFullNumber(text, v) ? shortestNumber(v) : text;
}

SweepParam parseSweepParam(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos)
    specError(text, "expected NAME=SPEC, e.g. weights.turn=0,0.5,1 or weights.turn=0:2:0.25");
  SweepParam p;
  p.name = trim(text.substr(0, eq));
  p.spec = trim(text.substr(eq + 1));
  if (p.name.empty()) specError(text, "missing the NAME before '='");
  for (const std::string& part : split(p.name, '.'))
    if (part.empty()) specError(p.name, "NAME must be a dotted key such as weights.turn");
  if (p.name == "name")
    specError(p.name, "the world's name identifies its runs; it cannot be swept");
  if (p.spec.empty()) specError(p.name, "missing the values after '='");
  if (p.spec.rfind("random(", 0) == 0) {
    if (p.spec.back() != ')') specError(p.name, "expected random(LO,HI), got \"" + p.spec + "\"");
    const std::vector<std::string> bounds = split(p.spec.substr(7, p.spec.size() - 8), ',');
    if (bounds.size() != 2) specError(p.name, "expected random(LO,HI), got \"" + p.spec + "\"");
    p.lo = numberOf(p.name, bounds[0], "random LO");
    p.hi = numberOf(p.name, bounds[1], "random HI");
    if (!(p.hi > p.lo)) specError(p.name, "random(LO,HI) needs LO < HI, got \"" + p.spec + "\"");
    p.random = true;
    return p;
  }
  if (p.spec.find(':') != std::string::npos) {
    p.values = rangeValues(p.name, p.spec);
  } else {
    for (const std::string& v : split(p.spec, ',')) {
      if (v.empty()) specError(p.name, "empty value in the list \"" + p.spec + "\"");
      if (v.find_first_of("|\"=") != std::string::npos)
        specError(p.name, "value \"" + v + "\" may not contain '|', '\"' or '='");
      p.values.push_back(canonicalValue(v));
    }
  }
  for (std::size_t i = 0; i < p.values.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (p.values[i] == p.values[j])
        specError(p.name, "value " + p.values[i] + " is listed twice");
  return p;
}

std::vector<std::vector<std::string>> expandConfigurations(const std::vector<SweepParam>& params,
                                                           int samples, std::uint64_t seed,
                                                           std::size_t maxRuns) {
  bool anyRandom = false;
  std::size_t total = 1;
  for (const SweepParam& p : params) {
    anyRandom = anyRandom || p.random;
    if (!p.random) total *= p.values.size();
    if (total > maxRuns)
      specError(p.name, "the grid has more than " + std::to_string(maxRuns) + " configurations");
  }
  if (anyRandom && samples < 1)
    specError(params.front().name, "random(LO,HI) needs --samples S (S >= 1)");
  const std::size_t draws = anyRandom ? static_cast<std::size_t>(samples) : 1;
  if (total * draws > maxRuns)
    specError(params.front().name,
              "the grid has more than " + std::to_string(maxRuns) + " configurations");

  // the random draws, jointly: row s holds sample s of every random parameter, in order
  std::mt19937_64 rng(seed);
  std::vector<std::vector<std::string>> drawn(draws);
  for (std::size_t s = 0; anyRandom && s < draws; ++s) {
    for (const SweepParam& p : params) {
      if (!p.random) continue;
      const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1), portable
      drawn[s].push_back(shortestNumber(p.lo + (p.hi - p.lo) * unit));
    }
  }

  std::vector<std::vector<std::string>> configs;
  std::vector<std::size_t> digit(params.size(), 0);
  for (std::size_t g = 0; g < total; ++g) {
    for (std::size_t s = 0; s < draws; ++s) {
      std::vector<std::string> values;
      std::size_t r = 0;
      for (std::size_t i = 0; i < params.size(); ++i)
        values.push_back(params[i].random ? drawn[s][r++] : params[i].values[digit[i]]);
      configs.push_back(std::move(values));
    }
    // odometer over the listed parameters, last one fastest
    for (std::size_t i = params.size(); i-- > 0;) {
      if (params[i].random) continue;
      if (++digit[i] < params[i].values.size()) break;
      digit[i] = 0;
    }
  }
  return configs;
}

bool valueLess(const std::string& a, const std::string& b) {
  double x = 0, y = 0;
  const bool an = parseFullNumber(a, x), bn = parseFullNumber(b, y);
  if (an && bn) return x < y || (x == y && a < b);
  if (an != bn) return an;
  return a < b;
}

}  // namespace fleet
