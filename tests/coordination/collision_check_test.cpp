#include "fleet/coordination/collision_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>

namespace fleet {
namespace {

using Kind = CollisionFinding::Kind;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<Vec2> line(Vec2 from, Vec2 step, int cells) {
  std::vector<Vec2> pts;
  for (int i = 0; i <= cells; ++i) pts.push_back(from + static_cast<double>(i) * step);
  return pts;
}

// The report's crossing: Jay (0,0)->(20,20), Stella (20,0)->(0,20), both at sqrt(2) cells/s.
RobotTrack jay() {
  return makeTrack(0, line({0, 0}, {1, 1}, 20), std::numbers::sqrt2, 0.8);
}
RobotTrack stella() {
  return makeTrack(1, line({20, 0}, {-1, 1}, 20), std::numbers::sqrt2, 0.8);
}

TEST(CollisionCheck, ReportCrossingIsAVertexCollisionAtTheCentreAroundTenSeconds) {
  const auto f = findCollisions({jay(), stella()}, 0.1);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].robotA, 0);
  EXPECT_EQ(f[0].robotB, 1);
  EXPECT_EQ(f[0].kind, Kind::Vertex);
  // d(t) = (2t - 20, 0): overlap while |2t - 20| < 0.9
  EXPECT_NEAR(f[0].start, 9.55, 1e-9);
  EXPECT_NEAR(f[0].end, 10.45, 1e-9);
  // placed where they overlap most (the report's figure 4), not at the first contact
  EXPECT_NEAR(f[0].deepest, 10.0, 1e-9);
  EXPECT_NEAR(f[0].place.x(), 10.0, 1e-9);
  EXPECT_NEAR(f[0].place.y(), 10.0, 1e-9);
}

TEST(CollisionCheck, PlaceIsTheDeepestOverlapNotTheFirstContact) {
  // a robot crossing another one's path at a right angle, the other passing slightly off
  // centre: Chebyshev distance max(|2 - t|, |t - 2.3|) is least at t = 2.15
  const RobotTrack east = makeTrack(0, line({0, 0}, {1, 0}, 5), 1.0, 0.8);
  const RobotTrack north = makeTrack(1, line({2, -2.3}, {0, 1}, 5), 1.0, 0.8);
  const auto f = findCollisions({east, north}, 0.1);
  ASSERT_EQ(f.size(), 1u);
  // d(t) = (t - 2, 2.3 - t): overlap while both |.| < 0.9, t in (1.4, 2.9)
  EXPECT_NEAR(f[0].start, 1.4, 1e-9);
  EXPECT_NEAR(f[0].end, 2.9, 1e-9);
  EXPECT_NEAR(f[0].deepest, 2.15, 1e-9);
  EXPECT_NEAR(f[0].place.x(), 0.5 * (2.15 + 2.0), 1e-9);
  EXPECT_NEAR(f[0].place.y(), 0.5 * (0.0 + 2.15 - 2.3), 1e-9);
  // robots side by side all the way: every time is as deep, the earliest is taken
  const auto lane = [](int robot, double y) {
    return makeTrack(robot, line({0, y}, {1, 0}, 5), 1.0, 0.9);
  };
  const auto side = findCollisions({lane(0, 0), lane(1, 1)}, 0.2);
  ASSERT_EQ(side.size(), 1u);
  EXPECT_EQ(side[0].deepest, 0.0);
  EXPECT_NEAR(side[0].place.y(), 0.5, 1e-12);
}

