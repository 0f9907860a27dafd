#include "fleet/control/path_follower.hpp"

#include "fleet/core/polyline.hpp"
#include "fleet/core/tolerances.hpp"

#include <algorithm>
#include <cassert>
#include <iterator>

namespace fleet {
namespace {

// When a step would stop this close (cells) short of the end, it goes to the end instead:
// summing speed * dt step by step drifts by ~1e-13, which would otherwise leave a spurious
// extra micro-step (e.g. 301 steps instead of 300 for 5 cells at 1 cell/s and dt = 1/60).
constexpr double kEndSnap = kLengthEpsilon;

// Drift up to this far (cells) off the path point is corrected within one step; beyond it the
// robot was pushed and returns at its fixed speed instead of jumping back.
constexpr double kTrackingMargin = 0.05;

// The distance along the polyline, within [from, to], of its point nearest to `p` (exact per
// segment; ties: the smallest distance).
double nearestAlong(const std::vector<Vec2>& points, const std::vector<double>& cumulative,
                    double from, double to, const Vec2& p) {
  double best = from;
  double bestDistance = (pointAlong(points, cumulative, from) - p).norm();
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double s0 = std::max(from, cumulative[i - 1]);
    const double s1 = std::min(to, cumulative[i]);
    if (s0 > s1) continue;
    const Vec2 a = points[i - 1];
    const Vec2 d = points[i] - a;
    const double length = cumulative[i] - cumulative[i - 1];
    if (length <= 0.0) continue;
    const double t = std::clamp(cumulative[i - 1] + (p - a).dot(d) / length, s0, s1);
    const double distance = (pointAlong(points, cumulative, t) - p).norm();
    if (distance < bestDistance) {
      best = t;
      bestDistance = distance;
    }
  }
  return best;
}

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
  if (halted || waypoints_.empty() || dt <= 0.0) return Vec2::Zero();  // dt <= 0: nothing to do
  if (done()) {
    // the path is walked but the body is not at its end (pushed, or held back by a contact):
    // back to the end at the fixed speed, landing on it exactly
    const Vec2 back = waypoints_.back() - position;
    const double distance = back.norm();
    if (distance <= kEndSnap) return Vec2::Zero();
    return distance <= speed_ * dt ? Vec2(back / dt) : Vec2(back * (speed_ / distance));
  }
  if (const double off = (pointAt(progress_) - position).norm(); off > kTrackingMargin) {
    // pushed along its path (a drop landing on its back, a robot behind it): it carries on
    // from where it was pushed to instead of returning into what pushed it
    const double s = nearestAlong(waypoints_, cumulative_, progress_,
                                  std::min(length_, progress_ + 2 * off), position);
    if ((pointAt(s) - position).norm() <= kTrackingMargin) progress_ = s;
  }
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
  return firstPointBeyond(cumulative_, progress_ + kLengthEpsilon);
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
