// The complete grid fallback (LaCAM + PIBT on synchronised cell steps): every plan is checked
// by an independent sampler written here, and found / not found is compared with a
// brute-force search over joint configurations on small grids.

#include "fleet/coordination/grid_fallback.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "fleet/world/movingai.hpp"

namespace fleet {
namespace {

constexpr double kMargin = 0.1;

// rows as drawn, top first: '#' blocked, anything else free
Grid<std::uint8_t> gridFromRows(const std::vector<std::string>& rows) {
  const int h = static_cast<int>(rows.size());
  const int w = static_cast<int>(rows.front().size());
  Grid<std::uint8_t> g(w, h, 0);
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) g.at(x, h - 1 - r) = rows[r][x] == '#' ? 1 : 0;
  return g;
}

FallbackRobot robotAt(int id, Cell start, Cell goal, double speed = 1.0, double size = 0.8) {
  FallbackRobot r;
  r.robot = id;
  r.position = centreOf(start);
  r.start = start;
  r.goal = goal;
  r.speed = speed;
  r.size = size;
  return r;
}

bool isFree(const Grid<std::uint8_t>& g, int x, int y) {
  return g.contains(x, y) && g.at(x, y) == 0;
}

// Independent check of a plan: every robot's position sampled at 1/50 of a step; no two
// footprints (squares of side size, margin between them) overlap strictly, no footprint
// overlaps a blocked cell, each robot moves at its speed or halts, starts where it stands and
// ends on its goal.
::testing::AssertionResult sampledValid(const Grid<std::uint8_t>& blocked,
                                        const std::vector<FallbackRobot>& robots, double margin,
                                        double startTime, const FallbackPlan& plan) {
  if (!plan.found) return ::testing::AssertionFailure() << "not found: " << plan.reason;
  const std::size_t n = robots.size();
  if (plan.paths.size() != n) return ::testing::AssertionFailure() << "path count";
  double end = startTime;
  for (std::size_t i = 0; i < n; ++i) {
    const TimedPath& p = plan.paths[i];
    const FallbackRobot& r = robots[i];
    if (p.points.empty() || p.robot != r.robot)
      return ::testing::AssertionFailure() << "robot " << r.robot << ": no path";
    if (p.points.front().time != startTime || (p.points.front().position - r.position).norm() > 0)
      return ::testing::AssertionFailure() << "robot " << r.robot << ": wrong start";
    if ((p.points.back().position - centreOf(r.goal)).norm() > 1e-9)
      return ::testing::AssertionFailure() << "robot " << r.robot << ": does not end on its goal";
    for (std::size_t k = 1; k < p.points.size(); ++k) {
      const double dt = p.points[k].time - p.points[k - 1].time;
      const double len = (p.points[k].position - p.points[k - 1].position).norm();
      if (dt < 0 || (len > 1e-9 && (dt <= 0 || std::abs(len / dt - r.speed) > 1e-6 * r.speed)))
        return ::testing::AssertionFailure()
               << "robot " << r.robot << ": segment " << k << " not at its speed or halted";
    }
    // compressed: no two pieces in a row with one velocity, no trailing halt
    for (std::size_t k = 2; k < p.points.size(); ++k) {
      const Vec2 v0 = (p.points[k - 1].position - p.points[k - 2].position) /
                      (p.points[k - 1].time - p.points[k - 2].time);
      const Vec2 v1 = (p.points[k].position - p.points[k - 1].position) /
                      (p.points[k].time - p.points[k - 1].time);
      if ((v0 - v1).norm() < 1e-9)
        return ::testing::AssertionFailure()
               << "robot " << r.robot << ": waypoint " << k - 1 << " splits one motion in two";
    }
    if (p.points.size() >= 2 && p.points.back().position == p.points[p.points.size() - 2].position)
      return ::testing::AssertionFailure() << "robot " << r.robot << ": ends with a halt";
    end = std::max(end, p.endTime());
  }
  const double dt = (plan.stepSeconds > 0 ? plan.stepSeconds : 1.0) / 50.0;
  const int samples = static_cast<int>(std::ceil((end - startTime) / dt)) + 2;
  std::vector<Vec2> prev(n), pos(n);
  std::vector<std::size_t> byX(n);
  for (int k = 0; k <= samples; ++k) {
    const double t = startTime + k * dt;
    for (std::size_t i = 0; i < n; ++i) {
      const FallbackRobot& r = robots[i];
      pos[i] = plan.paths[i].at(t);
      if (k > 0 && (pos[i] - prev[i]).norm() > r.speed * dt * (1 + 1e-6) + 1e-9)
        return ::testing::AssertionFailure() << "robot " << r.robot << " too fast at t=" << t;
      const double reach = 0.5 * (r.size + 1.0);
      const int cx = static_cast<int>(std::lround(pos[i].x()));
      const int cy = static_cast<int>(std::lround(pos[i].y()));
      for (int x = cx - 1; x <= cx + 1; ++x)
        for (int y = cy - 1; y <= cy + 1; ++y)
          if (!isFree(blocked, x, y) && std::abs(pos[i].x() - x) < reach &&
              std::abs(pos[i].y() - y) < reach)
            return ::testing::AssertionFailure() << "robot " << r.robot << " touches blocked cell ("
                                                 << x << ", " << y << ") at t=" << t;
    }
    for (std::size_t i = 0; i < n; ++i) byX[i] = i;
    std::sort(byX.begin(), byX.end(),
              [&](std::size_t a, std::size_t b) { return pos[a].x() < pos[b].x(); });
    for (std::size_t u = 0; u < n; ++u)
      for (std::size_t w = u + 1; w < n && pos[byX[w]].x() - pos[byX[u]].x() < 1.0; ++w) {
        const std::size_t a = byX[u], b = byX[w];
        const double h = 0.5 * (robots[a].size + robots[b].size) + margin;
        if (std::abs(pos[a].x() - pos[b].x()) < h && std::abs(pos[a].y() - pos[b].y()) < h)
          return ::testing::AssertionFailure() << "robots " << robots[a].robot << " and "
                                               << robots[b].robot << " overlap at t=" << t;
      }
    prev = pos;
  }
  return ::testing::AssertionSuccess();
}

// Brute force over joint configurations in the same step model: each robot stays or moves
// to a free 4-neighbour; no shared target cell; a robot entering a cell another leaves must
// move in that one's direction (no swap, no following at an angle), and the follower must not
// close the gap below h (the gap is min(1, leader speed / follower speed)).
bool bruteForceSolvable(const Grid<std::uint8_t>& g, const std::vector<FallbackRobot>& robots,
                        double margin) {
  const int w = g.width();
  const int cells = w * g.height();
  const int n = static_cast<int>(robots.size());
  const int dx[5] = {1, 0, -1, 0, 0};
  const int dy[5] = {0, 1, 0, -1, 0};
  long total = 1;
  for (int i = 0; i < n; ++i) total *= cells;
  const auto encode = [&](const std::vector<int>& q) {
    long code = 0;
    for (int i = n - 1; i >= 0; --i) code = code * cells + q[i];
    return code;
  };
  std::vector<int> start(n), goal(n);
  for (int i = 0; i < n; ++i) {
    start[i] = robots[i].start.y * w + robots[i].start.x;
    goal[i] = robots[i].goal.y * w + robots[i].goal.x;
  }
  std::vector<char> seen(total, 0);
  std::deque<std::vector<int>> queue{start};
  seen[encode(start)] = 1;
  int combos = 1;
  for (int i = 0; i < n; ++i) combos *= 5;
  std::vector<int> dir(n), to(n);
  while (!queue.empty()) {
    const std::vector<int> q = queue.front();
    queue.pop_front();
    if (q == goal) return true;
    for (int m = 0; m < combos; ++m) {
      bool ok = true;
      for (int i = 0, mm = m; i < n && ok; ++i, mm /= 5) {
        dir[i] = mm % 5;
        const int x = q[i] % w + dx[dir[i]];
        const int y = q[i] / w + dy[dir[i]];
        ok = isFree(g, x, y);
        to[i] = y * w + x;
      }
      for (int i = 0; i < n && ok; ++i)
        for (int j = 0; j < n && ok; ++j) {
          if (i == j) continue;
          if (to[i] == to[j]) ok = false;
          if (dir[i] != 4 && to[i] == q[j]) {
            const double h = 0.5 * (robots[i].size + robots[j].size) + margin;
            const double gap = std::min(1.0, robots[j].speed / robots[i].speed);
            if (dir[j] != dir[i] || gap < h) ok = false;
          }
        }
      if (!ok) continue;
      const long code = encode(to);
      if (!seen[code]) {
        seen[code] = 1;
        queue.push_back(to);
      }
    }
  }
  return false;
}

// free cells of the largest 4-connected component
std::vector<Cell> largestComponent(const Grid<std::uint8_t>& g) {
  std::vector<int> label(g.size(), -1);
  std::vector<Cell> best;
  for (std::size_t s = 0; s < g.size(); ++s) {
    if (g[s] != 0 || label[s] >= 0) continue;
    std::vector<Cell> comp;
    std::deque<Cell> queue{g.cellAt(s)};
    label[s] = 1;
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      comp.push_back(c);
      const Cell next[4] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
      for (const Cell d : next)
        if (isFree(g, d.x, d.y) && label[g.index(d)] < 0) {
          label[g.index(d)] = 1;
          queue.push_back(d);
        }
    }
    if (comp.size() > best.size()) best = comp;
  }
  std::sort(best.begin(), best.end());
  return best;
}