TEST(CollisionCheck, DelayingStellaBeyondTheFootprintWidthRemovesTheCollision) {
  // with Stella delayed by d: d(t) = (2t - 20 - d, d), so they overlap iff d < h = 0.9
  EXPECT_TRUE(findPairCollisions(jay(), stella(), 0.1, 2.0).empty());
  EXPECT_TRUE(findPairCollisions(jay(), stella(), 0.1, 0.91).empty());
  // exactly at 0.9 they only touch (the outcome there depends on rounding)
  EXPECT_TRUE(findPairCollisions(jay(), stella(), 0.1, 0.9 + 1e-9).empty());
  EXPECT_FALSE(findPairCollisions(jay(), stella(), 0.1, 0.9 - 1e-9).empty());
  const auto close = findPairCollisions(jay(), stella(), 0.1, 0.89);
  ASSERT_EQ(close.size(), 1u);
  // the overlap window is |2t - 20.89| < 0.9
  EXPECT_NEAR(close[0].start, (20.89 - 0.9) / 2, 1e-9);
  EXPECT_NEAR(close[0].end, (20.89 + 0.9) / 2, 1e-9);
  for (int k = 0; k <= 150; ++k) {
    const double d = 0.01 * k;
    if (std::abs(d - 0.9) < 1e-6) continue;
    EXPECT_EQ(findPairCollisions(jay(), stella(), 0.1, d).empty(), d > 0.9) << "delay " << d;
    EXPECT_EQ(findPairCollisions(stella(), jay(), 0.1, d).empty(), d > 0.9) << "delay " << d;
  }
}

TEST(CollisionCheck, ExchangingNeighbouringCellsIsASwap) {
  const RobotTrack a = makeTrack(0, {{0, 0}, {1, 0}}, 1.0, 0.8);
  const RobotTrack b = makeTrack(1, {{1, 0}, {0, 0}}, 1.0, 0.8);
  const auto f = findCollisions({a, b}, 0.1);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, Kind::Swap);
  EXPECT_NEAR(f[0].start, 0.05, 1e-12);  // |2t - 1| < 0.9
  EXPECT_NEAR(f[0].end, 0.95, 1e-12);
  EXPECT_NEAR(f[0].place.x(), 0.5, 1e-12);
  EXPECT_NEAR(f[0].place.y(), 0.0, 1e-12);
  // a head-on meeting in a longer vertical corridor, different speeds
  const RobotTrack c = makeTrack(2, line({3, 0}, {0, 1}, 6), 2.0, 0.6);
  const RobotTrack d = makeTrack(3, line({3, 6}, {0, -1}, 6), 1.0, 0.6);
  const auto g = findCollisions({c, d}, 0.0);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].kind, Kind::Swap);
  EXPECT_NEAR(g[0].start, (6 - 0.6) / 3, 1e-12);  // |3t - 6| < 0.6 until c arrives
}

TEST(CollisionCheck, NeighbouringLanesOverlapOnlyWithLargeFootprints) {
  // same direction on adjacent rows, side by side the whole way (and at the goals)
  const auto lane = [](int robot, double y, double size) {
    return makeTrack(robot, line({0, y}, {1, 0}, 5), 1.0, size);
  };
  const auto big = findCollisions({lane(0, 0, 0.9), lane(1, 1, 0.9)}, 0.2);  // h = 1.1
  ASSERT_EQ(big.size(), 1u);
  EXPECT_EQ(big[0].kind, Kind::Footprint);
  EXPECT_EQ(big[0].start, 0.0);
  EXPECT_EQ(big[0].end, kInf);
  EXPECT_TRUE(findCollisions({lane(0, 0, 0.8), lane(1, 1, 0.8)}, 0.1).empty());  // h = 0.9

  // opposite directions on adjacent rows: passing side by side is a footprint, not a swap
  const RobotTrack east = makeTrack(0, line({0, 0}, {1, 0}, 5), 1.0, 0.9);
  const RobotTrack west = makeTrack(1, line({5, 1}, {-1, 0}, 5), 1.0, 0.9);
  const auto pass = findCollisions({east, west}, 0.2);
  ASSERT_EQ(pass.size(), 1u);
  EXPECT_EQ(pass[0].kind, Kind::Footprint);
  EXPECT_NEAR(pass[0].start, (5 - 1.1) / 2, 1e-12);  // |2t - 5| < 1.1
  EXPECT_NEAR(pass[0].end, (5 + 1.1) / 2, 1e-12);
  RobotTrack eastSmall = east, westSmall = west;
  eastSmall.size = westSmall.size = 0.8;
  EXPECT_TRUE(findCollisions({eastSmall, westSmall}, 0.1).empty());
}

