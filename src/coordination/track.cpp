#include "fleet/coordination/track.hpp"

#include "fleet/core/polyline.hpp"

#include <algorithm>
#include <cmath>

namespace fleet {

Vec2 RobotTrack::at(double s) const {
  return pointAlong(points, cumulative, s);
}

RobotTrack makeTrack(int robot, const std::vector<Vec2>& points, double speed, double size,
                     double priority) {
  RobotTrack t;
  t.robot = robot;
  t.speed = speed;
  t.size = size;
  t.priority = priority;
  buildArcLength(points, t.points, t.cumulative);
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
