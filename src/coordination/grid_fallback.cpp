// The grid fallback's edges: input checks, distance tables, the timed paths built from the
// configurations LaCAM returns, and the exact check of the plan before it is handed out.

#include "fleet/coordination/grid_fallback.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>
#include <utility>

#include "coordination/grid_fallback_search.hpp"

#include "fleet/core/tolerances.hpp"

namespace fleet {
namespace {

using fallback::kMoves;
using fallback::kUnreachable;
using fallback::SearchStatus;
using fallback::StepModel;

constexpr int kDx[kMoves] = {1, 0, -1, 0};
constexpr int kDy[kMoves] = {0, 1, 0, -1};

std::string cellText(Cell c) {
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
}

std::string robotText(const FallbackRobot& r) {
  return "robot " + std::to_string(r.robot);
}

bool freeCell(const Grid<std::uint8_t>& blocked, Cell c) {
  return blocked.contains(c) && blocked[c] == 0;
}

// the direction (0..3) of a unit 4-connected move, or -1
int moveDir(Vec2 d) {
  for (int k = 0; k < kMoves; ++k)
    if (d.x() * kDy[k] == d.y() * kDx[k] && d.x() * kDx[k] + d.y() * kDy[k] > 0) return k;
  return -1;
}

// one interval of every path, and the first pair of robots whose footprints overlap in it
class IntervalChecker {
 public:
  IntervalChecker(const std::vector<TimedPath>& paths, double margin)
      : paths_(paths), margin_(margin), cursor_(paths.size(), 0), pieces_(paths.size()) {
    double maxSize = 0.0;
    for (const TimedPath& p : paths) maxSize = std::max(maxSize, p.size);
    reach_ = maxSize + margin + kLengthEpsilon;
    for (std::size_t i = 0; i < paths.size(); ++i) pieces_[i].size = paths[i].size;
  }

  // indices (a, b) of an overlapping pair in [from, to], or (-1, -1); intervals must come in
  // increasing time order
  std::pair<int, int> check(double from, double to) {
    const std::size_t n = paths_.size();
    boxes_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const TimedPath& path = paths_[i];
      TimedPath& piece = pieces_[i];
      piece.robot = path.robot;
      piece.points.clear();
      piece.points.push_back({path.at(from), from});
      std::size_t& c = cursor_[i];
      while (c < path.points.size() && path.points[c].time <= from) ++c;
      for (std::size_t k = c; k < path.points.size() && path.points[k].time < to; ++k)
        piece.points.push_back(path.points[k]);
      piece.points.push_back({path.at(to), to});
      Box& b = boxes_[i];
      b.lo = b.hi = piece.points.front().position;
      for (const TimedPoint& p : piece.points) {
        b.lo = b.lo.cwiseMin(p.position);
        b.hi = b.hi.cwiseMax(p.position);
      }
    }
    // sweep and prune along x, then y; then the exact test
    order_.resize(n);
    for (std::size_t i = 0; i < n; ++i) order_[i] = i;
    std::sort(order_.begin(), order_.end(), [this](std::size_t a, std::size_t b) {
      return boxes_[a].lo.x() != boxes_[b].lo.x() ? boxes_[a].lo.x() < boxes_[b].lo.x() : a < b;
    });
    for (std::size_t u = 0; u < n; ++u) {
      const Box& a = boxes_[order_[u]];
      for (std::size_t w = u + 1; w < n; ++w) {
        const Box& b = boxes_[order_[w]];
        if (b.lo.x() >= a.hi.x() + reach_) break;
        if (b.lo.y() >= a.hi.y() + reach_ || a.lo.y() >= b.hi.y() + reach_) continue;
        const std::size_t i = std::min(order_[u], order_[w]);
        const std::size_t j = std::max(order_[u], order_[w]);
        if (firstOverlap(pieces_[i], pieces_[j], margin_, from, to) >= 0.0)
          return {static_cast<int>(i), static_cast<int>(j)};
      }
    }
    return {-1, -1};
  }

 private:
  struct Box {
    Vec2 lo, hi;
  };
  const std::vector<TimedPath>& paths_;
  double margin_;
  double reach_ = 0.0;
  std::vector<std::size_t> cursor_;
  std::vector<TimedPath> pieces_;
  std::vector<Box> boxes_;
  std::vector<std::size_t> order_;
};

// 4-connected BFS distances to `goal` on free cells
void distancesTo(const StepModel& model, int goal, int* dist) {
  std::fill(dist, dist + model.cells(), kUnreachable);
  std::deque<int> queue{goal};
  dist[goal] = 0;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    for (int d = 0; d < kMoves; ++d) {
      const int w = model.neighbour(c, d);
      if (w >= 0 && dist[w] == kUnreachable) {
        dist[w] = dist[c] + 1;
        queue.push_back(w);
      }
    }
  }
}

