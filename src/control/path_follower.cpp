#include "fleet/control/path_follower.hpp"

#include "fleet/core/polyline.hpp"

#include <algorithm>
#include <cassert>
#include <iterator>

namespace fleet {
namespace {

// When a step would stop this close (cells) short of the end, it goes to the end instead:
// summing speed * dt step by step drifts by ~1e-13, which would otherwise leave a spurious
// extra micro-step (e.g. 301 steps instead of 300 for 5 cells at 1 cell/s and dt = 1/60).
constexpr double kEndSnap = 1e-9;

// Drift up to this far (cells) off the path point is corrected within one step; beyond it the
// robot was pushed and returns at its fixed speed instead of jumping back.
constexpr double kTrackingMargin = 0.05;

}  // namespace

PathFollower::PathFollower(double speed) : speed_(speed) {
  assert(speed > 0.0);
}

void PathFollower::setPath(std::vector<Vec2> waypoints) {
  buildArcLength(waypoints, waypoints_, cumulative_);
  length_ = cumulative_.empty() ? 0.0 : cumulative_.back();
  progress_ = 0.0;
}

Vec2 PathFollower::command(const Vec2& position, double dt, bool halted, double stopAt) {
  if (halted || done() || dt <= 0.0) return Vec2::Zero();  // dt <= 0: nothing to command
  double next = progress_ + speed_ * dt;
  if (next >= length_ - kEndSnap) next = length_;
  if (next > stopAt) next = std::max(progress_, stopAt);
  const Vec2 offset = pointAt(next) - position;
  if (offset.norm() > speed_ * dt + kTrackingMargin) {
    // pushed off the path (a contact): head back to where it should be, at the fixed speed,
    // without walking on along the path
    const Vec2 back = pointAt(progress_) - position;
    const double distance = back.norm();
    return distance <= speed_ * dt ? Vec2(back / dt) : Vec2(back * (speed_ / distance));
  }
  progress_ = next;
  return offset / dt;
}

std::size_t PathFollower::nextWaypoint() const {
  return firstPointBeyond(cumulative_, progress_ + 1e-9);
}

std::vector<Vec2> PathFollower::remainingFrom(const Vec2& position) const {
  std::vector<Vec2> points{position};
  points.insert(points.end(), waypoints_.begin() + static_cast<std::ptrdiff_t>(nextWaypoint()),
                waypoints_.end());
  return points;
}

Vec2 PathFollower::pointAt(double s) const {
  return pointAlong(waypoints_, cumulative_, s);
}

}  // namespace fleet
