#include "fleet/sim/schedule_recorder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fleet/coordination/schedule_check.hpp"
#include "fleet/sim/run_outputs.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

// (x, y, t) of each waypoint
std::vector<std::array<double, 3>> triples(const TimedPath& p) {
  std::vector<std::array<double, 3>> out;
  for (const TimedPoint& q : p.points) out.push_back({q.position.x(), q.position.y(), q.time});
  return out;
}

TEST(ScheduleRecorder, StraightRunWithOneHaltKeepsOnlyTheCorners) {
  // east at 1 cell/s for 3 s, halt 1 s, east again for 2 s; steps of 0.25 s (exact in binary)
  ScheduleRecorder recorder;
  Vec2 p(0, 0);
  const double dt = 0.25;
  for (int k = 0; k < 24; ++k) {
    const double t = k * dt;
    const Vec2 v = (t >= 3.0 && t < 4.0) ? Vec2(0, 0) : Vec2(1, 0);
    // a command off by far less than the tolerance is the same command
    recorder.record(t, 0, p, v + Vec2(0, (k % 2) * 1e-13));
    p += v * dt;
  }
  const auto paths = recorder.paths(6.0, {p}, {0.8});
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].robot, 0);
  EXPECT_EQ(paths[0].size, 0.8);
  const std::vector<std::array<double, 3>> expected{{0, 0, 0}, {3, 0, 3}, {3, 0, 4}, {5, 0, 6}};
  EXPECT_EQ(triples(paths[0]), expected);
  EXPECT_DOUBLE_EQ(paths[0].haltedSeconds(), 1.0);
}

TEST(ScheduleRecorder, APushTheCommandDidNotAskForBecomesASegmentOfItsOwn) {
  // commanded east all the time, but between t = 2 and 2.5 the physics moved it north too
  ScheduleRecorder recorder;
  const double dt = 0.5;
  Vec2 p(0, 0);
  for (int k = 0; k < 8; ++k) {
    recorder.record(k * dt, 3, p, Vec2(1, 0));
    p += Vec2(dt, k == 4 ? 0.2 : 0.0);
  }
  const auto paths = recorder.paths(4.0, {{}, {}, {}, p});
  ASSERT_EQ(paths.size(), 1u);  // only robot 3 was recorded
  EXPECT_EQ(paths[0].robot, 3);
  const std::vector<std::array<double, 3>> expected{
      {0, 0, 0}, {2, 0, 2}, {2.5, 0.2, 2.5}, {4, 0.2, 4}};
  EXPECT_EQ(triples(paths[0]), expected);
}

TEST(ScheduleRecorder, AStillRobotIsItsStartAndItsEnd) {
  ScheduleRecorder recorder;
  for (int k = 0; k < 5; ++k) recorder.record(k * 0.5, 0, Vec2(2, 3), Vec2::Zero());
  const auto paths = recorder.paths(2.5, {Vec2(2, 3)});
  const std::vector<std::array<double, 3>> expected{{2, 3, 0}, {2, 3, 2.5}};
  EXPECT_EQ(triples(paths.at(0)), expected);
}

// every trace row's position from the schedule, within 1e-6 cells
void expectScheduleReproducesTrace(const Simulation& sim) {
  const std::vector<TimedPath> schedule = sim.schedule();
  ASSERT_EQ(schedule.size(), sim.world().robots.size());
  ASSERT_FALSE(sim.trace().empty());
  double worst = 0.0;
  for (const TraceRow& row : sim.trace()) {
    const Vec2 at = schedule[static_cast<std::size_t>(row.robot)].at(row.time);
    worst = std::max(worst, (at - row.position).lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(worst, 1e-6);
  for (const TimedPath& p : schedule) {
    ASSERT_FALSE(p.points.empty());
    EXPECT_EQ(p.points.front().time, 0.0);
    EXPECT_EQ(p.points.front().position, centreOf(sim.world().robots[p.robot].start));
    EXPECT_EQ(p.points.back().time, sim.time());
    for (std::size_t k = 1; k < p.points.size(); ++k)
      EXPECT_GT(p.points[k].time, p.points[k - 1].time);
  }
}

TEST(ScheduleRecorder, CrossingScheduleReproducesTheTraceAndPassesTheCheck) {
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/crossing.yaml");
  Simulation sim(world);
  sim.run();
  ASSERT_EQ(sim.summary().status, "ok");
  expectScheduleReproducesTrace(sim);
  const std::vector<TimedPath> schedule = sim.schedule();
  // compressed: a straight diagonal of 20 cells each, one halt for one of them
  for (const TimedPath& p : schedule) EXPECT_LE(p.points.size(), 8u) << p.robot;
  // its halts are the summary's idle time, plus standing on the goal until the run ends
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const RobotSummary& r = sim.summary().robots[i];
    EXPECT_NEAR(schedule[i].haltedSeconds() - (sim.time() - r.arrivalTime.value()), r.idleTime,
                0.02);
  }
  EXPECT_GT(sim.summary().robots[1].idleTime, 0.9);  // Stella waits
  // the executed motion keeps the footprints and the margin apart
  EXPECT_FALSE(checkSchedule(world.blocked, schedule, world.coordination.safetyMargin));
  // the same without a trace
  Simulation quiet(world);
  quiet.setRecordTrace(false);
  quiet.run();
  EXPECT_TRUE(quiet.trace().empty());
  std::vector<std::string> names{"Jay", "Stella"};
  EXPECT_EQ(scheduleJson(quiet.schedule(), names), scheduleJson(schedule, names));
  EXPECT_EQ(scheduleJson(quiet), scheduleJson(sim));
}

TEST(ScheduleRecorder, ContactsAreInTheScheduleAsThePhysicsDidThem) {
  // side by side with footprints of a whole cell: Box2D resolves the touching contact
  const WorldSpec world = parseWorld(R"(
name: touching
grid: {width: 9, height: 2}
coordination: {safety_margin: 0}
robots:
  - {name: Ana, start: [0, 0], goal: [8, 0], size: 1.0}
  - {name: Ben, start: [0, 1], goal: [8, 1], size: 1.0}
sim: {max_time: 20}
)",
                                     "touching.yaml");
  Simulation sim(world);
  sim.run();
  ASSERT_GE(sim.summary().robotRobotContacts, 1);
  expectScheduleReproducesTrace(sim);
}

TEST(ScheduleRecorder, ScheduleJsonHasOneWaypointALine) {
  TimedPath p;
  p.robot = 1;
  p.points = {{Vec2(3, 7), 0.0}, {Vec2(4.5, 7), 1.5}};
  EXPECT_EQ(scheduleJson({p}, {"a", "r1"}),
            "{\n"
            "  \"schema_version\": 1,\n"
            "  \"robots\": [\n"
            "    {\"name\": \"r1\", \"size\": 0.8, \"waypoints\": [\n"
            "      {\"x\": 3.0, \"y\": 7.0, \"t\": 0.0},\n"
            "      {\"x\": 4.5, \"y\": 7.0, \"t\": 1.5}\n"
            "    ]}\n"
            "  ]\n"
            "}\n");
  EXPECT_EQ(scheduleJson({}, {}), "{\n  \"schema_version\": 1,\n  \"robots\": []\n}\n");
}

}  // namespace
}  // namespace fleet