// timed paths from the configuration sequence (configs[0] = starts)
std::vector<TimedPath> buildPaths(const std::vector<FallbackRobot>& robots,
                                  const std::vector<std::vector<int>>& configs, int width,
                                  double startTime, double pre, double step) {
  const double t0 = startTime + pre;
  const auto stepStart = [&](std::size_t s) { return t0 + static_cast<double>(s) * step; };
  const auto centre = [width](int cell) { return centreOf(Cell{cell % width, cell / width}); };
  std::vector<TimedPath> paths(robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const FallbackRobot& r = robots[i];
    TimedPath& path = paths[i];
    path.robot = r.robot;
    path.size = r.size;
    path.points.push_back({r.position, startTime});
    const double moveTime = 1.0 / r.speed;
    const bool slowest = moveTime == step;
    int lastDir = -1;  // direction of the move ending at the last point, if no halt follows
    const Vec2 home = centreOf(r.start);
    if (r.position != home) {
      const double end = startTime + (home - r.position).norm() / r.speed;
      path.points.push_back({home, end});
      lastDir = end == t0 ? moveDir(home - r.position) : -1;
    }
    for (std::size_t s = 0; s + 1 < configs.size(); ++s) {
      const int a = configs[s][i];
      const int b = configs[s + 1][i];
      if (a == b) continue;
      const Vec2 to = centre(b);
      const int dir = moveDir(to - centre(a));
      const double begin = stepStart(s);
      const double end = slowest ? stepStart(s + 1) : begin + moveTime;
      if (path.points.back().time < begin) {  // a halt since the last move
        path.points.push_back({path.points.back().position, begin});
        lastDir = -1;
      }
      if (lastDir == dir && path.points.size() >= 2)
        path.points.back() = {to, end};  // straight on at the same speed
      else
        path.points.push_back({to, end});
      lastDir = slowest ? dir : -1;
    }
  }
  return paths;
}

// the swept footprint of a segment (after `from`) must not overlap a blocked cell
bool segmentClear(const Grid<std::uint8_t>& blocked, const TimedPoint& p, const TimedPoint& q,
                  double size, double from) {
  if (q.time < from) return true;
  Vec2 a = p.position;
  if (p.time < from && q.time > p.time)
    a = p.position + (q.position - p.position) * ((from - p.time) / (q.time - p.time));
  const Vec2 lo = a.cwiseMin(q.position) - Vec2::Constant(0.5 * size);
  const Vec2 hi = a.cwiseMax(q.position) + Vec2::Constant(0.5 * size);
  // cell (x, y) covers [x - 0.5, x + 0.5]^2; strict overlap with [lo, hi]
  const int x0 = static_cast<int>(std::floor(lo.x() - 0.5));
  const int x1 = static_cast<int>(std::ceil(hi.x() + 0.5));
  const int y0 = static_cast<int>(std::floor(lo.y() - 0.5));
  const int y1 = static_cast<int>(std::ceil(hi.y() + 0.5));
  for (int x = x0; x <= x1; ++x)
    for (int y = y0; y <= y1; ++y) {
      const bool overlaps =
          x + 0.5 > lo.x() && x - 0.5 < hi.x() && y + 0.5 > lo.y() && y - 0.5 < hi.y();
      if (overlaps && !freeCell(blocked, {x, y})) return false;
    }
  return true;
}

std::string pairText(const std::vector<FallbackRobot>& robots, std::pair<int, int> p) {
  return "robots " + std::to_string(robots[p.first].robot) + " and " +
         std::to_string(robots[p.second].robot);
}

}  // namespace

void settleFallbackStarts(std::vector<FallbackRobot>& robots) {
  for (FallbackRobot& r : robots)
    if (!((r.position - centreOf(r.start)).lpNorm<Eigen::Infinity>() < 1.0))
      r.start = cellContaining(r.position);
  for (FallbackRobot& r : robots) {
    const Cell standing = cellContaining(r.position);
    if (r.start == standing) continue;
    const auto standsThere = [&r](const FallbackRobot& o) {
      return &o != &r && cellContaining(o.position) == r.start;
    };
    if (std::any_of(robots.begin(), robots.end(), standsThere)) r.start = standing;
  }
}

