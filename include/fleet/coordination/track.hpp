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

/// True when the footprints overlap at some instant while robot A moves along the chord
/// a0 -> a1 and robot B along b0 -> b1 over the same interval (exact: the Chebyshev distance
/// of the relative position is convex and piecewise linear in time).
bool sweptFootprintsOverlap(const Vec2& a0, const Vec2& a1, double sizeA, const Vec2& b0,
                            const Vec2& b1, double sizeB, double margin);

/// A track sampled once per diagram step: index k means the robot has walked
/// min(k * speed * dt, length).
struct TrackSamples {
  std::vector<double> walked;  ///< distance walked at each index
  std::vector<Vec2> places;    ///< position at each index
  /// The last index (the robot has arrived there).
  int end() const { return static_cast<int>(places.size()) - 1; }
};

/// The number of diagram steps robot `track` needs at `dt` seconds per step (throws
/// std::invalid_argument for a speed <= 0 or more than 10^9 steps).
int stepsToArrive(const RobotTrack& track, double dt);

/// Samples `track` at every step of `dt` seconds up to its arrival.
TrackSamples sampleTrack(const RobotTrack& track, double dt);

}  // namespace fleet
