#include "fleet/coordination/collision_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <utility>
#include <vector>

#include "fleet/core/tolerances.hpp"

// Exact collision check between timed paths.
//
// Motion: robot a walks s_a(t) = clamp(speed_a * t, 0, L_a); robot b walks
// s_b(t) = clamp(speed_b * (t - delayB), 0, L_b) (it stands on its first point until delayB).
// Both stay on their last point forever after arriving; a track with speed <= 0 never moves.
// Footprints: see footprintsOverlap (h = (size_a + size_b) / 2 + margin, strict).
//
// Between consecutive breakpoints (waypoint times of either robot, which include b's start
// delayB and both arrival times) the relative displacement d(t) = p_a(t) - p_b(t) is linear,
// so {t : |d_x| < h and |d_y| < h} on a piece is the intersection of two open intervals solved
// in closed form. Piece intervals that touch are merged into maximal overlap intervals; after
// the last breakpoint d is constant, and an overlap there lasts forever (end = +infinity).
//
// Classification of an interval (deterministic, evaluated at t*, the earliest time of minimum
// centre distance within the interval, with the velocities of the piece containing it):
//   Swap      both robots move, their velocities are nearly opposite (cos < -0.9) and their
//             centres come within half a cell of each other (head-on along the same line);
//   Vertex    otherwise, if both centres are in the same cell (cellContaining) at t* or at the
//             interval's midpoint (finite intervals only);
//   Footprint otherwise.
// Swap is tested first because a head-on exchange always passes through a shared cell too.
//
// Place: the midpoint of the two centres at the time of deepest overlap, the least Chebyshev
// distance between the centres (the footprints are squares), earliest if tied — for the
// report's crossing (10,10) at t = 10, where the first contact is at t = 9.55.

namespace fleet {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kMergeGap = kTimeEpsilon;  // piece intervals closer than this are one interval
constexpr double kHeadOnCosine = -0.9;      // "nearly opposite" velocities
constexpr double kHeadOnDistance = 0.5;     // closest approach for a head-on meeting (cells)

// Distance walked at time t by a robot that starts at `delay`.
double walked(const RobotTrack& r, double t, double delay) {
  if (!(r.speed > 0.0)) return 0.0;
  return std::clamp(r.speed * (t - delay), 0.0, r.length());
}

// Appends the robot's waypoint times that lie after t = 0 (ascending).
void appendWaypointTimes(const RobotTrack& r, double delay, std::vector<double>& out) {
  if (!(r.speed > 0.0) || r.points.size() < 2) return;
  for (double c : r.cumulative) {
    const double t = delay + c / r.speed;
    if (t > 0.0) out.push_back(t);
  }
}

// The part of tau in [0, 1] where |d0 + (d1 - d0) tau| < h (open, then clipped to [0, 1]).
void axisWindow(double d0, double d1, double h, double& lo, double& hi) {
  const double w = d1 - d0;
  if (w == 0.0) {
    if (std::abs(d0) < h) {
      lo = 0.0;
      hi = 1.0;
    } else {
      lo = 1.0;
      hi = 0.0;
    }
    return;
  }
  const double ta = (-h - d0) / w;
  const double tb = (h - d0) / w;
  lo = std::max(0.0, std::min(ta, tb));
  hi = std::min(1.0, std::max(ta, tb));
}

// A maximal overlap interval being accumulated.
struct OpenInterval {
  double start = 0.0;
  double end = 0.0;
  double bestDist2 = kInfinity;  // minimum squared centre distance seen so far
  double bestTime = 0.0;         // earliest time of that minimum
  Vec2 velA = Vec2::Zero();      // velocities on the piece containing bestTime
  Vec2 velB = Vec2::Zero();
  double deepest = kInfinity;  // least Chebyshev centre distance seen so far
  double deepestTime = 0.0;    // earliest time of that least distance
};

// The earliest tau in [lo, hi] minimising max(|d0.x + w.x tau|, |d0.y + w.y tau|) (convex,
// piecewise linear: the minimum is at an end or where a component or their difference or
// sum vanishes), and that minimum.
std::pair<double, double> deepestOnPiece(const Vec2& d0, const Vec2& w, double lo, double hi) {
  const auto depth = [&](double tau) {
    return std::max(std::abs(d0.x() + w.x() * tau), std::abs(d0.y() + w.y() * tau));
  };
  std::vector<double> candidates{lo, hi};
  const auto root = [&](double a, double b) {  // a + b tau = 0
    if (b != 0.0) candidates.push_back(std::clamp(-a / b, lo, hi));
  };
  root(d0.x(), w.x());
  root(d0.y(), w.y());
  root(d0.x() - d0.y(), w.x() - w.y());
  root(d0.x() + d0.y(), w.x() + w.y());
  std::sort(candidates.begin(), candidates.end());
  double best = candidates.front();
  double bestDepth = depth(best);
  for (double tau : candidates)
    if (const double d = depth(tau); d < bestDepth - 1e-12) {
      best = tau;
      bestDepth = d;
    }
  return {best, bestDepth};
}

struct PairMotion {
  const RobotTrack& a;
  const RobotTrack& b;
  double delayB;
  Vec2 posA(double t) const { return a.at(walked(a, t, 0.0)); }
  Vec2 posB(double t) const { return b.at(walked(b, t, delayB)); }
};

CollisionFinding::Kind classify(const PairMotion& m, const OpenInterval& iv) {
  const Vec2 pa = m.posA(iv.bestTime);
  const Vec2 pb = m.posB(iv.bestTime);
  const double na = iv.velA.norm();
  const double nb = iv.velB.norm();
  if (na > 0.0 && nb > 0.0 && iv.velA.dot(iv.velB) < kHeadOnCosine * na * nb &&
      (pa - pb).norm() < kHeadOnDistance)
    return CollisionFinding::Kind::Swap;
  if (cellContaining(pa) == cellContaining(pb)) return CollisionFinding::Kind::Vertex;
  if (std::isfinite(iv.end)) {
    const double mid = 0.5 * (iv.start + iv.end);
    if (cellContaining(m.posA(mid)) == cellContaining(m.posB(mid)))
      return CollisionFinding::Kind::Vertex;
  }
  return CollisionFinding::Kind::Footprint;
}

CollisionFinding makeFinding(const PairMotion& m, const OpenInterval& iv) {
  CollisionFinding f;
  f.robotA = std::min(m.a.robot, m.b.robot);
  f.robotB = std::max(m.a.robot, m.b.robot);
  f.kind = classify(m, iv);
  f.start = iv.start;
  f.end = iv.end;
  f.deepest = iv.deepestTime;
  f.place = 0.5 * (m.posA(iv.deepestTime) + m.posB(iv.deepestTime));
  return f;
}

}  // namespace

