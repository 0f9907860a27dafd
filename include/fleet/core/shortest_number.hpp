#pragma once

// The number format of Fleet's CSV outputs and messages (trace.csv, results.csv, sweep
// values, the JUnit report): the shortest digits that read back as the same double
// (std::to_chars), laid out as `%g` lays them out, so `0.1` stays `0.1`, `1/60` is
// `0.016666666666666666`, `1e21` is `1e+21`.

#include <string>

namespace fleet {

/// Appends the shortest digits that read back as exactly `v`, in `%.{p}g` layout with
/// p = max(digits, 6) (non-finite values as `%g` prints them: `inf`, `-inf`, `nan`); `-0`
/// stays `-0`.
void appendShortest(std::string& out, double v);

/// The text appendShortest appends.
std::string formatShortest(double v);

}  // namespace fleet
