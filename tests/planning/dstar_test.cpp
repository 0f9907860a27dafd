// The D* engine on a graph that is not a grid: a small directed graph given by arc lists,
// with both storage policies.

#include "fleet/planning/dstar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "fleet/planning/grid_graph.hpp"
#include "support/reference_dijkstra.hpp"

namespace fleet {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct ArcListGraph {
  using State = std::uint32_t;
  struct Arc {
    State from, to;
    double cost;
  };
  std::vector<Arc> arcs;
  std::size_t count = 0;

  template <class F>
  void forEachSuccessor(State x, F&& f) const {
    for (const Arc& a : arcs)
      if (a.from == x) f(a.to, a.cost);
  }
  template <class F>
  void forEachPredecessor(State x, F&& f) const {
    for (const Arc& a : arcs)
      if (a.to == x) f(a.from, a.cost);
  }
  void setCost(State from, State to, double c) {
    for (Arc& a : arcs)
      if (a.from == from && a.to == to) a.cost = c;
  }
};

// Bellman-Ford on the arc list: cost from every state to `goal`
std::vector<double> costsToGoal(const ArcListGraph& g, ArcListGraph::State goal) {
  std::vector<double> d(g.count, kInf);
  d[goal] = 0;
  for (std::size_t i = 0; i < g.count; ++i)
    for (const auto& a : g.arcs)
      if (d[a.to] + a.cost < d[a.from]) d[a.from] = d[a.to] + a.cost;
  return d;
}

ArcListGraph randomDirectedGraph(std::uint32_t seed, std::size_t n) {
  std::mt19937 rng(seed);
  ArcListGraph g;
  g.count = n;
  for (std::uint32_t a = 0; a < n; ++a)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t b = rng() % n;
      if (b != a) g.arcs.push_back({a, b, 1.0 + (rng() % 9)});
    }
  return g;
}

template <class Store>
void checkRandomDirectedGraphs() {
  for (std::uint32_t seed = 1; seed <= 30; ++seed) {
    ArcListGraph g = randomDirectedGraph(seed, 40);
    const std::uint32_t goal = 0;
    const std::uint32_t robot = 39;
    DStar<ArcListGraph, Store> dstar(g, g.count);
    dstar.reset(std::vector<std::uint32_t>{goal});
    dstar.computePath(robot);
    EXPECT_EQ(dstar.h(robot), costsToGoal(g, goal)[robot]) << "seed " << seed;
    // raise and lower arc costs, repair, compare with the truth again
    std::mt19937 rng(seed);
    for (int round = 0; round < 10; ++round) {
      auto& arc = g.arcs[rng() % g.arcs.size()];
      arc.cost = (round % 3 == 0) ? kInf : 1.0 + (rng() % 9);
      dstar.modifyCost(arc.to);
      const PlanStatus status = dstar.computePath(robot);
      const double truth = costsToGoal(g, goal)[robot];
      EXPECT_EQ(dstar.h(robot), truth) << "seed " << seed << " round " << round;
      EXPECT_EQ(status, std::isinf(truth) ? PlanStatus::NoPath : PlanStatus::Found);
      if (status != PlanStatus::Found) continue;
      // the backpointers form a path whose arc costs sum to h
      const auto path = dstar.extractPath(robot, g.count);
      ASSERT_FALSE(path.empty());
      double sum = 0;
      for (std::size_t i = 1; i < path.size(); ++i) {
        double c = kInf;
        g.forEachSuccessor(path[i - 1], [&](auto y, double cost) {
          if (y == path[i]) c = std::min(c, cost);
        });
        sum += c;
      }
      EXPECT_EQ(sum, truth);
    }
  }
}

TEST(DStar, DirectedGraphsWithDenseStore) {
  checkRandomDirectedGraphs<DenseStore<std::uint32_t>>();
}

TEST(DStar, DirectedGraphsWithHashStore) {
  checkRandomDirectedGraphs<HashStore<std::uint32_t>>();
}

TEST(DStar, DirectedGraphsWithPagedStore) {
  checkRandomDirectedGraphs<PagedStore<std::uint32_t, 2>>();  // 4 records a page: many pages
}

// An arc-list graph whose states sit at points of the plane, every arc costing at least the
// distance it spans: the straight distance is a consistent focussing heuristic.
struct PlanarGraph : ArcListGraph {
  std::vector<std::pair<double, double>> points;
  double focus(State robot, State x) const {
    return std::hypot(points[robot].first - points[x].first,
                      points[robot].second - points[x].second);
  }
};

PlanarGraph randomPlanarGraph(std::mt19937& rng, std::size_t n) {
  PlanarGraph g;
  g.count = n;
  for (std::size_t a = 0; a < n; ++a) g.points.emplace_back(rng() % 20, rng() % 20);
  for (std::uint32_t a = 0; a < n; ++a)
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t b = rng() % n;
      if (b != a) g.arcs.push_back({a, b, g.focus(a, b) * (1.0 + (rng() % 4) / 2.0)});
    }
  return g;
}