std::vector<CollisionFinding> findPairCollisions(const RobotTrack& a, const RobotTrack& b,
                                                 double safetyMargin, double delayB) {
  std::vector<CollisionFinding> out;
  if (a.points.empty() || b.points.empty()) return out;
  const PairMotion m{a, b, delayB};
  const double h = 0.5 * (a.size + b.size) + safetyMargin;

  // breakpoints: 0, then both robots' waypoint times, merged and deduplicated
  std::vector<double> ta;
  std::vector<double> tb;
  appendWaypointTimes(a, 0.0, ta);
  appendWaypointTimes(b, delayB, tb);
  std::vector<double> times;
  times.reserve(ta.size() + tb.size() + 1);
  times.push_back(0.0);
  std::merge(ta.begin(), ta.end(), tb.begin(), tb.end(), std::back_inserter(times));
  times.erase(std::unique(times.begin(), times.end()), times.end());

  OpenInterval cur;
  bool open = false;
  auto add = [&](double s, double e, double dist2, double tMin, const Vec2& va, const Vec2& vb,
                 double depth, double tDeep) {
    if (open && s <= cur.end + kMergeGap) {
      cur.end = std::max(cur.end, e);
    } else {
      if (open) out.push_back(makeFinding(m, cur));
      cur = OpenInterval{};
      cur.start = s;
      cur.end = e;
      open = true;
    }
    if (dist2 < cur.bestDist2) {
      cur.bestDist2 = dist2;
      cur.bestTime = tMin;
      cur.velA = va;
      cur.velB = vb;
    }
    if (depth < cur.deepest - 1e-12) {
      cur.deepest = depth;
      cur.deepestTime = tDeep;
    }
  };

  Vec2 pa0 = m.posA(0.0);
  Vec2 pb0 = m.posB(0.0);
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double t0 = times[k];
    const Vec2 d0 = pa0 - pb0;
    if (k + 1 == times.size()) {
      // both have arrived: the displacement is constant from here on
      if (std::abs(d0.x()) < h && std::abs(d0.y()) < h)
        add(t0, kInfinity, d0.squaredNorm(), t0, Vec2::Zero(), Vec2::Zero(),
            std::max(std::abs(d0.x()), std::abs(d0.y())), t0);
      break;
    }
    const double t1 = times[k + 1];
    const Vec2 pa1 = m.posA(t1);
    const Vec2 pb1 = m.posB(t1);
    const Vec2 d1 = pa1 - pb1;
    double loX = 0.0, hiX = 0.0, loY = 0.0, hiY = 0.0;
    axisWindow(d0.x(), d1.x(), h, loX, hiX);
    axisWindow(d0.y(), d1.y(), h, loY, hiY);
    const double lo = std::max(loX, loY);
    const double hi = std::min(hiX, hiY);
    if (lo < hi) {
      const double dt = t1 - t0;
      const Vec2 w = d1 - d0;
      const double ww = w.squaredNorm();
      const double tau = ww > 0.0 ? std::clamp(-d0.dot(w) / ww, lo, hi) : lo;
      const double s = lo == 0.0 ? t0 : t0 + lo * dt;
      const double e = hi == 1.0 ? t1 : t0 + hi * dt;
      const auto [deepTau, depth] = deepestOnPiece(d0, w, lo, hi);
      add(s, e, (d0 + tau * w).squaredNorm(), t0 + tau * dt, (pa1 - pa0) / dt, (pb1 - pb0) / dt,
          depth, t0 + deepTau * dt);
    }
    pa0 = pa1;
    pb0 = pb1;
  }
  if (open) out.push_back(makeFinding(m, cur));
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> nearPairs(
    const std::vector<std::vector<SweptBox>>& boxes, double cell, double slot) {
  // key: 24 bits of time slot, 20 of y bucket, 20 of x bucket (clamped: clamping only merges
  // buckets, so it can only add candidates)
  constexpr std::int64_t kSpace = std::int64_t{1} << 20;
  constexpr std::int64_t kBias = kSpace / 2;
  constexpr std::int64_t kSlots = std::int64_t{1} << 24;
  const auto bucket = [](double v, double size, std::int64_t bias, std::int64_t count) {
    const double b = std::floor(v / size) + static_cast<double>(bias);
    if (!(b > 0.0)) return std::int64_t{0};  // also NaN
    return std::min(static_cast<std::int64_t>(std::min(b, 1e18)), count - 1);
  };
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> buckets;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (const SweptBox& b : boxes[i]) {
      const std::int64_t x0 = bucket(b.lo.x(), cell, kBias, kSpace);
      const std::int64_t x1 = bucket(b.hi.x(), cell, kBias, kSpace);
      const std::int64_t y0 = bucket(b.lo.y(), cell, kBias, kSpace);
      const std::int64_t y1 = bucket(b.hi.y(), cell, kBias, kSpace);
      const std::int64_t s0 = bucket(b.t0, slot, 0, kSlots);
      const std::int64_t s1 = bucket(b.t1, slot, 0, kSlots);
      for (std::int64_t s = s0; s <= s1; ++s)
        for (std::int64_t y = y0; y <= y1; ++y)
          for (std::int64_t x = x0; x <= x1; ++x) {
            auto& list =
                buckets[static_cast<std::uint64_t>(s) << 40 | static_cast<std::uint64_t>(y) << 20 |
                        static_cast<std::uint64_t>(x)];
            if (list.empty() || list.back() != i) list.push_back(static_cast<std::uint32_t>(i));
          }
    }
  std::vector<std::uint64_t> codes;
  for (const auto& [key, list] : buckets)
    for (std::size_t a = 0; a < list.size(); ++a)
      for (std::size_t b = a + 1; b < list.size(); ++b)
        codes.push_back(std::uint64_t{list[a]} << 32 | list[b]);
  std::sort(codes.begin(), codes.end());  // the map's order does not matter
  codes.erase(std::unique(codes.begin(), codes.end()), codes.end());
  std::vector<std::pair<std::size_t, std::size_t>> out;
  out.reserve(codes.size());
  for (std::uint64_t c : codes) out.emplace_back(c >> 32, c & 0xffffffffu);
  return out;
}