std::string validateFallbackPlan(const Grid<std::uint8_t>& blocked,
                                 const std::vector<FallbackRobot>& robots, double safetyMargin,
                                 double startTime, const FallbackPlan& plan) {
  if (plan.paths.size() != robots.size()) return "wrong number of paths";
  const double t0 = startTime + plan.preStepSeconds;
  const double tEnd = t0 + plan.steps * plan.stepSeconds;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const FallbackRobot& r = robots[i];
    const TimedPath& path = plan.paths[i];
    const std::string who = robotText(r);
    if (path.robot != r.robot || path.size != r.size) return who + ": path of another robot";
    if (path.points.empty()) return who + ": empty path";
    if (path.points.front().time != startTime || path.points.front().position != r.position)
      return who + ": path does not start at its position at the start time";
    if ((path.points.back().position - centreOf(r.goal)).lpNorm<Eigen::Infinity>() > kLengthEpsilon)
      return who + ": path does not end on its goal";
    if (path.endTime() > tEnd + kTimeEpsilon) return who + ": path ends after the last step";
    for (std::size_t k = 1; k < path.points.size(); ++k) {
      const TimedPoint& p = path.points[k - 1];
      const TimedPoint& q = path.points[k];
      const double span = q.time - p.time;
      const double length = (q.position - p.position).norm();
      if (span < 0.0) return who + ": time goes backwards";
      if (length > kLengthEpsilon &&
          std::abs(length - r.speed * span) > 1e-6 * std::max(1.0, length))
        return who + ": moves at other than its speed";
      if (!segmentClear(blocked, p, q, r.size, t0)) return who + ": touches a blocked cell";
    }
  }
  IntervalChecker checker(plan.paths, safetyMargin);
  if (plan.preStepSeconds > 0.0) {
    const auto hit = checker.check(startTime, t0);
    if (hit.first >= 0) return pairText(robots, hit) + " collide in the pre-step";
  }
  for (int s = 0; s < plan.steps; ++s) {
    const auto hit = checker.check(t0 + s * plan.stepSeconds, t0 + (s + 1) * plan.stepSeconds);
    if (hit.first >= 0) return pairText(robots, hit) + " collide in step " + std::to_string(s);
  }
  const auto hit = checker.check(tEnd, tEnd + 1.0);  // standing on their goals for good
  if (hit.first >= 0) return pairText(robots, hit) + " collide on their goals";
  return {};
}

