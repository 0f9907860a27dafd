// Issue 14: arrival means at the goal, no robot crosses an obstacle between steps, contacts
// are seen, and a dt too coarse for a robot's speed is rejected at load (physics sub-steps).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "fleet/sim/simulation.hpp"
#include "fleet/world/physics_substeps.hpp"
#include "fleet/world/world_loader.hpp"
#include "support/world_text.hpp"

namespace fleet {
namespace {

using testing::errorOf;

// How far (cells) the robot's square footprint reaches into blocked cells of `world` at `p`
// (0 when it touches none): the depth of the deepest overlap over the cells it covers.
double overlapWithObstacles(const WorldSpec& world, const Vec2& p, double size) {
  const double half = size / 2.0;
  double deepest = 0.0;
  for (int y = 0; y < world.height(); ++y)
    for (int x = 0; x < world.width(); ++x) {
      if (!world.blocked.at(x, y)) continue;
      const double ox = std::min(p.x() + half, x + 0.5) - std::max(p.x() - half, x - 0.5);
      const double oy = std::min(p.y() + half, y + 0.5) - std::max(p.y() - half, y - 0.5);
      if (ox > 0.0 && oy > 0.0) deepest = std::max(deepest, std::min(ox, oy));
    }
  return deepest;
}

// Runs `world` and checks every trace row keeps each robot out of the prior map's obstacles.
const RunSummary& runKeepingClear(Simulation& sim) {
  std::size_t checked = 0;
  while (!sim.finished()) {
    sim.step();
    for (; checked < sim.trace().size(); ++checked) {
      const TraceRow& row = sim.trace()[checked];
      const double size = sim.world().robots[static_cast<std::size_t>(row.robot)].size;
      EXPECT_LT(overlapWithObstacles(sim.world(), row.position, size), 0.02)
          << "t = " << row.time << " at (" << row.position.x() << ", " << row.position.y() << ")";
    }
  }
  return sim.summary();
}

TEST(Substeps, DefaultWorldsTakeOneSubstepPerStep) {
  const WorldSpec world = parseWorld(testing::kTwoRobots, "inline.yaml");
  EXPECT_EQ(physicsSubsteps(world), 1.0);
  EXPECT_EQ(Simulation(world, 1).substeps(), 1);
}

TEST(Substeps, CountFollowsSpeedDtAndSize) {
  RobotSpec r;
  r.speed = 4.0;
  r.size = 0.8;
  EXPECT_EQ(substepsNeeded(r, 1.0), 20.0);  // 4 cells per step, 0.2 per sub-step
  r.speed = 200.0;
  EXPECT_EQ(substepsNeeded(r, 1.0 / 60.0), 17.0);  // 3.33 cells per step
  r.speed = 1.0;
  r.size = 100.0;  // a large robot still moves at most half a cell per sub-step
  EXPECT_EQ(substepsNeeded(r, 1.0), 2.0);
}

// `sim: {dt: 1}`, `speed: 4` around a wall: it used to "arrive" at (4, 3.91), goal (4, 0).
TEST(Substeps, CoarseStepRoundAWallArrivesAtTheGoal) {
  const WorldSpec world = parseWorld(R"(
name: coarse
grid: {width: 9, height: 9}
obstacles:
  - {rect: [1, 2, 8, 2]}
robots:
  - {name: Ana, start: [4, 5], goal: [4, 0], speed: 4}
sim: {dt: 1, max_time: 60}
)",
                                     "coarse.yaml");
  Simulation sim(world, 1);
  EXPECT_EQ(sim.substeps(), 20);
  const RunSummary& s = runKeepingClear(sim);
  EXPECT_EQ(s.status, "ok");
  ASSERT_TRUE(s.robots[0].reachedGoal);
  const Vec2 end = sim.physics().position(0);
  EXPECT_LE((end - Vec2(4.0, 0.0)).norm(), kArrivalTolerance) << end.x() << ", " << end.y();
  EXPECT_EQ(s.robotObstacleContacts, 0);
  // the path round the wall's open end is 3.5 + 4 + 4 + 2 + ... cells at 4 cells/s
  ASSERT_TRUE(s.robots[0].arrivalTime.has_value());
  EXPECT_GT(*s.robots[0].arrivalTime, s.robots[0].pathLength / 4.0 - 1e-9);
}

// speed 1e6 used to pass straight through a wall with 0 contacts; at a dt that moves it a cell
// per step it is sub-stepped and goes round
TEST(Substeps, ExtremeSpeedGoesRoundTheWallNotThroughIt) {
  const WorldSpec world = parseWorld(R"(
name: rocket
grid: {width: 9, height: 9}
obstacles:
  - {rect: [0, 4, 7, 4]}
robots:
  - {name: Ana, start: [1, 7], goal: [1, 1], speed: 1000000}
sim: {dt: 0.000001, max_time: 0.001}
)",
                                     "rocket.yaml");
  Simulation sim(world, 1);
  EXPECT_EQ(sim.substeps(), 5);
  const RunSummary& s = runKeepingClear(sim);
  EXPECT_EQ(s.status, "ok");
  EXPECT_TRUE(s.robots[0].reachedGoal);
  EXPECT_LE((sim.physics().position(0) - Vec2(1.0, 1.0)).norm(), kArrivalTolerance);
  EXPECT_GT(s.robots[0].pathLength, 12.0);  // round the wall's end at x = 8, not 6 straight
}

