#include "fleet/sim/schedule_recorder.hpp"

#include <cassert>
#include <cmath>

namespace fleet {
namespace {

bool differ(const Vec2& a, const Vec2& b, double tolerance) {
  return std::abs(a.x() - b.x()) > tolerance || std::abs(a.y() - b.y()) > tolerance;
}

}  // namespace

bool ScheduleRecorder::offSegment(const Track& track, double t, const Vec2& p) {
  const TimedPoint& start = track.points.back();
  const Vec2 expected = start.position + track.velocity * (t - start.time);
  return differ(p, expected, kPositionTolerance);
}

void ScheduleRecorder::record(double time, int robot, const Vec2& position, const Vec2& velocity) {
  assert(robot >= 0);
  if (static_cast<std::size_t>(robot) >= tracks_.size())
    tracks_.resize(static_cast<std::size_t>(robot) + 1);
  Track& track = tracks_[static_cast<std::size_t>(robot)];
  const TimedPoint here{position, time};
  if (!track.started) {
    track.points.push_back(here);
    track.velocity = velocity;
    track.last = here;
    track.started = true;
    return;
  }
  assert(time > track.last.time);
  if (offSegment(track, time, position)) {
    // the last step did not follow the command (the physics pushed the robot): that step
    // becomes a segment of its own, from the previous state to this one
    if (track.last.time > track.points.back().time) track.points.push_back(track.last);
    const std::size_t n = track.points.size();
    if (n >= 2 && !differ(track.points[n - 2].position, position, kPositionTolerance) &&
        !differ(track.points[n - 1].position, position, kPositionTolerance)) {
      // still standing where the last segment stood (wedged: commanded on, held by a contact):
      // that standing segment just gets longer, so a long wedge keeps memory flat
      track.points.back() = here;
    } else {
      track.points.push_back(here);
    }
    track.velocity = velocity;
  } else if (differ(velocity, track.velocity, kVelocityTolerance)) {
    track.points.push_back(here);
    track.velocity = velocity;
  }
  track.last = here;
}

std::vector<TimedPath> ScheduleRecorder::paths(double endTime,
                                               const std::vector<Vec2>& endPositions,
                                               const std::vector<double>& sizes) const {
  std::vector<TimedPath> out;
  for (std::size_t id = 0; id < tracks_.size(); ++id) {
    const Track& track = tracks_[id];
    if (!track.started) continue;
    TimedPath path;
    path.robot = static_cast<int>(id);
    if (id < sizes.size()) path.size = sizes[id];
    path.points = track.points;
    if (id < endPositions.size() && endTime > track.last.time) {
      const Vec2& end = endPositions[id];
      if (offSegment(track, endTime, end) && track.last.time > path.points.back().time)
        path.points.push_back(track.last);
      path.points.push_back({end, endTime});
    } else if (track.last.time > path.points.back().time) {
      path.points.push_back(track.last);  // no end state: close at the latest one
    }
    out.push_back(std::move(path));
  }
  return out;
}

}  // namespace fleet
