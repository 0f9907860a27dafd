#include "fleet/core/polyline.hpp"

#include <algorithm>

namespace fleet {

void buildArcLength(const std::vector<Vec2>& input, std::vector<Vec2>& points,
                    std::vector<double>& cumulative) {
  points.clear();
  cumulative.clear();
  points.reserve(input.size());
  cumulative.reserve(input.size());
  for (const Vec2& p : input) {
    if (!points.empty() && p == points.back()) continue;  // exact duplicates only
    cumulative.push_back(points.empty() ? 0.0 : cumulative.back() + (p - points.back()).norm());
    points.push_back(p);
  }
}

std::size_t firstPointBeyond(const std::vector<double>& cumulative, double s) {
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), s);
  return static_cast<std::size_t>(it - cumulative.begin());
}

Vec2 pointAlong(const std::vector<Vec2>& points, const std::vector<double>& cumulative, double s) {
  if (points.empty()) return Vec2::Zero();
  if (points.size() == 1 || !(s > 0.0)) return points.front();  // also catches NaN
  if (s >= cumulative.back()) return points.back();
  // the segment [i - 1, i] holds s
  const std::size_t i = firstPointBeyond(cumulative, s);
  const double length = cumulative[i] - cumulative[i - 1];
  const double f = length > 0.0 ? (s - cumulative[i - 1]) / length : 0.0;
  return points[i - 1] + f * (points[i] - points[i - 1]);
}

}  // namespace fleet