TEST(Substeps, DtTooCoarseForTheSpeedIsALocatedError) {
  // speed 1e6 at the default dt: 16667 cells per step, 83334 sub-steps
  const std::string error = errorOf(R"(grid: {width: 9, height: 9}
robots:
  - {name: Ana, start: [1, 7], goal: [1, 1], speed: 1000000}
sim: {max_time: 10}
)");
  EXPECT_EQ(error.rfind("inline.yaml:4:6: sim.dt: sim.dt 0.0166667 is too coarse for robot "
                        "\"Ana\" (speed 1e+06, size 0.8)",
                        0),
            0u)
      << error;
  EXPECT_NE(error.find("83334 sub-steps (at most 1000)"), std::string::npos) << error;
  // fine in sub-steps per step, but 2 x 10^7 steps (within the robot-steps limit) x 7 sub-steps
  // in max_time
  const std::string total = errorOf(R"(grid: {width: 9, height: 9}
robots:
  - {name: Ana, start: [1, 7], goal: [1, 1], speed: 14}
sim: {dt: 0.1, max_time: 2000000}
)");
  EXPECT_NE(total.find("1.4e+08 in sim.max_time (at most 1e+08)"), std::string::npos) << total;
  EXPECT_EQ(errorOf(R"(grid: {width: 9, height: 9}
robots:
  - {name: Ana, start: [1, 7], goal: [1, 1], speed: 200}
)"),
            "no error");
}

// `speed: 200` at the default dt beside a wall used to wedge it until max_time
TEST(Substeps, VeryFastRobotBesideAWallArrives) {
  const WorldSpec world = parseWorld(R"(
name: fast
grid: {width: 12, height: 5}
obstacles:
  - {rect: [0, 2, 9, 2]}
robots:
  - {name: Ana, start: [0, 1], goal: [0, 3], speed: 200}
sim: {max_time: 30}
)",
                                     "fast.yaml");
  Simulation sim(world, 1);
  EXPECT_EQ(sim.substeps(), 17);
  const RunSummary& s = runKeepingClear(sim);
  EXPECT_EQ(s.status, "ok");
  EXPECT_TRUE(s.robots[0].reachedGoal);
  EXPECT_LT(s.time, 1.0);
  EXPECT_LE((sim.physics().position(0) - Vec2(0.0, 3.0)).norm(), kArrivalTolerance);
}

// the warehouse at sim.dt 0.25 used to give 9 robot-robot contacts (the discrete step let
// robots overlap though the schedule is exact)
TEST(Substeps, WarehouseAtACoarseDtHasNoRobotContacts) {
  WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/warehouse.yaml");
  world.sim.dt = 0.25;
  ASSERT_FALSE(substepProblem(world).has_value());
  Simulation sim(world, 1);
  EXPECT_EQ(sim.substeps(), 2);
  sim.setRecordTrace(false);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.robotRobotContacts, 0);
  EXPECT_EQ(s.status, "ok");
}

}  // namespace
}  // namespace fleet