TEST(CollisionCheck, RobotParkedOnAnotherPath) {
  const RobotTrack parked = makeTrack(1, {{5, 0}}, 1.0, 0.8);
  // ending on the parked robot: the overlap never ends
  const RobotTrack onto = makeTrack(0, line({0, 0}, {1, 0}, 5), 1.0, 0.8);
  const auto f = findCollisions({onto, parked}, 0.1);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0].start, 4.1, 1e-12);
  EXPECT_EQ(f[0].end, kInf);
  EXPECT_EQ(f[0].kind, Kind::Vertex);
  // driving through it: a finite window
  const RobotTrack through = makeTrack(0, line({0, 0}, {1, 0}, 10), 1.0, 0.8);
  const auto g = findCollisions({through, parked}, 0.1);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_NEAR(g[0].start, 4.1, 1e-12);
  EXPECT_NEAR(g[0].end, 5.9, 1e-12);
  EXPECT_EQ(g[0].kind, Kind::Vertex);
  // a robot that has arrived at its goal on the other's path
  const RobotTrack arrives = makeTrack(1, {{7, 2}, {7, 1}, {7, 0}}, 2.0, 0.8);
  const auto h = findCollisions({through, arrives}, 0.1);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_NEAR(h[0].start, 6.1, 1e-12);
  EXPECT_NEAR(h[0].end, 7.9, 1e-12);
}

TEST(CollisionCheck, GoingThereAndBackGivesTwoFindingsInTimeOrder) {
  const RobotTrack parked = makeTrack(1, {{2, 0}}, 1.0, 0.8);
  const RobotTrack shuttle = makeTrack(0, {{0, 0}, {4, 0}, {0, 0}}, 1.0, 0.8);
  const auto f = findCollisions({parked, shuttle}, 0.1);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].robotA, 0);
  EXPECT_EQ(f[0].robotB, 1);
  EXPECT_NEAR(f[0].start, 1.1, 1e-12);
  EXPECT_NEAR(f[0].end, 2.9, 1e-12);
  EXPECT_NEAR(f[1].start, 5.1, 1e-12);
  EXPECT_NEAR(f[1].end, 6.9, 1e-12);
}

TEST(CollisionCheck, DelayedRobotWaitsOnItsFirstPoint) {
  const RobotTrack a = makeTrack(0, line({0, 0}, {1, 0}, 4), 1.0, 0.8);
  const RobotTrack b = makeTrack(1, line({2, 0}, {0, 1}, 5), 1.0, 0.8);
  EXPECT_TRUE(findPairCollisions(a, b, 0.1, 0.0).empty());  // b leaves in time
  const auto f = findPairCollisions(a, b, 0.1, 3.0);        // b still standing at (2, 0)
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0].start, 1.1, 1e-12);
  EXPECT_NEAR(f[0].end, 2.9, 1e-12);
  EXPECT_EQ(f[0].kind, Kind::Vertex);
}

TEST(CollisionCheck, FindingsAreSortedByRobotIdsWhateverTheTrackOrder) {
  RobotTrack a = jay(), b = stella();
  a.robot = 7;
  b.robot = 2;
  const RobotTrack parked = makeTrack(5, {{20, 20}}, 1.0, 0.8);
  const auto f = findCollisions({a, parked, b}, 0.1);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].robotA, 2);
  EXPECT_EQ(f[0].robotB, 7);
  EXPECT_EQ(f[1].robotA, 5);
  EXPECT_EQ(f[1].robotB, 7);
  EXPECT_EQ(f[1].end, kInf);
}