struct Instance {
  Grid<std::uint8_t> grid;
  std::vector<FallbackRobot> robots;
};

// `count` robots with distinct random starts and goals in the largest component of a random
// width x height grid with the given obstacle density
Instance randomInstance(int width, int height, double density, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution wall(density);
  Instance inst{Grid<std::uint8_t>(width, height, 0), {}};
  for (std::size_t i = 0; i < inst.grid.size(); ++i) inst.grid[i] = wall(rng) ? 1 : 0;
  std::vector<Cell> cells = largestComponent(inst.grid);
  std::vector<Cell> starts = cells, goals = cells;
  std::shuffle(starts.begin(), starts.end(), rng);
  std::shuffle(goals.begin(), goals.end(), rng);
  for (int i = 0; i < count; ++i) inst.robots.push_back(robotAt(i, starts[i], goals[i]));
  return inst;
}

// the first `count` usable rows of a MovingAI scenario (rows reusing a start or goal skipped)
Instance movingAiInstance(const std::string& map, const std::string& scen, int count) {
  const std::string dir = std::string(FLEET_TEST_DATA_DIR) + "/movingai/";
  Instance inst{loadMovingAiMap(dir + map).blocked, {}};
  const int h = inst.grid.height();
  std::vector<char> usedStart(inst.grid.size(), 0), usedGoal(inst.grid.size(), 0);
  for (const MovingAiQuery& q : loadMovingAiScenarios(dir + scen)) {
    if (static_cast<int>(inst.robots.size()) == count) break;
    const Cell s = fromMovingAi(q.startX, q.startY, h);
    const Cell g = fromMovingAi(q.goalX, q.goalY, h);
    if (usedStart[inst.grid.index(s)] || usedGoal[inst.grid.index(g)]) continue;
    usedStart[inst.grid.index(s)] = usedGoal[inst.grid.index(g)] = 1;
    inst.robots.push_back(robotAt(static_cast<int>(inst.robots.size()), s, g));
  }
  return inst;
}

