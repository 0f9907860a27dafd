#include "fleet/coordination/schedule_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

namespace fleet {
namespace {

using ViolationKind = ScheduleViolation::Kind;

// a robot's schedule from (x, y, t) triples
TimedPath path(int robot, std::vector<std::array<double, 3>> points, double size = 0.8) {
  TimedPath p;
  p.robot = robot;
  p.size = size;
  for (const auto& [x, y, t] : points) p.points.push_back({Vec2(x, y), t});
  return p;
}

Grid<std::uint8_t> emptyGrid(int w, int h) {
  return Grid<std::uint8_t>(w, h, 0);
}

TEST(ScheduleCheck, SwapIsACollisionWhereTheGrownFootprintsFirstMeet) {
  // exchanging (0,0) and (1,0) in one second: dx = 2t - 1, overlap while |dx| < 0.8 + 0.1
  const std::vector<TimedPath> robots{path(0, {{0, 0, 0}, {1, 0, 1}}),
                                      path(1, {{1, 0, 0}, {0, 0, 1}})};
  const auto v = checkSchedule(emptyGrid(3, 1), robots, 0.1);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->kind, ViolationKind::Collision);
  EXPECT_EQ(v->robotA, 0);
  EXPECT_EQ(v->robotB, 1);
  EXPECT_NEAR(v->time, 0.05, 1e-12);
  EXPECT_NEAR(v->place.x(), 0.5, 1e-12);
  EXPECT_NEAR(v->place.y(), 0.0, 1e-12);
}

TEST(ScheduleCheck, VertexMeetingIsACollisionBeforeBothReachTheCell) {
  // both enter (1,1) at t = 1, one from the west, one from the south: overlap once both
  // are within 0.9 of each other on both axes, |t - 1| < 0.9
  const std::vector<TimedPath> robots{path(0, {{0, 1, 0}, {1, 1, 1}}),
                                      path(1, {{1, 0, 0}, {1, 1, 1}})};
  const auto v = checkSchedule(emptyGrid(2, 2), robots, 0.1);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->kind, ViolationKind::Collision);
  EXPECT_NEAR(v->time, 0.1, 1e-12);
  // and with the second robot a second late they never meet... except that the first one
  // stays on (1,1) for good, so the second still collides when it arrives
  const std::vector<TimedPath> late{path(0, {{0, 1, 0}, {1, 1, 1}}),
                                    path(1, {{1, 0, 1}, {1, 1, 2}})};
  const auto w = checkSchedule(emptyGrid(2, 2), late, 0.1);
  ASSERT_TRUE(w);
  EXPECT_NEAR(w->time, 1.1, 1e-12);
}

TEST(ScheduleCheck, DiagonalMovePastARobotOnAnOrthogonalNeighbourCollides) {
  // (0,0) -> (1,1) at sqrt 2 cells/s... over sqrt 2 s, while the other stands on (1,0):
  // d = (tau - 1, tau), |d| < 0.9 on both axes for tau in (0.1, 0.9)
  const std::vector<TimedPath> robots{path(0, {{0, 0, 0}, {1, 1, std::numbers::sqrt2}}),
                                      path(1, {{1, 0, 0}})};
  const auto v = checkSchedule(emptyGrid(2, 2), robots, 0.1);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->kind, ViolationKind::Collision);
  EXPECT_NEAR(v->time, 0.1 * std::numbers::sqrt2, 1e-12);
  // the footprints of side 0.8 overlap even without a margin (tau in (0.2, 0.8))
  const auto w = checkSchedule(emptyGrid(2, 2), robots, 0.0);
  ASSERT_TRUE(w);
  EXPECT_NEAR(w->time, 0.2 * std::numbers::sqrt2, 1e-12);
}