TEST(CollisionCheck, ConflictGroupsSplitIntoComponents) {
  // 0 and 1 cross in the middle, 3 and 4 swap far away, 2 alone
  std::vector<RobotTrack> t = {jay(), stella(), makeTrack(2, line({0, 30}, {1, 0}, 10), 1.0, 0.8),
                               makeTrack(3, line({30, 0}, {1, 0}, 4), 1.0, 0.8),
                               makeTrack(4, line({34, 0}, {-1, 0}, 4), 1.0, 0.8)};
  const auto f = findCollisions(t, 0.1);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[1].kind, Kind::Swap);
  const auto g = conflictGroups(5, f);
  const std::vector<std::vector<int>> expected = {{0, 1}, {2}, {3, 4}};
  EXPECT_EQ(g, expected);

  CollisionFinding x;
  x.robotA = 2;
  x.robotB = 4;
  CollisionFinding y;
  y.robotA = 0;
  y.robotB = 4;
  const std::vector<std::vector<int>> chained = {{0, 2, 4}, {1}, {3}};
  EXPECT_EQ(conflictGroups(5, {x, y}), chained);
  const std::vector<std::vector<int>> singles = {{0}, {1}, {2}};
  EXPECT_EQ(conflictGroups(3, {}), singles);
  EXPECT_TRUE(conflictGroups(0, {}).empty());
}

TEST(CollisionCheck, KindNames) {
  EXPECT_STREQ(toString(Kind::Vertex), "vertex");
  EXPECT_STREQ(toString(Kind::Swap), "swap");
  EXPECT_STREQ(toString(Kind::Footprint), "footprint");
}

TEST(CollisionCheck, EmptyTracksNeverCollide) {
  const RobotTrack empty = makeTrack(1, {}, 1.0, 0.8);
  EXPECT_TRUE(findPairCollisions(jay(), empty, 0.1).empty());
  EXPECT_TRUE(findPairCollisions(empty, jay(), 0.1).empty());
}

// --- brute-force oracle --------------------------------------------------------------------

// Random 8-connected walk of 1..15 cells on a 10x10 grid (cells may repeat).
std::vector<Vec2> randomCellPath(std::mt19937& rng) {
  std::uniform_int_distribution<int> coord(0, 9), len(0, 14), dir(0, 7);
  int x = coord(rng), y = coord(rng);
  std::vector<Vec2> pts = {Vec2(x, y)};
  const int n = len(rng);
  while (static_cast<int>(pts.size()) <= n) {
    const int d = dir(rng);
    const int nx = x + kDirX[d], ny = y + kDirY[d];
    if (nx < 0 || ny < 0 || nx > 9 || ny > 9) continue;
    x = nx;
    y = ny;
    pts.emplace_back(x, y);
  }
  return pts;
}

// Position along raw waypoints (independent of RobotTrack::at).
Vec2 oraclePosition(const std::vector<Vec2>& pts, double speed, double t) {
  double s = std::max(0.0, speed * t);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double len = (pts[i] - pts[i - 1]).norm();
    if (s <= len) return len > 0 ? Vec2(pts[i - 1] + (s / len) * (pts[i] - pts[i - 1])) : pts[i];
    s -= len;
  }
  return pts.back();
}

struct Window {
  double start, end;
};

// Sampled overlap windows at 1e-3 s; a window still open at the horizon is infinite.
std::vector<Window> sampleWindows(const std::vector<Vec2>& pa, double va, double sa,
                                  const std::vector<Vec2>& pb, double vb, double sb, double margin,
                                  double delay, double horizon) {
  std::vector<Window> out;
  const long steps = static_cast<long>(horizon / 1e-3) + 1;
  bool open = false;
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    const bool hit = footprintsOverlap(oraclePosition(pa, va, t), sa,
                                       oraclePosition(pb, vb, t - delay), sb, margin);
    if (hit && !open) out.push_back({t, t});
    if (hit) out.back().end = t;
    open = hit;
  }
  if (open) out.back().end = kInf;
  return out;
}