TEST(GridFallback, FourRobotsSwapDiagonalCornersOfAnEmptyFloor) {
  const Grid<std::uint8_t> g(20, 20, 0);
  const std::vector<FallbackRobot> robots = {
      robotAt(0, {0, 0}, {19, 19}), robotAt(1, {19, 19}, {0, 0}), robotAt(2, {0, 19}, {19, 0}),
      robotAt(3, {19, 0}, {0, 19})};
  const FallbackPlan plan = planGridFallback(g, robots, kMargin, 5.0);
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_TRUE(sampledValid(g, robots, kMargin, 5.0, plan));
  EXPECT_DOUBLE_EQ(plan.stepSeconds, 1.0);
  EXPECT_GE(plan.steps, 38);  // Manhattan distance
  EXPECT_LE(plan.steps, 60);
}

TEST(GridFallback, CorridorWithAPocketIsSolvedWithoutItIsNot) {
  const std::vector<std::string> pocket = {"####.####", ".........", "#########"};
  const std::vector<std::string> plain = {"#########", ".........", "#########"};
  const std::vector<FallbackRobot> robots = {robotAt(7, {0, 1}, {8, 1}),
                                             robotAt(9, {8, 1}, {0, 1})};
  const Grid<std::uint8_t> g = gridFromRows(pocket);
  const FallbackPlan plan = planGridFallback(g, robots, kMargin, 0.0);
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_TRUE(sampledValid(g, robots, kMargin, 0.0, plan));
  EXPECT_EQ(plan.paths[0].robot, 7);
  EXPECT_EQ(plan.paths[1].robot, 9);

  const FallbackPlan none = planGridFallback(gridFromRows(plain), robots, kMargin, 0.0);
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.reason.rfind("no solution", 0), 0u) << none.reason;
  EXPECT_TRUE(none.paths.empty());
}

