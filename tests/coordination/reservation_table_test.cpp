// The reservation table (reservation_table.cpp): unsafe standing and departure times checked
// against a brute-force sampler of the footprints on random schedules, the earliest safe
// departure against the unsafe intervals, the pad, self and blockers, and interval merging.

#include "fleet/coordination/reservation_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace fleet {
namespace {

constexpr double kTableMargin = 0.1;
constexpr double kTableMaxSize = 0.8;
constexpr int kTableSide = 8;

TimedPath reservedPath(int robot, std::vector<std::pair<Vec2, double>> points, double size = 0.8) {
  TimedPath p;
  p.robot = robot;
  p.size = size;
  for (auto& [x, t] : points) p.points.push_back({x, t});
  return p;
}

// a random schedule from t = 0 on the cell centres of a 6 x 6 area: 3 or 4 pieces, each an
// 8-connected move or a halt lasting 1 to 2 s (every axis at most 1 cell/s)
TimedPath randomReservedPath(std::mt19937& rng, int robot) {
  std::uniform_int_distribution<int> cell(1, 6);
  std::uniform_int_distribution<int> dir(-1, 1);
  std::uniform_real_distribution<double> span(1.0, 2.0);
  TimedPath p;
  p.robot = robot;
  p.size = rng() % 2 == 0 ? 0.8 : 0.5;
  p.points.push_back({Vec2(cell(rng), cell(rng)), 0.0});
  const int pieces = 3 + static_cast<int>(rng() % 2);
  for (int k = 0; k < pieces; ++k) {
    const Vec2 last = p.points.back().position;
    Vec2 next = last + Vec2(dir(rng), dir(rng));
    if (next.x() < 1 || next.y() < 1 || next.x() > 6 || next.y() > 6) next = last;
    p.points.push_back({next, p.points.back().time + span(rng)});
  }
  return p;
}

// Chebyshev distance from q to where schedule p is at time t, or +infinity before it starts
// (the table holds nothing before a schedule's first waypoint)
double gapTo(const TimedPath& p, const Vec2& q, double t) {
  if (t < p.points.front().time) return kNever;
  return (p.at(t) - q).cwiseAbs().maxCoeff();
}

bool insideSome(const std::vector<TimeInterval>& intervals, double t) {
  return std::any_of(intervals.begin(), intervals.end(),
                     [t](const TimeInterval& u) { return u.lo < t && t < u.hi; });
}

// the first departure >= lo outside every (open) unsafe interval, +infinity unless < hi
double firstSafeDeparture(const std::vector<TimeInterval>& merged, double lo, double hi) {
  double tau = lo;
  for (const TimeInterval& u : merged)
    if (u.lo < tau && tau < u.hi) tau = u.hi;
  return tau < hi ? tau : kNever;
}

TEST(MergeIntervals, SortsAndMergesOverlapsButKeepsTouchingIntervalsApart) {
  std::vector<TimeInterval> v = {{3, 4}, {0, 1}, {1, 2}, {0.5, 0.8}, {1.5, 3.5}, {5, kNever}};
  mergeIntervals(v);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].lo, 0.0);
  EXPECT_EQ(v[0].hi, 1.0);
  EXPECT_EQ(v[1].lo, 1.0);
  EXPECT_EQ(v[1].hi, 4.0);
  EXPECT_EQ(v[2].lo, 5.0);
  EXPECT_EQ(v[2].hi, kNever);
  std::vector<TimeInterval> empty;
  mergeIntervals(empty);
  EXPECT_TRUE(empty.empty());
}

TEST(MergeIntervals, CoversTheSameTimesAsItsInput) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> at(0.0, 10.0);
  std::uniform_real_distribution<double> len(0.01, 2.0);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<TimeInterval> input;
    const int n = static_cast<int>(rng() % 12);
    for (int k = 0; k < n; ++k) {
      const double lo = std::round(at(rng) * 4.0) / 4.0;  // on a grid: touching ends happen
      input.push_back({lo, lo + std::round(len(rng) * 4.0 + 1.0) / 4.0});
    }
    std::vector<TimeInterval> merged = input;
    mergeIntervals(merged);
    for (std::size_t k = 0; k < merged.size(); ++k) {
      EXPECT_LT(merged[k].lo, merged[k].hi);
      if (k > 0) {
        EXPECT_GE(merged[k].lo, merged[k - 1].hi) << "trial " << trial;
      }
    }
    for (double t = -0.5; t < 13.0; t += 0.125) {  // the grid and the points between
      EXPECT_EQ(insideSome(merged, t), insideSome(input, t)) << "trial " << trial << " t " << t;
    }
  }
}

