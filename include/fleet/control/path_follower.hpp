#pragma once

// The velocity layer: a robot moves along its path at its fixed speed or halts, switching
// instantly (the report's assumptions 6 and 7).

#include <limits>
#include <vector>

#include "fleet/core/vec2.hpp"

namespace fleet {

/// Follows a polyline at a fixed speed, parametrised by the distance walked along it.
class PathFollower {
 public:
  /// A follower at `speed` cells/s (> 0) with no path (it stays put).
  explicit PathFollower(double speed);

  /// Starts a new path (waypoints in cell units; the first is where the robot is now).
  void setPath(std::vector<Vec2> waypoints);
  /// The velocity (cells/s) to command for the next step of dt seconds from `position`:
  /// zero when halted, without a path, or done at the path's end; done elsewhere (pushed off,
  /// or held back), the one back to the end at the fixed speed; otherwise the one that lands
  /// exactly on the path point
  /// `progress() + speed * dt` along it (never past the last waypoint, so no overshoot).
  /// Advances progress() unless halted. Small drift is corrected within the step; a robot
  /// pushed more than 0.05 cells off its path point carries on from there if it was pushed
  /// forward along its path (within 0.05 of a point ahead), else returns to the path point at
  /// the fixed speed first.
  /// It never walks past `stopAt` (cells along the path): a halt planned there.
  Vec2 command(const Vec2& position, double dt, bool halted,
               double stopAt = std::numeric_limits<double>::infinity());

  /// Distance walked along the current path (cells).
  double progress() const { return progress_; }
  /// Length of the current path (cells).
  double length() const { return length_; }
  /// True once progress() reached length() (also true with no path).
  bool done() const { return progress_ >= length_; }
  /// The point at distance s along the path (clamped to its ends).
  Vec2 pointAt(double s) const;
  /// The waypoints of the current path.
  const std::vector<Vec2>& waypoints() const { return waypoints_; }
  /// Index of the first waypoint not yet reached (waypoints().size() when done or empty).
  std::size_t nextWaypoint() const;
  /// The path still ahead: `position` followed by the waypoints not yet reached.
  std::vector<Vec2> remainingFrom(const Vec2& position) const;
  /// Speed in cells/s.
  double speed() const { return speed_; }

 private:
  double speed_;
  std::vector<Vec2> waypoints_;
  std::vector<double> cumulative_;  // distance from the start to each waypoint
  double length_ = 0.0;
  double progress_ = 0.0;
};

}  // namespace fleet
