#include "fleet/coordination/timed_path.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace fleet {

PathBox boxOf(const TimedPath& path, double from, double grow) {
  const Vec2 start = path.at(from);
  PathBox b{start, start};
  for (const TimedPoint& p : path.points)
    if (p.time > from) {
      b.lo = b.lo.cwiseMin(p.position);
      b.hi = b.hi.cwiseMax(p.position);
    }
  const Vec2 g(grow, grow);
  return {b.lo - g, b.hi + g};
}

bool linearWindow(double d0, double d1, double h, double& lo, double& hi) {
  const double w = d1 - d0;
  if (w == 0.0) {
    lo = 0.0;
    hi = 1.0;
    return std::abs(d0) < h;
  }
  const double ta = (-h - d0) / w;
  const double tb = (h - d0) / w;
  lo = std::max(0.0, std::min(ta, tb));
  hi = std::min(1.0, std::max(ta, tb));
  return lo < hi;
}

Vec2 TimedPath::at(double t) const {
  if (points.empty()) return Vec2::Zero();
  if (t <= points.front().time) return points.front().position;
  if (t >= points.back().time) return points.back().position;
  const auto it = std::upper_bound(points.begin(), points.end(), t,
                                   [](double v, const TimedPoint& p) { return v < p.time; });
  const TimedPoint& b = *it;
  const TimedPoint& a = *std::prev(it);
  const double span = b.time - a.time;
  if (!(span > 0.0)) return b.position;
  return a.position + (b.position - a.position) * ((t - a.time) / span);
}

double TimedPath::haltedSeconds() const {
  double halted = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i)
    if (points[i].position == points[i - 1].position) halted += points[i].time - points[i - 1].time;
  return halted;
}

double TimedPath::length() const {
  double total = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i)
    total += (points[i].position - points[i - 1].position).norm();
  return total;
}

void compress(TimedPath& path) {
  std::vector<TimedPoint>& p = path.points;
  std::vector<TimedPoint> out;
  for (const TimedPoint& q : p) {
    if (!out.empty() && q.time <= out.back().time &&
        (q.position - out.back().position).norm() < 1e-12)
      continue;  // a duplicate
    if (out.size() >= 2) {
      const TimedPoint& a = out[out.size() - 2];
      const TimedPoint& b = out.back();
      const double d1 = b.time - a.time;
      const double d2 = q.time - b.time;
      if (d1 > 0.0 && d2 > 0.0) {
        const Vec2 v1 = (b.position - a.position) / d1;
        const Vec2 v2 = (q.position - b.position) / d2;
        if ((v1 - v2).norm() < 1e-9) {
          out.back() = q;
          continue;
        }
      }
    }
    out.push_back(q);
  }
  p = std::move(out);
}

double firstOverlap(const TimedPath& a, const TimedPath& b, double margin, double from, double to) {
  if (a.points.empty() || b.points.empty() || !(to >= from)) return -1.0;
  const double h = 0.5 * (a.size + b.size) + margin;
  // breakpoints: from, every waypoint time of either path inside (from, to), to
  std::vector<double> times{from};
  for (const TimedPath* p : {&a, &b})
    for (const TimedPoint& q : p->points)
      if (q.time > from && q.time < to) times.push_back(q.time);
  const double last = std::max(a.endTime(), b.endTime());
  times.push_back(std::min(to, std::max(from, last)));
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  for (std::size_t i = 0; i + 1 < times.size() || i == 0; ++i) {
    const double t0 = times[i];
    const double t1 = i + 1 < times.size() ? times[i + 1] : t0;
    const Vec2 d0 = a.at(t0) - b.at(t0);
    const Vec2 d1 = a.at(t1) - b.at(t1);
    double lx = 0.0, hx = 0.0, ly = 0.0, hy = 0.0;
    if (!linearWindow(d0.x(), d1.x(), h, lx, hx) || !linearWindow(d0.y(), d1.y(), h, ly, hy)) {
      if (i + 1 >= times.size()) break;
      continue;
    }
    const double lo = std::max(lx, ly);
    const double hi = std::min(hx, hy);
    if (lo < hi || (t1 == t0 && lo <= hi)) return t0 + lo * (t1 - t0);
    if (i + 1 >= times.size()) break;
  }
  // after both have arrived the relative position is constant
  if (to > last) {
    const Vec2 d = a.points.back().position - b.points.back().position;
    if (std::abs(d.x()) < h && std::abs(d.y()) < h) return std::max(from, last);
  }
  return -1.0;
}

}  // namespace fleet
