#pragma once

// A robot's motion in space-time as the team plans it: timed waypoints with linear motion in
// between (a repeated position is a halt). Before its first waypoint a robot stands on it;
// after its last it stays there for good (an arrived robot is an obstacle from then on).

#include <vector>

#include "fleet/core/vec2.hpp"

namespace fleet {

/// One timed waypoint.
struct TimedPoint {
  Vec2 position;      ///< cells (x right, y up)
  double time = 0.0;  ///< simulated seconds
};

/// A robot's schedule: where it is at every time.
struct TimedPath {
  int robot = 0;                   ///< robot id
  double size = 0.8;               ///< footprint side (cells)
  std::vector<TimedPoint> points;  ///< times non-decreasing

  /// Position at time t (the first point before it starts, the last after it ends).
  Vec2 at(double t) const;
  /// Time of the last waypoint (when it arrives for good); 0 for an empty path.
  double endTime() const { return points.empty() ? 0.0 : points.back().time; }
  /// Seconds spent standing still before endTime() (segments of zero length).
  double haltedSeconds() const;
  /// Distance travelled (cells).
  double length() const;
};

/// An axis-aligned box of the floor (cells).
struct PathBox {
  Vec2 lo;  ///< lower-left corner
  Vec2 hi;  ///< upper-right corner
  /// True when the two boxes' interiors overlap.
  bool meets(const PathBox& b) const {
    return lo.x() < b.hi.x() && b.lo.x() < hi.x() && lo.y() < b.hi.y() && b.lo.y() < hi.y();
  }
};

/// The box around everywhere a schedule goes from time `from` on (its position then and every
/// later waypoint), grown by `grow` on every side.
PathBox boxOf(const TimedPath& path, double from, double grow);

/// The open part of tau in [0, 1] where |d0 + (d1 - d0) tau| < h, clipped to [0, 1], as
/// (lo, hi); false when it is empty. One axis of the footprint test on a linear piece.
bool linearWindow(double d0, double d1, double h, double& lo, double& hi);

/// Drops waypoints in the middle of a constant-velocity run (also merges consecutive halts).
void compress(TimedPath& path);

/// The first time in [from, to] at which two schedules' footprints overlap (squares of side
/// size plus `margin` between them, strict, as footprintsOverlap), or a negative value when
/// they never do. Exact: relative motion is piecewise linear.
double firstOverlap(const TimedPath& a, const TimedPath& b, double margin, double from = 0.0,
                    double to = 1e300);

}  // namespace fleet
