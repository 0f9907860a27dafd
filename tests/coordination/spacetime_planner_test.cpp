// SIPP for one robot among fixed schedules: against D* when alone, on the corridor with a
// pocket, against a brute-force search over (cell, time step) on random small instances, and
// every plan checked by an independent sampler.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>
#include <random>

#include "fleet/coordination/spacetime_planner.hpp"

namespace fleet {
namespace {

constexpr double kSafetyMargin = 0.1;

std::shared_ptr<const CostToGo> modelOf(const Grid<std::uint8_t>& blocked, Cell goal,
                                        GridWeights weights = {}) {
  GridPlanner planner(GridGraph(blocked, Grid<double>(), 1.0, weights), goal);
  return planner.costToGo();
}

// independent: sampled footprint overlap of the plan against every fixed schedule
bool sampledClear(const TimedPath& plan, const std::vector<TimedPath>& fixed, double margin,
                  double until) {
  for (double t = plan.points.front().time; t <= until; t += 0.005)
    for (const TimedPath& f : fixed) {
      const Vec2 a = plan.at(t);
      const Vec2 b = f.at(t);
      const double h = 0.5 * (plan.size + f.size) + margin - 1e-6;
      if (std::abs(a.x() - b.x()) < h && std::abs(a.y() - b.y()) < h) return false;
    }
  return true;
}

TimedPath line(int robot, std::vector<std::pair<Vec2, double>> points) {
  TimedPath p;
  p.robot = robot;
  for (auto& [x, t] : points) p.points.push_back({x, t});
  return p;
}

SpaceTimePlan plan(const CostToGo& model, Cell start, const std::vector<TimedPath>& fixed, int w,
                   int h, double startTime = 0.0) {
  ReservationTable table(w, h, kSafetyMargin, 0.8, 0.0);
  for (const TimedPath& f : fixed) table.add(f);
  SpaceTimeQuery q;
  q.robot = 99;
  q.model = &model;
  q.position = centreOf(start);
  q.anchor = start;
  q.startTime = startTime;
  return planSpaceTime(q, table);
}

TEST(SpaceTimePlanner, AloneItTakesTheDStarPathAtFullSpeed) {
  Grid<std::uint8_t> blocked(10, 10, 0);
  for (int y = 0; y < 8; ++y) blocked.at(5, y) = 1;
  const auto model = modelOf(blocked, {9, 0});
  const SpaceTimePlan p = plan(*model, {0, 0}, {}, 10, 10, 2.0);
  ASSERT_TRUE(p.found);
  const double optimal = model->at(model->graph.stateOf({0, 0}));
  EXPECT_NEAR(p.cost, optimal, 1e-9);
  EXPECT_NEAR(p.path.endTime() - 2.0, optimal, 1e-9);
  EXPECT_NEAR(p.path.haltedSeconds(), 0.0, 1e-12);
  EXPECT_EQ(p.path.points.back().position, centreOf({9, 0}));
}

TEST(SpaceTimePlanner, StepsIntoThePocketToLetAHeadOnRobotPass) {
  // corridor y = 1, x = 0..10, pocket at (5, 2); the other robot waits 3 s at (10,1), then
  // walks to (0,1)
  Grid<std::uint8_t> blocked(11, 3, 1);
  for (int x = 0; x <= 10; ++x) blocked.at(x, 1) = 0;
  blocked.at(5, 2) = 0;
  const auto model = modelOf(blocked, {10, 1});
  const std::vector<TimedPath> fixed{
      line(0, {{Vec2(10, 1), 0.0}, {Vec2(10, 1), 3.0}, {Vec2(0, 1), 13.0}})};
  const SpaceTimePlan p = plan(*model, {0, 1}, fixed, 11, 3);
  ASSERT_TRUE(p.found);
  bool usedPocket = false;
  for (const TimedPoint& q : p.path.points) usedPocket = usedPocket || q.position == Vec2(5, 2);
  EXPECT_TRUE(usedPocket);
  EXPECT_TRUE(sampledClear(p.path, fixed, kSafetyMargin, p.path.endTime() + 5));
  // without the pocket there is no way past
  blocked.at(5, 2) = 1;
  const auto closed = modelOf(blocked, {10, 1});
  EXPECT_FALSE(plan(*closed, {0, 1}, fixed, 11, 3).found);
}

TEST(SpaceTimePlanner, ARobotParkedForGoodInAOneCellCorridorBlocksTheWay) {
  Grid<std::uint8_t> blocked(5, 1, 0);
  const auto model = modelOf(blocked, {4, 0});
  // the other robot stands at (2,0) and, its schedule ending there, stays for good
  const std::vector<TimedPath> fixed{line(0, {{Vec2(2, 0), 0.0}, {Vec2(2, 0), 3.0}})};
  const SpaceTimePlan p = plan(*model, {0, 0}, fixed, 5, 1);
  EXPECT_FALSE(p.found);  // the corridor is shut
  // the same robot walking out of the corridor's end at t = 3 (up a side cell) frees it
  Grid<std::uint8_t> side(5, 2, 1);
  for (int x = 0; x < 5; ++x) side.at(x, 0) = 0;
  side.at(2, 1) = 0;
  const auto open = modelOf(side, {4, 0});
  const std::vector<TimedPath> leaves{
      line(0, {{Vec2(2, 0), 0.0}, {Vec2(2, 0), 3.0}, {Vec2(2, 1), 4.0}})};
  const SpaceTimePlan q = plan(*open, {0, 0}, leaves, 5, 2);
  ASSERT_TRUE(q.found);
  EXPECT_GT(q.path.haltedSeconds(), 0.0);  // it waits for the other to step aside
  EXPECT_TRUE(sampledClear(q.path, leaves, kSafetyMargin, q.path.endTime() + 5));
}

// brute force: Dijkstra over (cell, time index) on a time grid of dt, departures only at grid
// times, collisions by sampling; returns the earliest arrival at the goal that stays clear
double bruteForceArrival(const Grid<std::uint8_t>& blocked, Cell start, Cell goal,
                         const std::vector<TimedPath>& fixed, double dt, int horizon) {
  const int w = blocked.width();
  const int h = blocked.height();
  const auto clearStanding = [&](Cell c, double t0, double t1) {
    for (double t = t0; t <= t1 + 1e-12; t += 0.01)
      for (const TimedPath& f : fixed) {
        const Vec2 b = f.at(t);
        const double hh = 0.8 + kSafetyMargin - 1e-6;
        if (std::abs(c.x - b.x()) < hh && std::abs(c.y - b.y()) < hh) return false;
      }
    return true;
  };
  const auto clearMove = [&](Cell a, Cell b, double t0, double d) {
    for (double s = 0; s <= d + 1e-12; s += 0.01) {
      const Vec2 p = centreOf(a) + (centreOf(b) - centreOf(a)) * (s / d);
      for (const TimedPath& f : fixed) {
        const Vec2 o = f.at(t0 + s);
        const double hh = 0.8 + kSafetyMargin - 1e-6;
        if (std::abs(p.x() - o.x()) < hh && std::abs(p.y() - o.y()) < hh) return false;
      }
    }
    return true;
  };
  double last = 0.0;
  for (const TimedPath& f : fixed) last = std::max(last, f.endTime());
  using Item = std::pair<double, std::pair<int, int>>;  // (arrival, (cell, k))
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  std::vector<std::vector<char>> seen(static_cast<std::size_t>(w * h),
                                      std::vector<char>(static_cast<std::size_t>(horizon), 0));
  open.push({0.0, {start.y * w + start.x, 0}});
  while (!open.empty()) {
    auto [arrival, ck] = open.top();
    open.pop();
    auto [ci, k] = ck;
    if (seen[static_cast<std::size_t>(ci)][static_cast<std::size_t>(k)]) continue;
    seen[static_cast<std::size_t>(ci)][static_cast<std::size_t>(k)] = 1;
    const Cell c{ci % w, ci / w};
    const double t = k * dt;
    if (c == goal && clearStanding(c, std::max(arrival, 0.0), std::max(last, t) + 2.0))
      return arrival;
    // wait one grid step
    if (k + 1 < horizon && clearStanding(c, t, t + dt)) open.push({t + dt, {ci, k + 1}});
    for (int d = 0; d < 8; ++d) {
      const Cell n{c.x + kDirX[d], c.y + kDirY[d]};
      if (n.x < 0 || n.y < 0 || n.x >= w || n.y >= h || blocked[n]) continue;
      if ((d & 1) && (blocked[Cell{c.x + kDirX[d], c.y}] || blocked[Cell{c.x, c.y + kDirY[d]}]))
        continue;
      const double len = (d & 1) ? std::sqrt(2.0) : 1.0;
      if (!clearMove(c, n, t, len)) continue;
      const int kn = static_cast<int>(std::ceil((t + len) / dt - 1e-9));
      if (kn >= horizon) continue;
      if (!clearStanding(n, t + len, kn * dt)) continue;
      open.push({t + len, {n.y * w + n.x, kn}});
    }
  }
  return std::numeric_limits<double>::infinity();
}

TEST(SpaceTimePlanner, MatchesABruteForceSearchOnRandomSmallInstances) {
  std::mt19937 random(20261215);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 5;
    const int h = 4;
    Grid<std::uint8_t> blocked(w, h, 0);
    for (int i = 0; i < 3; ++i)
      blocked.at(static_cast<int>(random() % w), static_cast<int>(random() % h)) = 1;
    const auto freeCell = [&] {
      for (;;) {
        const Cell c{static_cast<int>(random() % w), static_cast<int>(random() % h)};
        if (!blocked[c]) return c;
      }
    };
    const Cell start = freeCell();
    const Cell goal = freeCell();
    // one other robot: a random walk of 4-connected unit moves and waits from a free cell
    TimedPath other;
    other.robot = 0;
    Cell at = freeCell();
    if (at == start) continue;
    double t = 0.0;
    other.points.push_back({centreOf(at), t});
    for (int step = 0; step < 6; ++step) {
      const int d = static_cast<int>(random() % 5) * 2;  // 0,2,4,6 moves; 8 = wait
      const Cell n = d == 8 ? at : Cell{at.x + kDirX[d], at.y + kDirY[d]};
      if (n.x < 0 || n.y < 0 || n.x >= w || n.y >= h || blocked[n]) continue;
      t += 1.0;
      at = n;
      other.points.push_back({centreOf(at), t});
    }
    if (at == goal) continue;
    const auto model = modelOf(blocked, goal);
    if (model->at(model->graph.stateOf(start)) == std::numeric_limits<double>::infinity()) continue;
    const SpaceTimePlan p = plan(*model, start, {other}, w, h);
    const double brute = bruteForceArrival(blocked, start, goal, {other}, 0.05, 600);
    if (!p.found) {
      EXPECT_EQ(brute, std::numeric_limits<double>::infinity()) << "trial " << trial;
      continue;
    }
    ++compared;
    EXPECT_TRUE(sampledClear(p.path, {other}, kSafetyMargin, p.path.endTime() + 8))
        << "trial " << trial;
    // SIPP departs at any instant, the brute force only on a 0.05 s grid
    EXPECT_LE(p.path.endTime(), brute + 1e-6) << "trial " << trial;
    EXPECT_LE(brute - p.path.endTime(), 0.05 * 12) << "trial " << trial;
  }
  EXPECT_GT(compared, 15);
}

}  // namespace
}  // namespace fleet
