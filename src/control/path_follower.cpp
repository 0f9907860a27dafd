#include "fleet/control/path_follower.hpp"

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
  waypoints_.clear();
  cumulative_.clear();
  for (const Vec2& w : waypoints) {
    if (!waypoints_.empty() && w == waypoints_.back()) continue;  // zero-length segment
    cumulative_.push_back(waypoints_.empty() ? 0.0
                                             : cumulative_.back() + (w - waypoints_.back()).norm());
    waypoints_.push_back(w);
  }
  length_ = cumulative_.empty() ? 0.0 : cumulative_.back();
  progress_ = 0.0;
}

Vec2 PathFollower::command(const Vec2& position, double dt, bool halted) {
  if (halted || done() || dt <= 0.0) return Vec2::Zero();  // dt <= 0: nothing to command
  double next = progress_ + speed_ * dt;
  if (next >= length_ - kEndSnap) next = length_;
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
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), progress_ + 1e-9);
  return static_cast<std::size_t>(std::distance(cumulative_.begin(), it));
}

Vec2 PathFollower::pointAt(double s) const {
  if (waypoints_.empty()) return Vec2::Zero();  // no path: the origin, by convention
  if (s <= 0.0) return waypoints_.front();
  if (s >= length_) return waypoints_.back();  // exactly the last waypoint
  // First waypoint strictly beyond s; s lies on the segment ending there.
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const auto i = static_cast<std::size_t>(std::distance(cumulative_.begin(), it));
  assert(i > 0 && i < waypoints_.size());
  const double t = (s - cumulative_[i - 1]) / (cumulative_[i] - cumulative_[i - 1]);
  return waypoints_[i - 1] + t * (waypoints_[i] - waypoints_[i - 1]);
}

}  // namespace fleet
