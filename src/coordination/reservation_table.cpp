#include "fleet/coordination/reservation_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fleet/core/tolerances.hpp"

namespace fleet {
namespace {

constexpr double kFeasible = 1e-9;  // constraint slack accepted at a polygon vertex

// The part of [xlo, xhi] where |a + b x| < h, as lo < hi; false when it is empty.
bool window(double a, double b, double h, double xlo, double xhi, double& lo, double& hi) {
  if (b == 0.0) {
    if (!(std::abs(a) < h)) return false;
    lo = xlo;
    hi = xhi;
    return lo < hi;
  }
  const double ta = (-h - a) / b;
  const double tb = (h - a) / b;
  lo = std::max(xlo, std::min(ta, tb));
  hi = std::min(xhi, std::max(ta, tb));
  return lo < hi;
}

// One half-plane a*sigma + b*tau <= e.
struct HalfPlane {
  double a, b, e;
};

// The range of tau over the polygon {(sigma, tau) : every half-plane holds} (bounded), by
// enumerating its vertices; false when the polygon is empty or has no extent in tau.
bool tauRange(const HalfPlane* hp, int n, double& lo, double& hi) {
  lo = kNever;
  hi = -kNever;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double det = hp[i].a * hp[j].b - hp[i].b * hp[j].a;
      if (std::abs(det) < 1e-14) continue;
      const double sigma = (hp[i].e * hp[j].b - hp[i].b * hp[j].e) / det;
      const double tau = (hp[i].a * hp[j].e - hp[i].e * hp[j].a) / det;
      bool ok = true;
      for (int k = 0; k < n && ok; ++k) {
        const double scale = 1.0 + std::abs(hp[k].e);
        ok = hp[k].a * sigma + hp[k].b * tau <= hp[k].e + kFeasible * scale;
      }
      if (!ok) continue;
      lo = std::min(lo, tau);
      hi = std::max(hi, tau);
    }
  return lo < hi;
}

}  // namespace

void mergeIntervals(std::vector<TimeInterval>& v) {
  std::sort(v.begin(), v.end(), [](const TimeInterval& a, const TimeInterval& b) {
    return a.lo != b.lo ? a.lo < b.lo : a.hi < b.hi;
  });
  std::size_t out = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (out > 0 && v[i].lo < v[out - 1].hi) {
      v[out - 1].hi = std::max(v[out - 1].hi, v[i].hi);
    } else {
      v[out++] = v[i];
    }
  }
  v.resize(out);
}

ReservationTable::ReservationTable(int width, int height, double margin, double maxSize, double pad)
    : width_(width),
      height_(height),
      margin_(margin),
      maxSize_(maxSize),
      pad_(pad),
      byCell_(static_cast<std::size_t>(std::max(0, width * height))),
      parkedByCell_(byCell_.size()),
      longest_(byCell_.size(), 0.0) {}

void ReservationTable::add(const TimedPath& path) {
  if (path.points.empty()) return;
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    const TimedPoint& a = path.points[i - 1];
    const TimedPoint& b = path.points[i];
    if (!(b.time > a.time)) continue;  // an instantaneous piece cannot be walked
    addPiece({path.robot, path.size, a.position, b.position, a.time, b.time});
  }
  const TimedPoint& last = path.points.back();
  addPiece({path.robot, path.size, last.position, last.position, last.time, kNever});
}

void ReservationTable::addUntilEnd(const TimedPath& path) {
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    const TimedPoint& a = path.points[i - 1];
    const TimedPoint& b = path.points[i];
    if (b.time > a.time) addPiece({path.robot, path.size, a.position, b.position, a.time, b.time});
  }
}