TEST(GridFallback, FourRobotsHeadOnThroughThePlusCentre) {
  const std::vector<std::string> plus = {"###.###", "###.###", "###.###", ".......",
                                         "###.###", "###.###", "###.###"};
  const Grid<std::uint8_t> g = gridFromRows(plus);
  const std::vector<FallbackRobot> robots = {robotAt(0, {0, 3}, {6, 3}), robotAt(1, {6, 3}, {0, 3}),
                                             robotAt(2, {3, 0}, {3, 6}),
                                             robotAt(3, {3, 6}, {3, 0})};
  const FallbackPlan plan = planGridFallback(g, robots, kMargin, 0.0);
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_TRUE(sampledValid(g, robots, kMargin, 0.0, plan));
}

TEST(GridFallback, FiftyRobotsOnARandomFloor) {
  const Instance inst = randomInstance(40, 40, 0.1, 50, 12345u);
  const FallbackPlan plan = planGridFallback(inst.grid, inst.robots, kMargin, 0.0);
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_TRUE(sampledValid(inst.grid, inst.robots, kMargin, 0.0, plan));
}

TEST(GridFallback, MixedSpeedsInACrowd) {
  Instance inst = randomInstance(12, 12, 0.1, 40, 777u);
  const double speeds[3] = {1.0, 0.5, 2.0};
  for (std::size_t i = 0; i < inst.robots.size(); ++i) inst.robots[i].speed = speeds[i % 3];
  const FallbackPlan plan = planGridFallback(inst.grid, inst.robots, kMargin, 1.5);
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_DOUBLE_EQ(plan.stepSeconds, 2.0);
  EXPECT_TRUE(sampledValid(inst.grid, inst.robots, kMargin, 1.5, plan));
}

TEST(GridFallback, AFastRobotDoesNotRunIntoASlowOneAhead) {
  const Grid<std::uint8_t> g = gridFromRows({"##########", "..........", "##########"});
  const std::vector<FallbackRobot> robots = {robotAt(0, {1, 1}, {9, 1}, 0.5),
                                             robotAt(1, {0, 1}, {8, 1}, 2.0)};
  const FallbackPlan plan = planGridFallback(g, robots, kMargin, 0.0);
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_TRUE(sampledValid(g, robots, kMargin, 0.0, plan));
  // the slow one ahead may lead the fast one only with a free cell between them
  const FallbackPlan swapped = planGridFallback(
      g, {robotAt(0, {1, 1}, {9, 1}, 2.0), robotAt(1, {0, 1}, {8, 1}, 0.5)}, kMargin, 0.0);
  ASSERT_TRUE(swapped.found) << swapped.reason;
  EXPECT_EQ(swapped.steps, 8);  // the fast leader: both can go at once
}