namespace {

// the candidate pairs of findCollisions: every pair whose grown footprints can be in the same
// place at the same time; all pairs when some track's timing is not finite
std::vector<std::pair<std::size_t, std::size_t>> collisionCandidates(
    const std::vector<RobotTrack>& tracks, double safetyMargin) {
  std::vector<std::pair<std::size_t, std::size_t>> all;
  bool finite = tracks.size() >= kPairHashingFrom;
  double horizon = 0.0;  // every robot has arrived by then
  double fastest = 0.0;
  for (const RobotTrack& t : tracks) {
    if (t.points.empty()) continue;
    if (t.points.size() > 1) {
      if (!(t.speed > 0.0) || !std::isfinite(t.duration()))
        finite = false;
      else
        horizon = std::max(horizon, t.duration());
      fastest = std::max(fastest, t.speed);
    }
    if (!std::isfinite(t.size)) finite = false;
  }
  if (!finite || !std::isfinite(safetyMargin)) {
    for (std::size_t i = 0; i < tracks.size(); ++i)
      for (std::size_t j = i + 1; j < tracks.size(); ++j) all.emplace_back(i, j);
    return all;
  }
  constexpr double kCell = 4.0;  // cells
  const double slot = fastest > 0.0 ? kCell / fastest : 1.0;
  const double end = horizon + slot;  // past every arrival: parked robots stay till here
  std::vector<std::vector<SweptBox>> boxes(tracks.size());
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const RobotTrack& t = tracks[i];
    if (t.points.empty()) continue;
    const double grow = 0.5 * t.size + 0.5 * safetyMargin + 1e-6;
    const Vec2 g(grow, grow);
    const auto add = [&](const Vec2& a, const Vec2& b, double t0, double t1) {
      boxes[i].push_back(
          {a.cwiseMin(b) - g, a.cwiseMax(b) + g, t0 - kTimeEpsilon, t1 + kTimeEpsilon});
    };
    for (std::size_t k = 0; k + 1 < t.points.size(); ++k) {
      const double t0 = t.cumulative[k] / t.speed;
      const double t1 = t.cumulative[k + 1] / t.speed;
      // long segments in pieces of at most a bucket, so a box covers few buckets
      const double length = t.cumulative[k + 1] - t.cumulative[k];
      const int pieces = std::max(1, static_cast<int>(std::ceil(length / kCell)));
      Vec2 from = t.points[k];
      for (int p = 1; p <= pieces; ++p) {
        const double f = static_cast<double>(p) / pieces;
        const Vec2 to =
            p == pieces ? t.points[k + 1] : t.points[k] + f * (t.points[k + 1] - t.points[k]);
        add(from, to, t0 + (p - 1) * (t1 - t0) / pieces, p == pieces ? t1 : t0 + f * (t1 - t0));
        from = to;
      }
    }
    const double arrival = t.points.size() > 1 ? t.duration() : 0.0;
    add(t.points.back(), t.points.back(), arrival, end);  // parked from arrival on
  }
  return nearPairs(boxes, kCell, slot);
}

}  // namespace

