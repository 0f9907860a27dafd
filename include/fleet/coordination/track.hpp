#pragma once

// A robot's path as coordination sees it: a polyline walked at a fixed speed.

#include <vector>

#include "fleet/core/vec2.hpp"

namespace fleet {

/// One robot's path parametrised by distance walked (cells) at a fixed speed.
struct RobotTrack {
  int robot = 0;                   ///< robot id
  std::vector<Vec2> points;        ///< waypoints (cells), consecutive duplicates removed
  std::vector<double> cumulative;  ///< distance from points[0] to each waypoint
  double speed = 1.0;              ///< cells/s, > 0
  double size = 0.8;               ///< footprint side (cells)
  double priority = 1.0;           ///< importance (give-way weight)

  /// Total length (cells).
  double length() const { return cumulative.empty() ? 0.0 : cumulative.back(); }
  /// Position after walking s cells (clamped to the ends).
  Vec2 at(double s) const;
  /// Time to walk the whole track without halting (s).
  double duration() const { return length() / speed; }
};

/// Builds a track (drops consecutive duplicate points, computes cumulative distances).
RobotTrack makeTrack(int robot, const std::vector<Vec2>& points, double speed, double size,
                     double priority = 1.0);

/// True when two square footprints (sides sizeA, sizeB, each grown by margin/2 on every side)
/// centred at a and b overlap: |dx| < h and |dy| < h with h = (sizeA + sizeB)/2 + margin
/// (strict: touching edges do not count).
bool footprintsOverlap(const Vec2& a, double sizeA, const Vec2& b, double sizeB, double margin);

}  // namespace fleet