TEST(CollisionCheck, AgreesWithABruteForceSamplerOnRandomTracks) {
  std::mt19937 rng(20240605);
  std::uniform_real_distribution<double> speed(0.5, 2.0), size(0.5, 0.9), margin(0.0, 0.2),
      delay(0.0, 3.0);
  int withFindings = 0, infinite = 0, swaps = 0, vertices = 0, footprints = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const auto pa = randomCellPath(rng), pb = randomCellPath(rng);
    const double va = speed(rng), vb = speed(rng), sa = size(rng), sb = size(rng);
    const double m = margin(rng), d = trial % 3 == 0 ? 0.0 : delay(rng);
    const RobotTrack a = makeTrack(0, pa, va, sa), b = makeTrack(1, pb, vb, sb);
    const auto exact = findPairCollisions(a, b, m, d);
    const double horizon = std::max(a.duration(), d + b.duration()) + 1.0;
    const auto sampled = sampleWindows(pa, va, sa, pb, vb, sb, m, d, horizon);
    SCOPED_TRACE("trial " + std::to_string(trial));

    const auto near = [](double x, double y) {
      return (std::isinf(x) && std::isinf(y)) || std::abs(x - y) <= 2e-3;
    };
    // every sampled window is an exact one, and every exact window longer than the step
    // is sampled
    for (const Window& w : sampled) {
      const bool matched = std::any_of(exact.begin(), exact.end(), [&](const CollisionFinding& f) {
        return near(f.start, w.start) && near(f.end, w.end);
      });
      EXPECT_TRUE(matched) << "sampled window [" << w.start << ", " << w.end << "]";
    }
    for (const CollisionFinding& f : exact) {
      EXPECT_LE(f.start, f.end);
      EXPECT_GE(f.start, 0.0);
      if (f.end - f.start < 3e-3) continue;
      const bool matched = std::any_of(sampled.begin(), sampled.end(), [&](const Window& w) {
        return near(f.start, w.start) && near(f.end, w.end);
      });
      EXPECT_TRUE(matched) << "exact window [" << f.start << ", " << f.end << "]";
    }
    for (std::size_t i = 1; i < exact.size(); ++i) EXPECT_LT(exact[i - 1].end, exact[i].start);
    withFindings += exact.empty() ? 0 : 1;
    for (const CollisionFinding& f : exact) {
      infinite += std::isinf(f.end) ? 1 : 0;
      swaps += f.kind == Kind::Swap ? 1 : 0;
      vertices += f.kind == Kind::Vertex ? 1 : 0;
      footprints += f.kind == Kind::Footprint ? 1 : 0;
    }
  }
  // the random cases exercise both outcomes and every kind
  EXPECT_GT(withFindings, 20);
  EXPECT_LT(withFindings, 290);
  EXPECT_GT(infinite, 0);
  EXPECT_GT(swaps, 0);
  EXPECT_GT(vertices, 0);
  EXPECT_GT(footprints, 0);
}

TEST(CollisionCheck, DeterministicAndIndependentOfTrackOrder) {
  std::mt19937 rng(7);
  std::vector<RobotTrack> tracks;
  for (int r = 0; r < 8; ++r) tracks.push_back(makeTrack(r, randomCellPath(rng), 1.0, 0.8));
  const auto first = findCollisions(tracks, 0.1);
  std::vector<RobotTrack> reversed(tracks.rbegin(), tracks.rend());
  for (const auto& other : {findCollisions(tracks, 0.1), findCollisions(reversed, 0.1)}) {
    ASSERT_EQ(other.size(), first.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
      EXPECT_EQ(other[i].robotA, first[i].robotA);
      EXPECT_EQ(other[i].robotB, first[i].robotB);
      EXPECT_EQ(other[i].kind, first[i].kind);
      EXPECT_EQ(other[i].start, first[i].start);
      EXPECT_EQ(other[i].end, first[i].end);
      EXPECT_EQ(other[i].place, first[i].place);
    }
  }
}

