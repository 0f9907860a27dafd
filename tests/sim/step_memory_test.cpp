// Issue 14: a run of very many steps must not grow the simulation's memory per step; what it
// keeps (schedule waypoints, halts, contacts) grows per change of motion only.

#include <gtest/gtest.h>

#include "fleet/sim/schedule_recorder.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

// A robot commanded on but held where it is (wedged against something) for 100000 steps
// keeps a few waypoints, not one per step, and the schedule still says it stood there.
TEST(StepMemory, AWedgedRobotsScheduleDoesNotGrowPerStep) {
  ScheduleRecorder recorder;
  const double dt = 1.0 / 60.0;
  recorder.record(0.0, 0, {0.0, 0.0}, {1.0, 0.0});
  recorder.record(dt, 0, {dt, 0.0}, {1.0, 0.0});
  for (int k = 2; k < 100000; ++k) recorder.record(k * dt, 0, {dt, 0.0}, {1.0, 0.0});
  const std::vector<TimedPath> paths = recorder.paths(100000 * dt, {{dt, 0.0}}, {0.8});
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_LE(paths[0].points.size(), 5u);
  EXPECT_EQ(paths[0].points.front().position, Vec2(0.0, 0.0));
  EXPECT_EQ(paths[0].points.back().position, Vec2(dt, 0.0));
  EXPECT_NEAR(paths[0].points.back().time, 100000 * dt, 1e-9);
  for (const TimedPoint& p : paths[0].points) EXPECT_LE(p.position.x(), dt);
}

// A long straight run of 11800 steps without a trace: neither the schedule, the halts nor
// the contacts grow with the number of steps.
TEST(StepMemory, ALongRunKeepsNothingPerStep) {
  const WorldSpec world = parseWorld(R"(
name: idle
grid: {width: 60, height: 3}
robots:
  - {name: Ana, start: [0, 1], goal: [59, 1]}
  - {name: Ben, start: [2, 2], goal: [2, 2]}
sim: {dt: 0.005, max_time: 100}
)",
                                     "idle.yaml");
  Simulation sim(world, 1);
  sim.setRecordTrace(false);
  sim.run();
  EXPECT_EQ(sim.summary().status, "ok");
  EXPECT_EQ(sim.steps(), 11800u);
  EXPECT_TRUE(sim.summary().robots[0].halts.empty());
  EXPECT_TRUE(sim.trace().empty());
  for (const TimedPath& p : sim.schedule()) EXPECT_LE(p.points.size(), 4u) << p.robot;
  EXPECT_TRUE(sim.physics().contacts().empty());
}

}  // namespace
}  // namespace fleet