TEST(DStar, FocussedSearchAgreesWithBellmanFordThroughRepairsAndRobotMoves) {
  static_assert(FocussedGraph<PlanarGraph>);
  static_assert(!FocussedGraph<ArcListGraph>);
  int compared = 0;
  for (std::uint32_t seed = 1; seed <= 30; ++seed) {
    std::mt19937 rng(seed);
    PlanarGraph g = randomPlanarGraph(rng, 60);
    const std::uint32_t goal = 0;
    DStar<PlanarGraph, HashStore<std::uint32_t>> dstar(g, g.count);
    dstar.reset(std::vector<std::uint32_t>{goal});
    std::uint32_t robot = 59;
    dstar.computePath(robot);
    EXPECT_EQ(dstar.h(robot), costsToGoal(g, goal)[robot]) << "seed " << seed;
    for (int round = 0; round < 12; ++round) {
      auto& arc = g.arcs[rng() % g.arcs.size()];
      arc.cost = (round % 3 == 0) ? kInf : g.focus(arc.from, arc.to) * (1.0 + (rng() % 4));
      dstar.modifyCost(arc.to);
      if (round % 2 == 1) robot = 1 + static_cast<std::uint32_t>(rng() % (g.count - 1));
      const PlanStatus status = dstar.computePath(robot);
      const double truth = costsToGoal(g, goal)[robot];
      if (std::isinf(truth))
        EXPECT_TRUE(std::isinf(dstar.h(robot))) << "seed " << seed << " round " << round;
      else
        EXPECT_NEAR(dstar.h(robot), truth, 1e-9 * std::max(1.0, truth))
            << "seed " << seed << " round " << round;
      EXPECT_EQ(status, std::isinf(truth) ? PlanStatus::NoPath : PlanStatus::Found);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 360);
}

TEST(DStar, FocusExpandsFewerStatesThanThePlainSearch) {
  std::mt19937 rng(7);
  PlanarGraph g = randomPlanarGraph(rng, 400);
  const ArcListGraph& plain = g;  // the same arcs without focus()
  DStar<PlanarGraph, HashStore<std::uint32_t>> focussed(g, g.count);
  DStar<ArcListGraph, HashStore<std::uint32_t>> unfocussed(plain, g.count);
  focussed.reset(std::vector<std::uint32_t>{0});
  unfocussed.reset(std::vector<std::uint32_t>{0});
  // the state nearest the goal's point that is not the goal: a short query
  std::uint32_t robot = 1;
  for (std::uint32_t x = 1; x < g.count; ++x)
    if (g.focus(0, x) < g.focus(0, robot) && !std::isinf(costsToGoal(g, 0)[x])) robot = x;
  ASSERT_EQ(focussed.computePath(robot), PlanStatus::Found);
  ASSERT_EQ(unfocussed.computePath(robot), PlanStatus::Found);
  EXPECT_NEAR(focussed.h(robot), unfocussed.h(robot), 1e-9);
  EXPECT_LT(focussed.expansions(), unfocussed.expansions());
}

TEST(DStar, RaiseStatesPropagateAnIncreaseAlongTheChain) {
  // 0 <- 1 <- 2 <- 3 (robot), and a long way round 3 -> 0 of cost 10
  ArcListGraph g;
  g.count = 4;
  g.arcs = {{1, 0, 1}, {2, 1, 1}, {3, 2, 1}, {3, 0, 10}};
  DStar<ArcListGraph> dstar(g, g.count);
  dstar.reset(std::vector<std::uint32_t>{0});
  ASSERT_EQ(dstar.computePath(3), PlanStatus::Found);
  EXPECT_EQ(dstar.h(3), 3.0);
  EXPECT_EQ(dstar.back(3), 2u);
  g.setCost(2, 1, kInf);  // the chain breaks
  dstar.modifyCost(1);
  ASSERT_EQ(dstar.computePath(3), PlanStatus::Found);
  EXPECT_EQ(dstar.h(3), 10.0);
  EXPECT_EQ(dstar.back(3), 0u);
  EXPECT_EQ(dstar.h(2), kInf);
  g.setCost(2, 1, 1);  // and mends
  dstar.modifyCost(1);
  ASSERT_EQ(dstar.computePath(3), PlanStatus::Found);
  EXPECT_EQ(dstar.h(3), 3.0);
}

TEST(DStar, OpenIsOrderedByKeyThenStateId) {
  // two states with equal keys: the lower id is expanded first
  ArcListGraph g;
  g.count = 3;
  g.arcs = {{2, 0, 1}, {1, 0, 1}};
  DStar<ArcListGraph> dstar(g, g.count);
  dstar.reset(std::vector<std::uint32_t>{0});
  dstar.processState();  // the goal
  EXPECT_EQ(dstar.tag(1), DStarTag::Open);
  EXPECT_EQ(dstar.tag(2), DStarTag::Open);
  dstar.processState();
  EXPECT_EQ(dstar.tag(1), DStarTag::Closed);
  EXPECT_EQ(dstar.tag(2), DStarTag::Open);
  EXPECT_EQ(dstar.expansions(), 2u);
}

TEST(DStar, StopsWhenMinimumKeyReachesTheRobotsCost) {
  // a line 0 - 1 - ... - 9; planning from 2 must not expand the far end
  ArcListGraph g;
  g.count = 10;
  for (std::uint32_t i = 0; i + 1 < 10; ++i) {
    g.arcs.push_back({i, i + 1, 1});
    g.arcs.push_back({i + 1, i, 1});
  }
  DStar<ArcListGraph> dstar(g, g.count);
  dstar.reset(std::vector<std::uint32_t>{0});
  ASSERT_EQ(dstar.computePath(2), PlanStatus::Found);
  EXPECT_EQ(dstar.tag(9), DStarTag::New);
  EXPECT_LE(dstar.expansions(), 3u);
  EXPECT_EQ(dstar.computePath(2, 0), PlanStatus::Found);  // already optimal: nothing to do
}

TEST(DStar, ExpansionLimitIsReported) {
  const GridGraph grid(Grid<std::uint8_t>(50, 50, 0), {}, 1.0, GridWeights{});
  DStar<GridGraph> dstar(grid, grid.stateCount());
  dstar.reset(grid.goalStates({49, 49}));
  EXPECT_EQ(dstar.computePath(grid.stateOf({0, 0}), 100), PlanStatus::LimitReached);
  EXPECT_EQ(dstar.expansions(), 100u);
  EXPECT_EQ(dstar.computePath(grid.stateOf({0, 0})), PlanStatus::Found);
}

TEST(DStar, HashStoreTouchesOnlyWhatTheSearchReaches) {
  const GridGraph grid(Grid<std::uint8_t>(200, 200, 0), {}, 1.0, GridWeights{});
  DStar<GridGraph, HashStore<GridGraph::State>> sparse(grid, 0);
  DStar<GridGraph> dense(grid, grid.stateCount());
  sparse.reset(grid.goalStates({5, 5}));
  dense.reset(grid.goalStates({5, 5}));
  const auto robot = grid.stateOf({0, 0});
  ASSERT_EQ(sparse.computePath(robot), PlanStatus::Found);
  ASSERT_EQ(dense.computePath(robot), PlanStatus::Found);
  EXPECT_EQ(sparse.h(robot), dense.h(robot));
  EXPECT_EQ(sparse.extractPath(robot, 1000), dense.extractPath(robot, 1000));
  EXPECT_EQ(sparse.expansions(), dense.expansions());
  EXPECT_LT(sparse.store().touched(), 500u);
}

TEST(DStar, PagedStoreSearchesLikeTheDenseOneAndAllocatesOnlyWhatItReaches) {
  const GridGraph grid(Grid<std::uint8_t>(200, 200, 0), {}, 1.0, GridWeights{});
  DStar<GridGraph, PagedStore<GridGraph::State>> paged(grid, grid.stateCount());
  DStar<GridGraph> dense(grid, grid.stateCount());
  paged.reset(grid.goalStates({5, 5}));
  dense.reset(grid.goalStates({5, 5}));
  const auto robot = grid.stateOf({0, 0});
  ASSERT_EQ(paged.computePath(robot), PlanStatus::Found);
  ASSERT_EQ(dense.computePath(robot), PlanStatus::Found);
  EXPECT_EQ(paged.h(robot), dense.h(robot));
  EXPECT_EQ(paged.extractPath(robot, 1000), dense.extractPath(robot, 1000));
  EXPECT_EQ(paged.expansions(), dense.expansions());
  // a corner of a 200 x 200 grid: rows 0..~12 of 64-state pages, not the 630 of the grid
  EXPECT_LT(paged.store().pagesInUse(), 60u);
  EXPECT_GT(paged.store().pagesInUse(), 0u);
}

TEST(DStar, APagedStoreSnapshotKeepsItsValuesWhileTheStoreChanges) {
  // a 1 x 6 chain 0 <- 1 <- ... <- 5 (goal 0); snapshot, then cut the arc 2 -> 1 and repair
  ArcListGraph g;
  g.count = 6;
  for (std::uint32_t a = 1; a < 6; ++a) g.arcs.push_back({a, a - 1, 1.0});
  DStar<ArcListGraph, PagedStore<std::uint32_t, 1>> dstar(g, g.count);
  dstar.reset(std::vector<std::uint32_t>{0});
  ASSERT_EQ(dstar.computePath(5), PlanStatus::Found);
  const auto before = dstar.store().snapshot();
  for (std::uint32_t x = 0; x < 6; ++x) EXPECT_EQ(before.h(x), double(x));
  EXPECT_EQ(before.h(6), kInf);  // out of range
  g.arcs[1].cost = kInf;         // 2 -> 1
  dstar.modifyCost(1);
  EXPECT_EQ(dstar.computePath(5), PlanStatus::NoPath);
  EXPECT_EQ(dstar.h(2), kInf);
  for (std::uint32_t x = 0; x < 6; ++x) EXPECT_EQ(before.h(x), double(x)) << x;
  const auto after = dstar.store().snapshot();
  EXPECT_EQ(after.h(1), 1.0);
  EXPECT_EQ(after.h(5), kInf);
}

}  // namespace
}  // namespace fleet
