#include "fleet/coordination/schedule_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleet {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One piece of linear motion: from `a` at time ta to `b` at time tb (ta <= tb).
struct Segment {
  Vec2 a;
  Vec2 b;
  double ta = 0.0;
  double tb = 0.0;
  double timeAt(double tau) const { return ta + tau * (tb - ta); }
};

// The earliest tau in [0, 1] (an infimum) at which the centre's coordinate v0 + (v1 - v0) tau
// is below `low` or above `high`, or +infinity.
double firstEscape(double v0, double v1, double low, double high) {
  if (v0 < low || v0 > high) return 0.0;
  double tau = kInf;
  if (v1 < low) tau = std::min(tau, (low - v0) / (v1 - v0));
  if (v1 > high) tau = std::min(tau, (high - v0) / (v1 - v0));
  return std::isfinite(tau) ? std::clamp(tau, 0.0, 1.0) : tau;  // rounding stays in the leg
}

// The integer range of cells c whose unit square [c - 0.5, c + 0.5] strictly overlaps the
// interval (lo, hi), clipped to [0, n - 1]; empty when first > last.
void cellRange(double lo, double hi, int n, int& first, int& last) {
  const double f = std::floor(lo - 0.5) + 1.0;  // smallest integer > lo - 0.5
  const double l = std::ceil(hi + 0.5) - 1.0;   // largest integer < hi + 0.5
  first = static_cast<int>(std::clamp(f, 0.0, static_cast<double>(n)));
  last = static_cast<int>(std::clamp(l, -1.0, static_cast<double>(n - 1)));
}

// The pieces of a robot's motion from t = 0 on: standing on its first waypoint until its
// time, then every leg (times before 0 clipped away).
std::vector<Segment> segmentsOf(const TimedPath& p) {
  std::vector<Segment> out;
  if (p.points.empty()) return out;
  const TimedPoint& first = p.points.front();
  if (first.time >= 0.0) out.push_back({first.position, first.position, 0.0, first.time});
  for (std::size_t k = 1; k < p.points.size(); ++k) {
    const TimedPoint& a = p.points[k - 1];
    const TimedPoint& b = p.points[k];
    if (b.time < 0.0) continue;
    if (a.time < 0.0) {
      out.push_back({p.at(0.0), b.position, 0.0, b.time});
    } else {
      out.push_back({a.position, b.position, a.time, b.time});
    }
  }
  if (out.empty()) {  // every waypoint before t = 0: it stands on the last one
    const Vec2 last = p.points.back().position;
    out.push_back({last, last, 0.0, 0.0});
  }
  return out;
}

// a bounding box of a robot's whole motion, grown by `grow` (one that meets nothing when the
// robot has no path)
PathBox wholeBoxOf(const TimedPath& p, double grow) {
  if (p.points.empty()) return {Vec2::Constant(kInf), Vec2::Constant(-kInf)};
  return boxOf(p, -kInf, grow);
}

}  // namespace

std::optional<ScheduleViolation> firstMapViolation(const Grid<std::uint8_t>& blocked,
                                                   const TimedPath& robot) {
  const double h = 0.5 * robot.size;
  const int w = blocked.width();
  const int ht = blocked.height();
  std::optional<ScheduleViolation> best;
  const auto offer = [&](ScheduleViolation::Kind kind, double t, const Vec2& place, Cell cell) {
    if (best && !(t < best->time)) return;
    best = ScheduleViolation{kind, robot.robot, -1, t, place, cell};
  };
  for (const Segment& s : segmentsOf(robot)) {
    if (best && s.ta >= best->time) break;  // segments are in time order
    const auto placeAt = [&](double tau) { return Vec2(s.a + (s.b - s.a) * tau); };
    // outside: the footprint reaches beyond [-0.5, w - 0.5] x [-0.5, h - 0.5]
    const double escape = std::min(firstEscape(s.a.x(), s.b.x(), h - 0.5, w - 0.5 - h),
                                   firstEscape(s.a.y(), s.b.y(), h - 0.5, ht - 0.5 - h));
    if (escape <= 1.0)
      offer(ScheduleViolation::Kind::Outside, s.timeAt(escape), placeAt(escape), {});
    // blocked cells near the segment's swept box, row-major (ties: the lowest row, then x)
    int x0, x1, y0, y1;
    cellRange(std::min(s.a.x(), s.b.x()) - h, std::max(s.a.x(), s.b.x()) + h, w, x0, x1);
    cellRange(std::min(s.a.y(), s.b.y()) - h, std::max(s.a.y(), s.b.y()) + h, ht, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        if (!blocked.at(x, y)) continue;
        double lx, hx, ly, hy;
        if (!linearWindow(s.a.x() - x, s.b.x() - x, h + 0.5, lx, hx) ||
            !linearWindow(s.a.y() - y, s.b.y() - y, h + 0.5, ly, hy))
          continue;
        const double lo = std::max(lx, ly);
        const double hi = std::min(hx, hy);
        if (lo < hi || (s.ta == s.tb && lo <= hi))
          offer(ScheduleViolation::Kind::Blocked, s.timeAt(lo), placeAt(lo), Cell{x, y});
      }
  }
  return best;
}

std::optional<ScheduleViolation> checkSchedule(const Grid<std::uint8_t>& blocked,
                                               const std::vector<TimedPath>& robots,
                                               double margin) {
  std::optional<ScheduleViolation> best;
  for (const TimedPath& r : robots) {
    const std::optional<ScheduleViolation> v = firstMapViolation(blocked, r);
    if (v && (!best || v->time < best->time)) best = v;
  }
  // pairs whose whole motions come close enough; each checked only up to the best so far
  std::vector<PathBox> boxes;
  for (const TimedPath& r : robots) boxes.push_back(wholeBoxOf(r, 0.5 * r.size + 0.5 * margin));
  for (std::size_t i = 0; i < robots.size(); ++i)
    for (std::size_t j = i + 1; j < robots.size(); ++j) {
      if (!boxes[i].meets(boxes[j])) continue;
      const double to = best ? best->time : 1e300;
      const double t = firstOverlap(robots[i], robots[j], margin, 0.0, to);
      if (t < 0.0 || (best && !(t < best->time))) continue;
      const Vec2 place = 0.5 * (robots[i].at(t) + robots[j].at(t));
      best = ScheduleViolation{
          ScheduleViolation::Kind::Collision, robots[i].robot, robots[j].robot, t, place, {}};
    }
  return best;
}

}  // namespace fleet