TEST(ScheduleCheck, CornerCutThroughABlockedCellIsReported) {
  Grid<std::uint8_t> grid = emptyGrid(2, 2);
  grid.at(1, 0) = 1;
  const std::vector<TimedPath> robots{path(0, {{0, 0, 0}, {1, 1, std::numbers::sqrt2}})};
  // footprint half 0.4 against the cell's half 0.5: tau in (0.1, 0.9)
  const auto v = checkSchedule(grid, robots, 0.1);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->kind, ViolationKind::Blocked);
  EXPECT_EQ(v->robotA, 0);
  EXPECT_EQ(v->cell, (Cell{1, 0}));
  EXPECT_NEAR(v->time, 0.1 * std::numbers::sqrt2, 1e-12);
  EXPECT_NEAR(v->place.x(), 0.1, 1e-12);
  // along the free edges instead, the footprint never overlaps the cell
  const std::vector<TimedPath> around{path(0, {{0, 0, 0}, {0, 1, 1}, {1, 1, 2}})};
  EXPECT_FALSE(checkSchedule(grid, around, 0.1));
}

TEST(ScheduleCheck, StandingOnABlockedCellOrOutsideTheGrid) {
  Grid<std::uint8_t> grid = emptyGrid(4, 4);
  grid.at(2, 2) = 1;
  const auto v = checkSchedule(grid, {path(0, {{2, 2, 3}})}, 0.1);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->kind, ViolationKind::Blocked);
  EXPECT_EQ(v->time, 0.0);  // it stands there from t = 0
  // leaving through the east border: x + 0.4 > 3.5 from x = 3.1 on
  const auto w = checkSchedule(grid, {path(0, {{3, 0, 0}, {4, 0, 1}})}, 0.1);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->kind, ViolationKind::Outside);
  EXPECT_NEAR(w->time, 0.1, 1e-12);
  EXPECT_NEAR(w->place.x(), 3.1, 1e-12);
  // a robot bigger than the grid is outside at once
  const auto big = checkSchedule(grid, {path(0, {{1.5, 1.5, 0}}, 5.0)}, 0.1);
  ASSERT_TRUE(big);
  EXPECT_EQ(big->kind, ViolationKind::Outside);
  EXPECT_EQ(big->time, 0.0);
}

TEST(ScheduleCheck, ParallelMovesOneCellApartAreValid) {
  // side by side at the same speed: |dy| = 1 >= 0.8 + 0.1 all the time
  const std::vector<TimedPath> robots{path(0, {{0, 0, 0}, {5, 0, 5}}),
                                      path(1, {{0, 1, 0}, {5, 1, 5}}),
                                      path(2, {{5, 2, 0}, {0, 2, 5}})};
  EXPECT_FALSE(checkSchedule(emptyGrid(6, 3), robots, 0.1));
  // touching is not overlapping: a margin of 0.2 makes |dy| = 1 exactly the reach
  EXPECT_FALSE(checkSchedule(emptyGrid(6, 3), robots, 0.2));
  // with a margin of 0.25 they are too close
  const auto v = checkSchedule(emptyGrid(6, 3), robots, 0.25);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->time, 0.0);
}