TEST(ReservationTable, AHandMadeScheduleBlocksTheTimesItPassesAndWhereItParks) {
  // robot 5 walks (0,0) -> (4,0) in 4 s and parks there; clearance 0.8 + 0.1
  ReservationTable table(kTableSide, kTableSide, kTableMargin, kTableMaxSize, 0.0);
  const TimedPath walk = reservedPath(5, {{Vec2(0, 0), 0.0}, {Vec2(4, 0), 4.0}});
  table.add(walk);
  EXPECT_EQ(table.size(), 2u);  // the walk and the parking
  std::vector<TimeInterval> mid = table.unsafeStanding(Vec2(2, 0), 0.8);
  ASSERT_EQ(mid.size(), 1u);
  EXPECT_NEAR(mid[0].lo, 1.1, 1e-12);
  EXPECT_NEAR(mid[0].hi, 2.9, 1e-12);
  // the walk's arrival and the parking touch at t = 4 (open intervals stay apart)
  std::vector<TimeInterval> end = table.unsafeStanding(Vec2(4, 0), 0.8);
  ASSERT_EQ(end.size(), 2u);
  EXPECT_NEAR(end[0].lo, 3.1, 1e-12);
  EXPECT_EQ(end[0].hi, 4.0);
  EXPECT_EQ(end[1].lo, 4.0);
  EXPECT_EQ(end[1].hi, kNever);
  EXPECT_TRUE(table.unsafeStanding(Vec2(2, 1), 0.8).empty());  // one lane up
  // without the parking the goal is free again once the walk is over
  ReservationTable walkOnly(kTableSide, kTableSide, kTableMargin, kTableMaxSize, 0.0);
  walkOnly.addUntilEnd(walk);
  EXPECT_EQ(walkOnly.size(), 1u);
  end = walkOnly.unsafeStanding(Vec2(4, 0), 0.8);
  ASSERT_EQ(end.size(), 1u);
  EXPECT_NEAR(end[0].lo, 3.1, 1e-12);
  EXPECT_EQ(end[0].hi, 4.0);
  // a move (2,1) -> (2,0) in 1 s meets the walk for departures in (0.1, 2.8): it is below
  // the lane from sigma = 0.1 on, and the walker is within 0.9 of x = 2 for t in (1.1, 2.9)
  std::vector<TimeInterval> cross = table.unsafeDepartures(Vec2(2, 1), Vec2(2, 0), 1.0, 0.8);
  ASSERT_EQ(cross.size(), 1u);
  EXPECT_NEAR(cross[0].lo, 0.1, 1e-9);
  EXPECT_NEAR(cross[0].hi, 2.8, 1e-9);
  EXPECT_EQ(table.earliestDeparture(Vec2(2, 1), Vec2(2, 0), 1.0, 0.8, 0.0, 10.0), 0.0);
  EXPECT_NEAR(table.earliestDeparture(Vec2(2, 1), Vec2(2, 0), 1.0, 0.8, 0.5, 10.0), 2.8, 1e-9);
  EXPECT_EQ(table.earliestDeparture(Vec2(2, 1), Vec2(2, 0), 1.0, 0.8, 0.5, 2.0), kNever);
  // an instantaneous piece cannot be walked and is not registered
  ReservationTable jumps(kTableSide, kTableSide, kTableMargin, kTableMaxSize, 0.0);
  jumps.add(reservedPath(1, {{Vec2(0, 0), 0.0}, {Vec2(1, 0), 1.0}, {Vec2(3, 0), 1.0}}));
  EXPECT_EQ(jumps.size(), 2u);
}