FallbackPlan planGridFallback(const Grid<std::uint8_t>& blocked,
                              const std::vector<FallbackRobot>& robots, double safetyMargin,
                              double startTime, const FallbackLimits& limits) {
  FallbackPlan plan;
  const auto fail = [&plan](std::string reason) {
    plan.reason = std::move(reason);
    return plan;
  };
  // robot `i` of the input in a reason: the placeholder {k} of plan.reasonRobots[k], which
  // the outputs replace by its name
  const auto who = [&plan, &robots](std::size_t i) {
    plan.reasonRobots.push_back(robots[i].robot);
    return "{" + std::to_string(plan.reasonRobots.size() - 1) + "}";
  };
  const auto pair = [&who](std::size_t a, std::size_t b) {
    std::string first = who(a);  // before b's: operands of + are not sequenced
    return "robots " + first + " and " + who(b);
  };
  const std::size_t n = robots.size();
  if (n == 0) {
    plan.found = true;
    return plan;
  }
  // input
  for (std::size_t i = 0; i < n; ++i) {
    const FallbackRobot& r = robots[i];
    if (!(r.speed > 0.0) || !std::isfinite(r.speed) || !(r.size > 0.0))
      return fail("invalid input: " + who(i) + " needs speed > 0 and size > 0");
    if (!freeCell(blocked, r.start))
      return fail("invalid input: " + who(i) + " starts on a blocked cell " + cellText(r.start));
    if (!freeCell(blocked, r.goal))
      return fail("no solution: the goal of " + who(i) + " " + cellText(r.goal) + " is blocked");
    if (!((r.position - centreOf(r.start)).lpNorm<Eigen::Infinity>() < 1.0))
      return fail("invalid input: " + who(i) + " is not within a cell of its start");
    if (r.size > 1.0) return fail("robots too large for the fallback (h >= 1 cell)");
  }
  if (!std::isfinite(safetyMargin) || safetyMargin < 0.0)
    return fail("invalid input: the safety margin must be finite and >= 0");
  // the largest clearance between two robots comes from the two largest footprints
  double largest = 0.0, second = 0.0;
  for (const FallbackRobot& r : robots) {
    second = std::max(second, std::min(largest, r.size));
    largest = std::max(largest, r.size);
  }
  if (n >= 2 && 0.5 * (largest + second) + safetyMargin >= 1.0)
    return fail("robots too large for the fallback (h >= 1 cell)");
  StepModel model;
  model.width = blocked.width();
  model.height = blocked.height();
  model.margin = safetyMargin;
  model.neighbours.assign(static_cast<std::size_t>(model.cells()) * kMoves, -1);
  for (int y = 0; y < model.height; ++y)
    for (int x = 0; x < model.width; ++x)
      for (int d = 0; d < kMoves; ++d)
        if (blocked.at(x, y) == 0 && freeCell(blocked, {x + kDx[d], y + kDy[d]}))
          model.neighbours[blocked.index(x, y) * kMoves + d] =
              static_cast<int>(blocked.index(x + kDx[d], y + kDy[d]));
  std::vector<int> starts(n), goals(n);
  std::vector<int> owner(model.cells(), -1), goalOwner(model.cells(), -1);
  double step = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const FallbackRobot& r = robots[i];
    starts[i] = static_cast<int>(blocked.index(r.start));
    goals[i] = static_cast<int>(blocked.index(r.goal));
    if (owner[starts[i]] >= 0)
      return fail("invalid input: " + pair(static_cast<std::size_t>(owner[starts[i]]), i) +
                  " share the start " + cellText(r.start));
    if (goalOwner[goals[i]] >= 0)
      return fail("no solution: " + pair(static_cast<std::size_t>(goalOwner[goals[i]]), i) +
                  " share the goal " + cellText(r.goal));
    owner[starts[i]] = goalOwner[goals[i]] = static_cast<int>(i);
    model.speed.push_back(r.speed);
    model.size.push_back(r.size);
    step = std::max(step, 1.0 / r.speed);
  }
  std::vector<int> dist(n * static_cast<std::size_t>(model.cells()));
  for (std::size_t i = 0; i < n; ++i) {
    int* d = &dist[i * static_cast<std::size_t>(model.cells())];
    distancesTo(model, goals[i], d);
    if (d[starts[i]] == kUnreachable)
      return fail("no solution: " + who(i) + " cannot reach its goal " + cellText(robots[i].goal));
  }
  // pre-step: robots caught mid-move finish it while the others halt
  double pre = 0.0;
  for (const FallbackRobot& r : robots)
    pre = std::max(pre, (centreOf(r.start) - r.position).norm() / r.speed);
  plan.preStepSeconds = pre;
  plan.stepSeconds = step;
  if (pre > 0.0) {
    const std::vector<TimedPath> finish =
        buildPaths(robots, {starts}, model.width, startTime, pre, step);
    IntervalChecker checker(finish, safetyMargin);
    const auto hit = checker.check(startTime, startTime + pre);
    if (hit.first >= 0)
      return fail("invalid start: " +
                  pair(static_cast<std::size_t>(hit.first), static_cast<std::size_t>(hit.second)) +
                  " collide while finishing their current moves");
  }
  // search
  fallback::SearchResult found = fallback::searchLacam(model, starts, goals, dist, limits);
  plan.nodes = found.nodes;
  switch (found.status) {
    case SearchStatus::Found:
      break;
    case SearchStatus::Exhausted:
      plan.reason = "no solution: every configuration reachable in the step model was explored (" +
                    std::to_string(found.nodes) + " nodes)";
      return plan;
    case SearchStatus::NodeLimit:
      plan.reason = "node limit " + std::to_string(limits.maxNodes) + " reached";
      return plan;
    case SearchStatus::MemoryLimit:
      plan.reason = "memory limit " + std::to_string(limits.maxMemoryBytes) +
                    " bytes reached after " + std::to_string(found.nodes) + " nodes";
      return plan;
  }
  fallback::compactSteps(model, found.configs);
  plan.steps = static_cast<int>(found.configs.size()) - 1;
  plan.paths = buildPaths(robots, found.configs, model.width, startTime, pre, step);
  const std::string problem = validateFallbackPlan(blocked, robots, safetyMargin, startTime, plan);
  if (!problem.empty()) {
    plan.paths.clear();
    plan.reason = "internal: the plan fails its check: " + problem;
    return plan;
  }
  plan.found = true;
  return plan;
}

}  // namespace fleet