void ReservationTable::addPiece(const Reservation& r) {
  const auto index = static_cast<std::uint32_t>(pieces_.size());
  pieces_.push_back(r);
  stamp_.push_back(0);
  if (r.robot >= 0 && static_cast<std::size_t>(r.robot) >= isBlocker_.size())
    isBlocker_.resize(static_cast<std::size_t>(r.robot) + 1, 0);
  // every cell whose centre lies within (largest h) + 1/2 of the piece, Chebyshev
  const double reach = maxSize_ + margin_ + 0.5 + kLengthEpsilon;
  const int x0 = std::max(0, static_cast<int>(std::ceil(std::min(r.from.x(), r.to.x()) - reach)));
  const int x1 =
      std::min(width_ - 1, static_cast<int>(std::floor(std::max(r.from.x(), r.to.x()) + reach)));
  const int y0 = std::max(0, static_cast<int>(std::ceil(std::min(r.from.y(), r.to.y()) - reach)));
  const int y1 =
      std::min(height_ - 1, static_cast<int>(std::floor(std::max(r.from.y(), r.to.y()) + reach)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const auto c = static_cast<std::size_t>(cellIndex({x, y}));
      if (r.t1 == kNever) {
        parkedByCell_[c].push_back(index);
        continue;
      }
      std::vector<CellEntry>& list = byCell_[c];
      const CellEntry e{r.t0, r.t1, index};
      list.insert(
          std::upper_bound(list.begin(), list.end(), e,
                           [](const CellEntry& a, const CellEntry& b) { return a.t0 < b.t0; }),
          e);
      longest_[c] = std::max(longest_[c], r.t1 - r.t0);
    }
}

void ReservationTable::note(int robot) const {
  if (robot < 0 || static_cast<std::size_t>(robot) >= isBlocker_.size()) return;
  if (isBlocker_[static_cast<std::size_t>(robot)] != 0) return;
  isBlocker_[static_cast<std::size_t>(robot)] = 1;
  blockers_.push_back(robot);
}

void ReservationTable::clearBlockers() const {
  for (int r : blockers_) isBlocker_[static_cast<std::size_t>(r)] = 0;
  blockers_.clear();
}

std::vector<TimeInterval> ReservationTable::unsafeStanding(const Vec2& q, double size) const {
  std::vector<TimeInterval> out;
  const Cell c = cellContaining(q);
  if (!inside(c)) return out;
  const auto index = static_cast<std::size_t>(cellIndex(c));
  const auto consider = [&](std::uint32_t piece) {
    const Reservation& r = pieces_[piece];
    if (r.robot == self_) return;
    const double h = 0.5 * (size + r.size) + margin_;
    double lo = 0.0;
    double hi = 0.0;
    if (r.from == r.to) {
      if (!(std::abs(q.x() - r.from.x()) < h && std::abs(q.y() - r.from.y()) < h)) return;
      lo = r.t0;
      hi = r.t1;
    } else {
      // d(t) = q - from - u (t - t0) on [t0, t1]
      const Vec2 u = (r.to - r.from) / (r.t1 - r.t0);
      double lx = 0.0, hx = 0.0, ly = 0.0, hy = 0.0;
      const Vec2 a = q - r.from + u * r.t0;
      if (!window(a.x(), -u.x(), h, r.t0, r.t1, lx, hx)) return;
      if (!window(a.y(), -u.y(), h, r.t0, r.t1, ly, hy)) return;
      lo = std::max(lx, ly);
      hi = std::min(hx, hy);
      if (!(lo < hi)) return;
    }
    out.push_back({lo - pad_, hi + pad_});
    note(r.robot);
  };
  for (const std::uint32_t piece : parkedByCell_[index]) consider(piece);
  for (const CellEntry& e : byCell_[index]) consider(e.piece);
  mergeIntervals(out);
  return out;
}

bool ReservationTable::unsafeFor(const Reservation& r, const Vec2& q0, const Vec2& w,
                                 double duration, double size, double& lo, double& hi) const {
  if (r.robot == self_) return false;
  const double h = 0.5 * (size + r.size) + margin_;
  const Vec2 q1 = q0 + w * duration;
  // only where both are: the boxes of the two segments, h apart
  if (std::max(r.from.x(), r.to.x()) + h <= std::min(q0.x(), q1.x()) ||
      std::min(r.from.x(), r.to.x()) - h >= std::max(q0.x(), q1.x()) ||
      std::max(r.from.y(), r.to.y()) + h <= std::min(q0.y(), q1.y()) ||
      std::min(r.from.y(), r.to.y()) - h >= std::max(q0.y(), q1.y()))
    return false;
  if (r.from == r.to) {
    // relative position q0 - P + w sigma, sigma in [0, duration]: unsafe while sigma is in
    // (sa, sb), i.e. for departures tau with tau + sigma in [t0, t1]
    const Vec2 c0 = q0 - r.from;
    double lx = 0.0, hx = 0.0, ly = 0.0, hy = 0.0;
    if (!window(c0.x(), w.x(), h, 0.0, duration, lx, hx)) return false;
    if (!window(c0.y(), w.y(), h, 0.0, duration, ly, hy)) return false;
    const double sa = std::max(lx, ly);
    const double sb = std::min(hx, hy);
    if (!(sa < sb)) return false;
    lo = r.t0 - sb;
    hi = r.t1 - sa;
  } else {
    // r(sigma, tau) = c + (w - u) sigma - u tau with c = q0 - from + u t0, over
    // 0 <= sigma <= duration, t0 <= tau + sigma <= t1: a convex polygon in (sigma, tau)
    const Vec2 u = (r.to - r.from) / (r.t1 - r.t0);
    const Vec2 c0 = q0 - r.from + u * r.t0;
    const Vec2 k = w - u;
    const HalfPlane hp[8] = {
        {-1.0, 0.0, 0.0},
        {1.0, 0.0, duration},
        {-1.0, -1.0, -r.t0},
        {1.0, 1.0, r.t1},
        {k.x(), -u.x(), h - c0.x()},
        {-k.x(), u.x(), h + c0.x()},
        {k.y(), -u.y(), h - c0.y()},
        {-k.y(), u.y(), h + c0.y()},
    };
    if (!tauRange(hp, 8, lo, hi)) return false;
  }
  lo -= pad_;
  hi += pad_;
  return true;
}

std::vector<TimeInterval> ReservationTable::unsafeDepartures(const Vec2& q0, const Vec2& q1,
                                                             double duration, double size,
                                                             double from, double until) const {
  std::vector<TimeInterval> out;
  ++query_;
  const Vec2 w = duration > 0.0 ? Vec2((q1 - q0) / duration) : Vec2(Vec2::Zero());
  const auto consider = [&](std::uint32_t i) {
    if (stamp_[i] == query_) return;
    stamp_[i] = query_;
    double lo = 0.0;
    double hi = 0.0;
    if (!unsafeFor(pieces_[i], q0, w, duration, size, lo, hi)) return;
    out.push_back({lo, hi});
    note(pieces_[i].robot);
  };
  const auto visit = [&](Cell c) {
    if (!inside(c)) return;
    const auto index = static_cast<std::size_t>(cellIndex(c));
    for (const std::uint32_t i : parkedByCell_[index]) consider(i);
    for (const CellEntry& e : byCell_[index]) {
      // it can only meet the move while both exist: t in [from, until + duration]
      if (e.t1 + pad_ < from || e.t0 - pad_ > until + duration) continue;
      consider(e.piece);
    }
  };
  const Cell a = cellContaining(q0);
  const Cell b = cellContaining(q1);
  visit(a);
  if (b != a) visit(b);
  const Cell m = cellContaining(0.5 * (q0 + q1));
  if (m != a && m != b) visit(m);
  mergeIntervals(out);
  return out;
}

double ReservationTable::earliestDeparture(const Vec2& q0, const Vec2& q1, double duration,
                                           double size, double lo, double hi) const {
  ++query_;
  const Vec2 w = duration > 0.0 ? Vec2((q1 - q0) / duration) : Vec2(Vec2::Zero());
  std::size_t cells[3];
  int count = 0;
  for (const Cell c : {cellContaining(q0), cellContaining(q1), cellContaining(0.5 * (q0 + q1))}) {
    if (!inside(c)) continue;
    const auto index = static_cast<std::size_t>(cellIndex(c));
    if (std::find(cells, cells + count, index) == cells + count) cells[count++] = index;
  }
  std::vector<TimeInterval> unsafe;
  double tau = lo;
  // walks tau past every interval found so far that covers it
  const auto settle = [&] {
    for (bool moved = true; moved;) {
      moved = false;
      for (const TimeInterval& u : unsafe)
        if (u.lo < tau && tau < u.hi) {
          tau = u.hi;
          moved = true;
        }
    }
  };
  const auto consider = [&](std::uint32_t i) {
    if (stamp_[i] == query_) return;
    stamp_[i] = query_;
    double ulo = 0.0;
    double uhi = 0.0;
    if (!unsafeFor(pieces_[i], q0, w, duration, size, ulo, uhi)) return;
    note(pieces_[i].robot);
    if (uhi <= lo) return;
    unsafe.push_back({ulo, uhi});
    settle();
  };
  for (int k = 0; k < count; ++k)
    for (const std::uint32_t i : parkedByCell_[cells[k]]) consider(i);
  if (!(tau < hi)) return kNever;
  // the finite pieces in order of their start, from the first that can still matter
  std::size_t next[3];
  for (int k = 0; k < count; ++k) {
    const std::vector<CellEntry>& list = byCell_[cells[k]];
    const double from = lo - longest_[cells[k]] - pad_;
    next[k] = static_cast<std::size_t>(
        std::lower_bound(list.begin(), list.end(), from,
                         [](const CellEntry& e, double t) { return e.t0 < t; }) -
        list.begin());
  }
  for (;;) {
    int best = -1;
    for (int k = 0; k < count; ++k)
      if (next[k] < byCell_[cells[k]].size() &&
          (best < 0 || byCell_[cells[k]][next[k]].t0 < byCell_[cells[best]][next[best]].t0))
        best = k;
    if (best < 0) break;
    const CellEntry& e = byCell_[cells[best]][next[best]++];
    // this piece and every later one start too late to touch a departure at tau
    if (e.t0 - pad_ > tau + duration) break;
    if (e.t1 + pad_ < lo) continue;
    consider(e.piece);
    if (!(tau < hi)) return kNever;
  }
  return tau < hi ? tau : kNever;
}

}  // namespace fleet