TEST(GridFallback, FourRobotsCannotRotateOnAFullSquare) {
  // a rotation is following at an angle all round: the corners would touch
  const Grid<std::uint8_t> g(2, 2, 0);
  const std::vector<FallbackRobot> robots = {robotAt(0, {0, 0}, {1, 0}), robotAt(1, {1, 0}, {1, 1}),
                                             robotAt(2, {1, 1}, {0, 1}),
                                             robotAt(3, {0, 1}, {0, 0})};
  const FallbackPlan plan = planGridFallback(g, robots, kMargin, 0.0);
  EXPECT_FALSE(plan.found);
  EXPECT_EQ(plan.reason.rfind("no solution", 0), 0u) << plan.reason;
  // with one robot fewer the hole goes round
  const std::vector<FallbackRobot> three(robots.begin(), robots.begin() + 3);
  const FallbackPlan solved = planGridFallback(g, three, kMargin, 0.0);
  ASSERT_TRUE(solved.found) << solved.reason;
  EXPECT_TRUE(sampledValid(g, three, kMargin, 0.0, solved));
}

TEST(GridFallback, MovingAiRandom32With100And200Agents) {
  for (const int count : {100, 200}) {
    const Instance inst =
        movingAiInstance("random-32-32-10.map", "random-32-32-10-random-1.scen", count);
    ASSERT_EQ(static_cast<int>(inst.robots.size()), count);
    const auto t0 = std::chrono::steady_clock::now();
    const FallbackPlan plan = planGridFallback(inst.grid, inst.robots, kMargin, 0.0);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("random-32-32-10, %d agents: found %d, %llu nodes, %d steps, %.1f ms\n", count,
                plan.found ? 1 : 0, static_cast<unsigned long long>(plan.nodes), plan.steps, ms);
    ASSERT_TRUE(plan.found) << plan.reason;
    EXPECT_TRUE(sampledValid(inst.grid, inst.robots, kMargin, 0.0, plan));
  }
}

TEST(GridFallback, AgreesWithBruteForceOnSmallGrids) {
  std::mt19937 rng(2024u);
  int solvable = 0, unsolvable = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int w = 3 + static_cast<int>(rng() % 2);
    const int h = 3 + static_cast<int>(rng() % 2);
    const int n = 2 + static_cast<int>(rng() % 2);
    Grid<std::uint8_t> g(w, h, 0);
    std::bernoulli_distribution wall(0.2);
    std::vector<Cell> freeCells;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        g.at(x, y) = wall(rng) ? 1 : 0;
        if (g.at(x, y) == 0) freeCells.push_back({x, y});
      }
    if (static_cast<int>(freeCells.size()) < n) continue;
    std::vector<Cell> starts = freeCells, goals = freeCells;
    std::shuffle(starts.begin(), starts.end(), rng);
    std::shuffle(goals.begin(), goals.end(), rng);
    const bool mixed = trial % 2 == 1;
    std::vector<FallbackRobot> robots;
    for (int i = 0; i < n; ++i)
      robots.push_back(robotAt(i, starts[i], goals[i], mixed && rng() % 2 ? 0.5 : 1.0));
    const bool expected = bruteForceSolvable(g, robots, kMargin);
    const FallbackPlan plan = planGridFallback(g, robots, kMargin, 0.0);
    ASSERT_EQ(plan.found, expected) << "trial " << trial << ": " << plan.reason;
    if (expected) {
      ++solvable;
      ASSERT_TRUE(sampledValid(g, robots, kMargin, 0.0, plan)) << "trial " << trial;
    } else {
      ++unsolvable;
      EXPECT_EQ(plan.reason.rfind("no solution", 0), 0u) << plan.reason;
    }
  }
  std::printf("brute-force comparison: %d solvable, %d unsolvable\n", solvable, unsolvable);
  EXPECT_GT(solvable, 50);
  EXPECT_GT(unsolvable, 50);
}