TEST(ScheduleCheck, TheEarliestOfSeveralViolationsIsChosen) {
  Grid<std::uint8_t> grid = emptyGrid(10, 10);
  grid.at(5, 5) = 1;
  const TimedPath intoBlock = path(0, {{2, 5, 0}, {5, 5, 3}});  // touches (5,5) at t = 2.1
  const TimedPath walker = path(1, {{0, 0, 0}, {0, 8, 8}});     // meets the stander at t = 3.1
  const TimedPath stander = path(2, {{0, 4, 0}});
  const TimedPath leaver = path(3, {{9, 0, 0}, {11, 0, 2}});  // outside at t = 0.1
  {
    const auto v = checkSchedule(grid, {intoBlock, walker, stander, leaver}, 0.1);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->kind, ViolationKind::Outside);
    EXPECT_EQ(v->robotA, 3);
    EXPECT_NEAR(v->time, 0.1, 1e-12);
  }
  {
    const auto v = checkSchedule(grid, {walker, stander, intoBlock}, 0.1);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->kind, ViolationKind::Blocked);
    EXPECT_EQ(v->robotA, 0);
    EXPECT_EQ(v->cell, (Cell{5, 5}));
    EXPECT_NEAR(v->time, 2.1, 1e-12);
  }
  {
    const auto v = checkSchedule(grid, {walker, stander}, 0.1);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->kind, ViolationKind::Collision);
    EXPECT_EQ(v->robotA, 1);
    EXPECT_EQ(v->robotB, 2);
    EXPECT_NEAR(v->time, 3.1, 1e-12);
  }
  // a later collision between other robots does not hide an earlier one
  const TimedPath early1 = path(4, {{8, 8, 5}, {9, 8, 6}});  // meets early2 around t = 5
  const TimedPath early2 = path(5, {{9, 8, 5}, {8, 8, 6}});
  const auto v = checkSchedule(grid, {walker, stander, early1, early2}, 0.1);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->robotA, 1);
  EXPECT_NEAR(v->time, 3.1, 1e-12);
}

// ---- property: the exact check against a brute-force sampler --------------------------------

// position at t with linear motion between waypoints (written here, not TimedPath::at)
Vec2 sampledAt(const TimedPath& p, double t) {
  if (t <= p.points.front().time) return p.points.front().position;
  for (std::size_t k = 1; k < p.points.size(); ++k) {
    const TimedPoint& a = p.points[k - 1];
    const TimedPoint& b = p.points[k];
    if (t <= b.time)
      return a.position + (b.position - a.position) * ((t - a.time) / (b.time - a.time));
  }
  return p.points.back().position;
}

// does anything go wrong at time t? (robots' footprints, blocked cells, the grid's border)
bool violatedAt(const Grid<std::uint8_t>& grid, const std::vector<TimedPath>& robots, double margin,
                double t) {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const Vec2 p = sampledAt(robots[i], t);
    const double h = robots[i].size / 2;
    if (p.x() - h < -0.5 || p.y() - h < -0.5 || p.x() + h > grid.width() - 0.5 ||
        p.y() + h > grid.height() - 0.5)
      return true;
    for (int y = 0; y < grid.height(); ++y)
      for (int x = 0; x < grid.width(); ++x)
        if (grid.at(x, y) && std::abs(p.x() - x) < h + 0.5 && std::abs(p.y() - y) < h + 0.5)
          return true;
    for (std::size_t j = i + 1; j < robots.size(); ++j) {
      const Vec2 q = sampledAt(robots[j], t);
      const double reach = h + robots[j].size / 2 + margin;
      if (std::abs(p.x() - q.x()) < reach && std::abs(p.y() - q.y()) < reach) return true;
    }
  }
  return false;
}

