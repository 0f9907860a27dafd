#pragma once

namespace fleet {

/// Slack (seconds) when comparing simulated times: they are sums and products of floats
/// (t += dt, step * stepSeconds, length / speed), so two times meant to be equal differ by
/// rounding; compare as `t + kTimeEpsilon >= from`, never `t >= from`.
inline constexpr double kTimeEpsilon = 1e-9;

/// Slack (cells) when comparing lengths and positions (arc length along a path, distances
/// between points, reach around a piece): like times they carry float rounding.
inline constexpr double kLengthEpsilon = 1e-9;

}  // namespace fleet