TEST(ReservationTable, SelfIsIgnoredAndBlockersAreTheRobotsThatMadeTimesUnsafe) {
  ReservationTable table(kTableSide, kTableSide, kTableMargin, kTableMaxSize, 0.0);
  table.add(reservedPath(5, {{Vec2(0, 0), 0.0}, {Vec2(4, 0), 4.0}}));
  table.add(reservedPath(2, {{Vec2(2, 3), 0.0}, {Vec2(2, 3), 1.0}}));  // parks far away
  EXPECT_TRUE(table.blockers().empty());
  EXPECT_FALSE(table.unsafeStanding(Vec2(2, 0), 0.8).empty());
  EXPECT_EQ(table.blockers(), (std::vector<int>{5}));
  EXPECT_FALSE(table.unsafeStanding(Vec2(2, 3), 0.8).empty());
  EXPECT_EQ(table.blockers(), (std::vector<int>{5, 2}));
  table.clearBlockers();
  EXPECT_TRUE(table.blockers().empty());
  table.setSelf(5);
  EXPECT_TRUE(table.unsafeStanding(Vec2(2, 0), 0.8).empty());
  EXPECT_TRUE(table.unsafeDepartures(Vec2(2, 1), Vec2(2, 0), 1.0, 0.8).empty());
  EXPECT_EQ(table.earliestDeparture(Vec2(2, 1), Vec2(2, 0), 1.0, 0.8, 0.5, 10.0), 0.5);
  EXPECT_TRUE(table.blockers().empty());
  table.setSelf(-1);
  EXPECT_FALSE(table.unsafeStanding(Vec2(2, 0), 0.8).empty());
}

TEST(ReservationTable, UnsafeStandingTimesAreExactlyWhenFootprintsOverlap) {
  std::mt19937 rng(1212);
  std::uniform_real_distribution<double> where(0.6, 6.4);
  int unsafe = 0;
  int safe = 0;
  for (int trial = 0; trial < 40; ++trial) {
    ReservationTable table(kTableSide, kTableSide, kTableMargin, kTableMaxSize, 0.0);
    std::vector<TimedPath> fixed;
    for (int r = 0; r < 3; ++r) {
      fixed.push_back(randomReservedPath(rng, r));
      table.add(fixed.back());
    }
    for (int query = 0; query < 4; ++query) {
      const Vec2 q(where(rng), where(rng));
      const double size = rng() % 2 == 0 ? 0.8 : 0.5;
      const std::vector<TimeInterval> got = table.unsafeStanding(q, size);
      for (double t = -0.5; t < 10.0; t += 0.01) {
        bool overlap = false;  // some footprint clearly overlaps
        bool clear = true;     // every footprint is clearly apart
        for (const TimedPath& p : fixed) {
          const double h = 0.5 * (size + p.size) + kTableMargin;
          const double gap = gapTo(p, q, t);
          overlap = overlap || gap < h - 1e-6;
          clear = clear && gap > h + 1e-6;
        }
        if (overlap) {
          EXPECT_TRUE(insideSome(got, t)) << "trial " << trial << " t " << t;
          ++unsafe;
        } else if (clear) {
          EXPECT_FALSE(insideSome(got, t)) << "trial " << trial << " t " << t;
          ++safe;
        }
      }
    }
  }
  EXPECT_GT(unsafe, 1000);
  EXPECT_GT(safe, 1000);
}

TEST(ReservationTable, UnsafeDeparturesAreExactlyTheMovesThatMeetASchedule) {
  std::mt19937 rng(3434);
  std::uniform_int_distribution<int> cell(1, 6);
  std::uniform_int_distribution<int> dir(-1, 1);
  int unsafe = 0;
  int safe = 0;
  for (int trial = 0; trial < 16; ++trial) {
    ReservationTable table(kTableSide, kTableSide, kTableMargin, kTableMaxSize, 0.0);
    std::vector<TimedPath> fixed;
    for (int r = 0; r < 3; ++r) {
      fixed.push_back(randomReservedPath(rng, r));
      table.add(fixed.back());
    }
    const Vec2 q0(cell(rng), cell(rng));
    Vec2 step(dir(rng), dir(rng));
    if (step == Vec2(0, 0)) step = Vec2(1, 0);
    const Vec2 q1 = q0 + step;
    const double duration = step.norm();  // 1 cell/s
    const double size = rng() % 2 == 0 ? 0.8 : 0.5;
    const std::vector<TimeInterval> got = table.unsafeDepartures(q0, q1, duration, size);
    // relative motion is at most 2 cells/s per axis: sigma steps of 0.004 move 0.008
    for (double tau = -2.0; tau < 8.0; tau += 0.025) {
      bool overlap = false;
      bool clear = true;
      for (double sigma = 0.0; sigma <= duration + 1e-12 && !overlap; sigma += 0.004) {
        const Vec2 me = q0 + (q1 - q0) * (sigma / duration);
        for (const TimedPath& p : fixed) {
          const double h = 0.5 * (size + p.size) + kTableMargin;
          const double gap = gapTo(p, me, tau + sigma);
          overlap = overlap || gap < h - 0.02;
          clear = clear && gap > h + 0.02;
        }
      }
      if (overlap) {
        EXPECT_TRUE(insideSome(got, tau)) << "trial " << trial << " tau " << tau;
        ++unsafe;
      } else if (clear) {
        EXPECT_FALSE(insideSome(got, tau)) << "trial " << trial << " tau " << tau;
        ++safe;
      }
    }
    // a window [from, until] answers the same inside it
    const std::vector<TimeInterval> window = table.unsafeDepartures(q0, q1, duration, size, 2, 4);
    for (double tau = 2.0; tau <= 4.0; tau += 0.01)
      EXPECT_EQ(insideSome(window, tau), insideSome(got, tau)) << "trial " << trial;
  }
  EXPECT_GT(unsafe, 200);
  EXPECT_GT(safe, 1000);
}

