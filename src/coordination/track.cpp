#include "fleet/coordination/track.hpp"

#include <algorithm>
#include <cmath>

namespace fleet {

Vec2 RobotTrack::at(double s) const {
  if (points.empty()) return Vec2::Zero();
  if (points.size() == 1 || !(s > 0.0)) return points.front();  // also catches NaN
  if (s >= cumulative.back()) return points.back();
  // first waypoint strictly beyond s; the segment is [i - 1, i]
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), s);
  const auto i = static_cast<std::size_t>(it - cumulative.begin());
  const double len = cumulative[i] - cumulative[i - 1];
  const double f = len > 0.0 ? (s - cumulative[i - 1]) / len : 0.0;
  return points[i - 1] + f * (points[i] - points[i - 1]);
}

RobotTrack makeTrack(int robot, const std::vector<Vec2>& points, double speed, double size,
                     double priority) {
  RobotTrack t;
  t.robot = robot;
  t.speed = speed;
  t.size = size;
  t.priority = priority;
  t.points.reserve(points.size());
  t.cumulative.reserve(points.size());
  for (const Vec2& p : points) {
    if (!t.points.empty() && p == t.points.back()) continue;  // exact duplicates only
    t.cumulative.push_back(t.points.empty() ? 0.0
                                            : t.cumulative.back() + (p - t.points.back()).norm());
    t.points.push_back(p);
  }
  return t;
}

// Squares of sides sizeA and sizeB, each grown by margin / 2 on every side (so a side becomes
// size + margin): they overlap iff both centre offsets are below
// h = (sizeA + sizeB) / 2 + margin, strictly.
bool footprintsOverlap(const Vec2& a, double sizeA, const Vec2& b, double sizeB, double margin) {
  const double h = 0.5 * (sizeA + sizeB) + margin;
  return std::abs(a.x() - b.x()) < h && std::abs(a.y() - b.y()) < h;
}

}  // namespace fleet
