#pragma once

// `--param NAME=SPEC` of `fleet sweep`: the values one world key takes, and the grid of
// configurations they span.

#include <cstdint>
#include <string>
#include <vector>

namespace fleet {

/// One swept parameter.
struct SweepParam {
  std::string name;                 ///< dotted world key, e.g. `weights.turn`
  std::string spec;                 ///< as given: `0,0.5,1`, `0:2:0.25` or `random(0,1)`
  std::vector<std::string> values;  ///< canonical value texts (empty for random)
  bool random = false;              ///< `random(lo,hi)`: drawn, see expandConfigurations
  double lo = 0.0;                  ///< random: lower bound
  double hi = 0.0;                  ///< random: upper bound (exclusive)
};

/// Parses `NAME=SPEC`; throws InputError naming `--param` and what is wrong.
SweepParam parseSweepParam(const std::string& text);

/// Canonical text of a value: numbers in shortest round-trip form (`0.50` -> `0.5`), other
/// scalars (`velocity`) as given.
std::string canonicalValue(const std::string& text);

/// Shortest text that reads back as exactly `v` (`%.{6..17}g`).
std::string shortestNumber(double v);

/// Every configuration, as value texts in parameter order: the Cartesian product of the
/// listed and range parameters (first parameter slowest), each combined with `samples` draws
/// of the random parameters (drawn jointly, one std::mt19937_64 seeded with `seed`). Throws
/// InputError if a random parameter is given without samples, or the grid exceeds `maxRuns`.
std::vector<std::vector<std::string>> expandConfigurations(const std::vector<SweepParam>& params,
                                                           int samples, std::uint64_t seed,
                                                           std::size_t maxRuns = 10000000);

/// Orders value texts: both numbers -> numerically, otherwise as text (numbers first).
bool valueLess(const std::string& a, const std::string& b);

/// Parses a number written in full (`1`, `-0.25`, `1e-3`); false for anything else.
bool parseFullNumber(const std::string& text, double& value);

}  // namespace fleet