TEST(ReservationTable, EarliestDepartureIsTheFirstTimeOutsideTheUnsafeIntervals) {
  std::mt19937 rng(5656);
  std::uniform_int_distribution<int> cell(1, 6);
  std::uniform_int_distribution<int> dir(-1, 1);
  std::uniform_real_distribution<double> from(-1.0, 8.0);
  std::uniform_real_distribution<double> span(0.2, 4.0);
  int waited = 0;
  for (const double pad : {0.0, 0.15}) {
    for (int trial = 0; trial < 60; ++trial) {
      ReservationTable table(kTableSide, kTableSide, kTableMargin, kTableMaxSize, pad);
      for (int r = 0; r < 4; ++r) table.add(randomReservedPath(rng, r));
      const Vec2 q0(cell(rng), cell(rng));
      const Vec2 q1 = q0 + Vec2(dir(rng), dir(rng));  // a halt in place now and then
      const double duration = std::max(1.0, (q1 - q0).norm());
      const double size = rng() % 2 == 0 ? 0.8 : 0.5;
      const double lo = from(rng);
      const double hi = trial % 3 == 0 ? kNever : lo + span(rng);
      const std::vector<TimeInterval> unsafe =
          table.unsafeDepartures(q0, q1, duration, size, lo, hi);
      const double expected = firstSafeDeparture(unsafe, lo, hi);
      EXPECT_EQ(table.earliestDeparture(q0, q1, duration, size, lo, hi), expected)
          << "pad " << pad << " trial " << trial;
      waited += expected > lo ? 1 : 0;
    }
  }
  EXPECT_GT(waited, 20);
}

TEST(ReservationTable, ThePadWidensEveryUnsafeIntervalOnBothSides) {
  std::mt19937 rng(7878);
  std::uniform_real_distribution<double> where(0.6, 6.4);
  for (int trial = 0; trial < 30; ++trial) {
    ReservationTable bare(kTableSide, kTableSide, kTableMargin, kTableMaxSize, 0.0);
    ReservationTable padded(kTableSide, kTableSide, kTableMargin, kTableMaxSize, 0.25);
    for (int r = 0; r < 3; ++r) {
      const TimedPath p = randomReservedPath(rng, r);
      bare.add(p);
      padded.add(p);
    }
    const Vec2 q(where(rng), where(rng));
    std::vector<TimeInterval> expected = bare.unsafeStanding(q, 0.8);
    for (TimeInterval& u : expected) u = {u.lo - 0.25, u.hi + 0.25};
    mergeIntervals(expected);
    const std::vector<TimeInterval> got = padded.unsafeStanding(q, 0.8);
    ASSERT_EQ(got.size(), expected.size()) << "trial " << trial;
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_NEAR(got[k].lo, expected[k].lo, 1e-12) << "trial " << trial;
      if (std::isinf(expected[k].hi)) {
        EXPECT_TRUE(std::isinf(got[k].hi));
      } else {
        EXPECT_NEAR(got[k].hi, expected[k].hi, 1e-12) << "trial " << trial;
      }
    }
  }
}

}  // namespace
}  // namespace fleet
