#include "fleet/coordination/track.hpp"

#include "fleet/core/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

// The Chebyshev distance of the relative position is convex and piecewise linear in t, so its
// minimum lies at an end or where a component or |x| - |y| changes sign; footprintsOverlap is
// asked at that instant (square footprints overlap by Chebyshev distance, whatever its margin
// convention).
bool sweptFootprintsOverlap(const Vec2& a0, const Vec2& a1, double sizeA, const Vec2& b0,
                            const Vec2& b1, double sizeB, double margin) {
  const Vec2 r0 = a0 - b0;
  const Vec2 dr = (a1 - b1) - r0;
  const auto chebyshev = [&](double t) { return (r0 + t * dr).cwiseAbs().maxCoeff(); };
  double bestT = 0.0;
  double best = chebyshev(0.0);
  const auto tryT = [&](double num, double den) {
    if (den == 0.0) return;
    const double t = std::clamp(num / den, 0.0, 1.0);
    const double c = chebyshev(t);
    if (c < best) {
      best = c;
      bestT = t;
    }
  };
  tryT(1.0, 1.0);
  tryT(-r0.x(), dr.x());
  tryT(-r0.y(), dr.y());
  tryT(r0.y() - r0.x(), dr.x() - dr.y());
  tryT(-(r0.x() + r0.y()), dr.x() + dr.y());
  return footprintsOverlap(a0 + bestT * (a1 - a0), sizeA, b0 + bestT * (b1 - b0), sizeB, margin);
}

int stepsToArrive(const RobotTrack& track, double dt) {
  if (!(track.speed > 0.0)) throw std::invalid_argument("coordination: speed must be > 0");
  const double length = track.length();
  const double step = track.speed * dt;
  if (!(length / step < 1e9)) throw std::invalid_argument("coordination: axis too long");
  // the small slack keeps L = n * step from getting an extra index through rounding
  return length > 0.0 ? static_cast<int>(std::ceil(length / step - 1e-9)) : 0;
}

TrackSamples sampleTrack(const RobotTrack& track, double dt) {
  const int end = stepsToArrive(track, dt);
  const double length = track.length();
  const double step = track.speed * dt;
  TrackSamples samples;
  samples.walked.reserve(static_cast<std::size_t>(end) + 1);
  samples.places.reserve(static_cast<std::size_t>(end) + 1);
  for (int k = 0; k <= end; ++k) {
    const double s = std::min(static_cast<double>(k) * step, length);
    samples.walked.push_back(s);
    samples.places.push_back(track.at(s));
  }
  return samples;
}

}  // namespace fleet