TEST(GridFallback, RobotsCaughtMidMoveFinishItFirst) {
  const Grid<std::uint8_t> g(10, 7, 0);
  std::vector<FallbackRobot> robots = {robotAt(0, {3, 3}, {8, 3}), robotAt(1, {5, 3}, {0, 3}),
                                       robotAt(2, {5, 1}, {2, 5}, 0.5)};
  robots[0].position = {2.5, 3.0};  // moving east from (2, 3)
  robots[2].position = {4.7, 1.3};  // moving diagonally from (4, 2)
  const FallbackPlan plan = planGridFallback(g, robots, kMargin, 10.0);
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_TRUE(sampledValid(g, robots, kMargin, 10.0, plan));
  EXPECT_NEAR(plan.preStepSeconds, std::hypot(0.3, 0.3) / 0.5, 1e-12);
  EXPECT_EQ(plan.paths[0].points.front().position, Vec2(2.5, 3.0));
  EXPECT_EQ(plan.paths[0].points.front().time, 10.0);
  EXPECT_EQ(plan.paths[2].at(10.0 + plan.preStepSeconds), Vec2(5.0, 1.0));
}

TEST(GridFallback, SameInputsSamePlan) {
  const Instance inst = randomInstance(40, 40, 0.1, 50, 99u);
  const FallbackPlan a = planGridFallback(inst.grid, inst.robots, kMargin, 0.0);
  const FallbackPlan b = planGridFallback(inst.grid, inst.robots, kMargin, 0.0);
  ASSERT_TRUE(a.found) << a.reason;
  ASSERT_EQ(a.paths.size(), b.paths.size());
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.steps, b.steps);
  for (std::size_t i = 0; i < a.paths.size(); ++i) {
    ASSERT_EQ(a.paths[i].points.size(), b.paths[i].points.size());
    for (std::size_t k = 0; k < a.paths[i].points.size(); ++k) {
      EXPECT_EQ(a.paths[i].points[k].time, b.paths[i].points[k].time);
      EXPECT_EQ(a.paths[i].points[k].position, b.paths[i].points[k].position);
    }
  }
}

TEST(GridFallback, StartsAreSettledToCellsTheStepModelCanBeginFrom) {
  // a: heading for (6, 8) but still 1.09 short of its centre (it took its next waypoint just
  // before the centre of (7, 8)): starts from (7, 8), where it stands
  FallbackRobot a = robotAt(0, {6, 8}, {0, 8});
  a.position = {7.09, 8.0};
  // b and c face to face: c heads for (3, 2), where b stands; b heads for (4, 2), where c
  // stands: each starts from its own cell
  FallbackRobot b = robotAt(1, {4, 2}, {9, 2});
  b.position = {3.2, 2.0};
  FallbackRobot c = robotAt(2, {3, 2}, {0, 2});
  c.position = {4.1, 2.0};
  // d: mid-move into a free cell: keeps it
  FallbackRobot d = robotAt(3, {5, 5}, {9, 9});
  d.position = {4.6, 5.0};
  std::vector<FallbackRobot> robots = {a, b, c, d};
  settleFallbackStarts(robots);
  EXPECT_EQ(robots[0].start, (Cell{7, 8}));
  EXPECT_EQ(robots[1].start, (Cell{3, 2}));
  EXPECT_EQ(robots[2].start, (Cell{4, 2}));
  EXPECT_EQ(robots[3].start, (Cell{5, 5}));
  // a settled robot plans: the unsettled one was refused as "not within a cell of its start"
  const Grid<std::uint8_t> g(10, 10, 0);
  EXPECT_EQ(planGridFallback(g, {a}, kMargin, 0.0).reason,
            "invalid input: {0} is not within a cell of its start");
  EXPECT_TRUE(planGridFallback(g, {robots[0]}, kMargin, 0.0).found);
}

TEST(GridFallback, RobotsTooLargeAreRefused) {
  const Grid<std::uint8_t> g(6, 6, 0);
  const std::vector<FallbackRobot> robots = {robotAt(0, {0, 0}, {5, 5}, 1.0, 0.95),
                                             robotAt(1, {5, 5}, {0, 0}, 1.0, 0.95)};
  const FallbackPlan plan = planGridFallback(g, robots, kMargin, 0.0);
  EXPECT_FALSE(plan.found);
  EXPECT_EQ(plan.reason, "robots too large for the fallback (h >= 1 cell)");
}