// spatial hashing (nearPairs) must find every collision of a large team: the same findings
// as checking every pair, on random walks over a 40 x 40 floor with parked robots among them
TEST(CollisionCheck, LargeTeamsFindWhatEveryPairFinds) {
  std::mt19937 rng(15);
  std::uniform_int_distribution<int> cell(0, 39);
  std::uniform_int_distribution<int> step(-1, 1);
  std::uniform_int_distribution<int> length(0, 60);
  std::uniform_real_distribution<double> speed(0.3, 2.0);
  for (int trial = 0; trial < 4; ++trial) {
    std::vector<RobotTrack> tracks;
    for (int r = 0; r < 60; ++r) {
      std::vector<Vec2> pts{Vec2(cell(rng), cell(rng))};
      const int n = r % 7 == 0 ? 0 : length(rng);  // some never move
      while (static_cast<int>(pts.size()) <= n) {
        const Vec2 p = pts.back() + Vec2(step(rng), step(rng));
        if (p.x() < 0 || p.y() < 0 || p.x() > 39 || p.y() > 39) continue;
        pts.push_back(p);
      }
      if (r % 11 == 0) pts.push_back(pts.back() + Vec2(12, 0));  // a long straight segment
      tracks.push_back(makeTrack(r, pts, speed(rng), r % 5 == 0 ? 1.6 : 0.8));
    }
    std::vector<CollisionFinding> every;
    for (std::size_t i = 0; i < tracks.size(); ++i)
      for (std::size_t j = i + 1; j < tracks.size(); ++j) {
        const auto pair = findPairCollisions(tracks[i], tracks[j], 0.1);
        every.insert(every.end(), pair.begin(), pair.end());
      }
    const std::vector<CollisionFinding> hashed = findCollisions(tracks, 0.1);
    ASSERT_EQ(hashed.size(), every.size()) << "trial " << trial;
    ASSERT_GT(hashed.size(), 10u);
    for (std::size_t k = 0; k < hashed.size(); ++k) {
      EXPECT_EQ(hashed[k].robotA, every[k].robotA);
      EXPECT_EQ(hashed[k].robotB, every[k].robotB);
      EXPECT_EQ(hashed[k].start, every[k].start);
      EXPECT_EQ(hashed[k].end, every[k].end);
      EXPECT_EQ(hashed[k].place, every[k].place);
    }
  }
}

TEST(CollisionCheck, NearPairsPairsOnlyBoxesThatShareABucket) {
  // 0 and 1 overlap in space and time; 2 is there later; 3 is far away
  const std::vector<std::vector<SweptBox>> boxes{{{Vec2(0, 0), Vec2(1, 1), 0.0, 1.0}},
                                                 {{Vec2(0.5, 0.5), Vec2(2, 2), 0.5, 2.0}},
                                                 {{Vec2(0, 0), Vec2(1, 1), 50.0, 60.0}},
                                                 {{Vec2(100, 100), Vec2(101, 101), 0.0, 60.0}}};
  const auto pairs = nearPairs(boxes, 4.0, 4.0);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0], std::make_pair(std::size_t{0}, std::size_t{1}));
}

TEST(CollisionCheck, ThirtyWaypointPairTakesMicroseconds) {
  // two 30-waypoint zigzags through the same corridor, several overlap windows
  std::vector<Vec2> pa, pb;
  for (int i = 0; i < 30; ++i) {
    pa.emplace_back(i, i % 2);
    pb.emplace_back(29 - i, (i + 1) % 2);
  }
  const RobotTrack a = makeTrack(0, pa, 1.0, 0.8), b = makeTrack(1, pb, 1.3, 0.8);
  ASSERT_FALSE(findPairCollisions(a, b, 0.1).empty());
  constexpr int kRuns = 20000;
  std::size_t sink = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < kRuns; ++i) sink += findPairCollisions(a, b, 0.1, 0.001 * (i % 7)).size();
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
      kRuns;
  std::printf("[ timing   ] 30-waypoint pair check: %.2f us (%zu findings)\n", us, sink);
  EXPECT_LT(us, 200.0);  // generous for sanitiser / debug builds; Release is a few us
}

}  // namespace
}  // namespace fleet