TEST(ScheduleCheck, AgreesWithABruteForceSamplerOnRandomSchedules) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr double kStep = 1.0 / 200.0;
  int violations = 0;
  int valid = 0;
  int short_ = 0;  // violations shorter than a sample step
  for (int trial = 0; trial < 1000; ++trial) {
    Grid<std::uint8_t> grid = emptyGrid(7, 7);
    for (std::size_t i = 0; i < grid.size(); ++i) grid[i] = unit(rng) < 0.05 ? 1 : 0;
    const double margin = std::array<double, 3>{0.0, 0.1, 0.3}[trial % 3];
    std::vector<TimedPath> robots;
    const int n = 2 + static_cast<int>(unit(rng) * 3);
    for (int r = 0; r < n; ++r) {
      TimedPath p;
      p.robot = r;
      p.size = 0.3 + 0.6 * unit(rng);
      double t = unit(rng) < 0.5 ? 0.0 : 2.0 * unit(rng);
      const int k = 1 + static_cast<int>(unit(rng) * 4);
      for (int w = 0; w < k; ++w) {
        // half the waypoints on cell centres, the rest anywhere on the grid
        Vec2 at(6.0 * unit(rng), 6.0 * unit(rng));
        if (unit(rng) < 0.5) at = at.array().round();
        if (w > 0 && unit(rng) < 0.25) at = p.points.back().position;  // a halt
        p.points.push_back({at, t});
        t += 0.2 + 2.0 * unit(rng);
      }
      robots.push_back(p);
    }
    double end = 0.0;
    for (const TimedPath& p : robots) end = std::max(end, p.endTime());
    std::optional<double> sampled;
    for (int s = 0; s * kStep <= end + kStep; ++s)
      if (violatedAt(grid, robots, margin, s * kStep)) {
        sampled = s * kStep;
        break;
      }
    const std::optional<ScheduleViolation> exact = checkSchedule(grid, robots, margin);
    SCOPED_TRACE("trial " + std::to_string(trial));
    if (sampled) {
      ASSERT_TRUE(exact) << "the sampler found a violation at t = " << *sampled;
      EXPECT_LE(exact->time, *sampled + 1e-9);
    }
    if (!exact) {
      ++valid;
      continue;
    }
    ++violations;
    // what the exact check found is real: dense sampling just after it sees it
    bool confirmed = false;
    for (int s = 0; s <= 2000 && !confirmed; ++s)
      confirmed = violatedAt(grid, robots, margin, exact->time + s * (kStep / 2000));
    EXPECT_TRUE(confirmed) << "no violation sampled just after t = " << exact->time;
    // a sampled violation is usually within a step of the exact one; when it is not, the
    // exact one was too short for the sampler (it saw none at the samples in between)
    if (sampled && exact->time < *sampled - kStep) {
      ++short_;
      std::printf("trial %d: %s at %.6f s, first sample at %.3f s\n", trial,
                  exact->kind == ViolationKind::Collision ? "collision" : "map violation",
                  exact->time, *sampled);
    }
  }
  // the generator makes both kinds of schedule
  std::printf("%d valid, %d with a violation\n", valid, violations);
  EXPECT_GT(valid, 20);
  EXPECT_GT(violations, 20);
  EXPECT_LT(short_, violations / 10);
}

TEST(ScheduleCheck, ThreeHundredRobotsOfAHundredWaypointsAreCheckedQuickly) {
  // a lattice of robots 2 cells apart moving in lockstep along one random walk: every pair's
  // motion boxes overlap, no pair ever comes close, nothing is blocked
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> step(-3.0, 3.0);
  std::vector<Vec2> walk{Vec2::Zero()};
  std::vector<double> times{0.0};
  for (int k = 1; k < 100; ++k) {
    walk.push_back(walk.back() + Vec2(step(rng), step(rng)));
    times.push_back(times.back() + 0.5 + std::abs(step(rng)));
  }
  Vec2 lo = walk[0], hi = walk[0];
  for (const Vec2& w : walk) {
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  std::vector<TimedPath> robots;
  for (int i = 0; i < 300; ++i) {
    const Vec2 home(2.0 * (i % 20) - lo.x() + 1.0, 2.0 * (i / 20) - lo.y() + 1.0);
    TimedPath p;
    p.robot = i;
    for (std::size_t k = 0; k < walk.size(); ++k) p.points.push_back({home + walk[k], times[k]});
    robots.push_back(p);
  }
  const int w = static_cast<int>(std::ceil(hi.x() - lo.x())) + 42;
  const int h = static_cast<int>(std::ceil(hi.y() - lo.y())) + 32;
  const auto began = std::chrono::steady_clock::now();
  EXPECT_FALSE(checkSchedule(emptyGrid(w, h), robots, 0.1));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  std::printf("300 robots x 100 waypoints on %dx%d: %.3f s\n", w, h, seconds);
  EXPECT_LT(seconds, 30.0);  // a generous bound (sanitizer builds are much slower)
}

}  // namespace
}  // namespace fleet