std::vector<CollisionFinding> findCollisions(const std::vector<RobotTrack>& tracks,
                                             double safetyMargin) {
  std::vector<CollisionFinding> out;
  for (const auto& [i, j] : collisionCandidates(tracks, safetyMargin)) {
    const auto pair = findPairCollisions(tracks[i], tracks[j], safetyMargin, 0.0);
    out.insert(out.end(), pair.begin(), pair.end());
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const CollisionFinding& x, const CollisionFinding& y) {
                     if (x.robotA != y.robotA) return x.robotA < y.robotA;
                     if (x.robotB != y.robotB) return x.robotB < y.robotB;
                     return x.start < y.start;
                   });
  return out;
}

std::vector<std::vector<int>> conflictGroups(int robotCount,
                                             const std::vector<CollisionFinding>& findings) {
  if (robotCount <= 0) return {};
  const auto n = static_cast<std::size_t>(robotCount);
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];  // path halving
    return x;
  };
  for (const CollisionFinding& f : findings) {
    if (f.robotA < 0 || f.robotB < 0 || f.robotA >= robotCount || f.robotB >= robotCount)
      continue;  // ids outside 0..robotCount-1 are ignored
    const std::size_t ra = find(static_cast<std::size_t>(f.robotA));
    const std::size_t rb = find(static_cast<std::size_t>(f.robotB));
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);  // the lowest id is the root
  }
  // ascending ids: each group appears at its lowest id, members in ascending order
  std::vector<std::vector<int>> groups;
  std::vector<std::size_t> groupOf(n, n);
  for (std::size_t id = 0; id < n; ++id) {
    const std::size_t r = find(id);
    if (groupOf[r] == n) {
      groupOf[r] = groups.size();
      groups.emplace_back();
    }
    groups[groupOf[r]].push_back(static_cast<int>(id));
  }
  return groups;
}

const char* toString(CollisionFinding::Kind kind) {
  switch (kind) {
    case CollisionFinding::Kind::Vertex:
      return "vertex";
    case CollisionFinding::Kind::Swap:
      return "swap";
    case CollisionFinding::Kind::Footprint:
      return "footprint";
  }
  return "footprint";
}

}  // namespace fleet