TEST(GridFallback, ReportsBadInputsAndLimits) {
  const Grid<std::uint8_t> g = gridFromRows({"....#...", "....#...", "....#..."});
  const auto reason = [&g](const std::vector<FallbackRobot>& robots,
                           const FallbackLimits& limits = {}) {
    const FallbackPlan plan = planGridFallback(g, robots, kMargin, 0.0, limits);
    EXPECT_FALSE(plan.found);
    return plan.reason;
  };
  // robots are named by placeholders {k} for reasonRobots[k] (their names in the outputs)
  const FallbackPlan unreachable = planGridFallback(g, {robotAt(4, {0, 0}, {7, 0})}, kMargin, 0.0);
  EXPECT_EQ(unreachable.reason.rfind("no solution: {0} cannot reach", 0), 0u) << unreachable.reason;
  EXPECT_EQ(unreachable.reasonRobots, std::vector<int>{4});
  const FallbackPlan shared =
      planGridFallback(g, {robotAt(7, {0, 0}, {1, 0}), robotAt(3, {2, 0}, {1, 0})}, kMargin, 0.0);
  EXPECT_EQ(shared.reason.rfind("no solution: robots {0} and {1} share the goal", 0), 0u)
      << shared.reason;
  EXPECT_EQ(shared.reasonRobots, (std::vector<int>{7, 3}));
  EXPECT_EQ(
      reason({robotAt(0, {0, 0}, {1, 0}), robotAt(1, {0, 0}, {2, 0})}).rfind("invalid input", 0),
      0u);
  EXPECT_EQ(reason({robotAt(0, {4, 0}, {1, 0})}).rfind("invalid input", 0), 0u);
  // caught mid-move into a robot standing there
  FallbackRobot moving = robotAt(0, {1, 1}, {0, 1});
  moving.position = {1.6, 1.0};  // backing out of (2, 1), where robot 1 stands
  EXPECT_EQ(reason({moving, robotAt(1, {2, 1}, {3, 1})}).rfind("invalid start", 0), 0u);
  FallbackLimits tight;
  tight.maxNodes = 3;
  const Instance inst = randomInstance(12, 12, 0.1, 40, 777u);
  const FallbackPlan limited = planGridFallback(inst.grid, inst.robots, kMargin, 0.0, tight);
  EXPECT_FALSE(limited.found);
  EXPECT_EQ(limited.reason, "node limit 3 reached");
  EXPECT_TRUE(planGridFallback(g, {}, kMargin, 0.0).found);
}

TEST(GridFallback, TheCheckCatchesBrokenPlans) {
  const Grid<std::uint8_t> g(20, 20, 0);
  const std::vector<FallbackRobot> robots = {
      robotAt(0, {0, 0}, {19, 19}), robotAt(1, {19, 19}, {0, 0}), robotAt(2, {0, 19}, {19, 0}),
      robotAt(3, {19, 0}, {0, 19})};
  const FallbackPlan plan = planGridFallback(g, robots, kMargin, 0.0);
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_EQ(validateFallbackPlan(g, robots, kMargin, 0.0, plan), "");
  // two robots running the same route in opposite directions at once meet head-on
  FallbackPlan clash = plan;
  clash.paths[1].points = plan.paths[0].points;
  std::reverse(clash.paths[1].points.begin(), clash.paths[1].points.end());
  const double end = clash.paths[1].points.front().time;
  for (TimedPoint& p : clash.paths[1].points) p.time = end - p.time;
  EXPECT_NE(validateFallbackPlan(g, robots, kMargin, 0.0, clash), "");
  // twice as fast as the robot can go
  FallbackPlan fast = plan;
  for (TimedPoint& p : fast.paths[2].points) p.time *= 0.5;
  EXPECT_NE(validateFallbackPlan(g, robots, kMargin, 0.0, fast), "");
  // through a wall
  Grid<std::uint8_t> walled = g;
  for (int y = 0; y < 20; ++y) walled.at(10, y) = 1;
  EXPECT_NE(validateFallbackPlan(walled, robots, kMargin, 0.0, plan), "");
}

}  // namespace
}  // namespace fleet
