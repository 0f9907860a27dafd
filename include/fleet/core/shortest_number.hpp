#pragma once

// The number format of Fleet's CSV outputs and messages (trace.csv, results.csv, sweep
// values, the JUnit report): `%.{p}g` for the smallest p in 6..17 that reads back as the same
// double, so `0.1` stays `0.1`, `1/60` is `0.016666666666666666`, `1e21` is `1e+21`.

#include <string>

namespace fleet {

/// Appends the text `%.{p}g` gives for the smallest p in 6..17 whose text reads back as
/// exactly `v` (non-finite values as `%g` prints them: `inf`, `-inf`, `nan`); `-0` stays `-0`.
void appendShortest(std::string& out, double v);

/// The text appendShortest appends.
std::string formatShortest(double v);

}  // namespace fleet
