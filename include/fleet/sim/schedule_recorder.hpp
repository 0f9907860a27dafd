#pragma once

// Each robot's executed motion as timed waypoints (schedule.json): fed once per step with
// where the robot is at the step's start and the velocity it is commanded for the step, it
// keeps a waypoint only where the motion stops being linear.

#include <vector>

#include "fleet/coordination/timed_path.hpp"
#include "fleet/core/vec2.hpp"

namespace fleet {

/// Compresses per-step robot states into TimedPaths: a waypoint at the first state, one at
/// every step boundary where the commanded velocity changes (by more than
/// kVelocityTolerance) or where the position left the current segment's straight line (by
/// more than kPositionTolerance: the physics did not do what was commanded, e.g. a contact),
/// and the final position. Linear motion between waypoints reproduces every recorded
/// position within kPositionTolerance.
class ScheduleRecorder {
 public:
  /// Commanded velocities closer than this (cells/s, per component) count as the same.
  static constexpr double kVelocityTolerance = 1e-9;
  /// Positions farther than this (cells, per component) from the segment start a new one.
  static constexpr double kPositionTolerance = 1e-8;

  /// Records robot `robot` at `time` (seconds, increasing per robot): at `position` (cells),
  /// commanded `velocity` (cells/s) for the step that begins then.
  void record(double time, int robot, const Vec2& position, const Vec2& velocity);

  /// The schedules so far, one per robot id recorded (robots never recorded get none), each
  /// closed by the robot's position `endPositions[id]` at `endTime` (the end of the last
  /// step); `sizes[id]` is the footprint side written into each path (0.8 if missing).
  std::vector<TimedPath> paths(double endTime, const std::vector<Vec2>& endPositions,
                               const std::vector<double>& sizes = {}) const;

 private:
  struct Track {
    std::vector<TimedPoint> points;  // waypoints so far (the first is the segment's start)
    Vec2 velocity = Vec2::Zero();    // the current segment's commanded velocity
    TimedPoint last;                 // the latest state recorded
    bool started = false;
  };
  // true when `p` at `t` is off the track's current segment
  static bool offSegment(const Track& track, double t, const Vec2& p);

  std::vector<Track> tracks_;
};

}  // namespace fleet
