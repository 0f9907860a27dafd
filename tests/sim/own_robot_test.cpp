// The robot's own state alone (own_robot.hpp): its plan, the timed path and schedule it
// broadcasts, halts, a repair after sensing, a trap.

#include "fleet/sim/own_robot.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "fleet/world/world_loader.hpp"
#include "support/grid_probe.hpp"

namespace fleet {
namespace {

using testing::GridProbe;

// a 6x3 room; Ana goes along row 1 from (0, 1) to (5, 1) at 1 cell/s
WorldSpec room(const char* extra = "") {
  return parseWorld(std::string(R"(
name: room
grid: {width: 6, height: 3}
robots:
  - {name: Ana, start: [0, 1], goal: [5, 1], sensor_range: 3.0, line_of_sight: false}
)") + extra,
                    "room.yaml");
}

void expectPoints(const TimedPath& path, const std::vector<TimedPoint>& want) {
  ASSERT_EQ(path.points.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(path.points[i].position.x(), want[i].position.x(), 1e-9) << "point " << i;
    EXPECT_NEAR(path.points[i].position.y(), want[i].position.y(), 1e-9) << "point " << i;
    EXPECT_NEAR(path.points[i].time, want[i].time, 1e-9) << "point " << i;
  }
}

TEST(TimedWaypoints, TimesAreCumulativeDistanceOverSpeedFromTheStart) {
  const auto path = timedWaypoints({{0, 0}, {3, 0}, {3, 4}, {3, 4}}, 10.0, 2.0);
  ASSERT_EQ(path.size(), 4u);
  EXPECT_DOUBLE_EQ(path[0].time, 10.0);
  EXPECT_DOUBLE_EQ(path[1].time, 11.5);
  EXPECT_DOUBLE_EQ(path[2].time, 13.5);
  EXPECT_DOUBLE_EQ(path[3].time, 13.5);  // a repeated point takes no time
  EXPECT_EQ(path[2].position, Vec2(3, 4));
  EXPECT_TRUE(timedWaypoints({}, 0.0, 1.0).empty());
}

TEST(OwnRobot, PlansFromItsStartAndItsScheduleIsThePathAtItsSpeed) {
  const WorldSpec world = room();
  OwnRobot ana(0, world);
  const std::vector<Vec2> path = ana.planInitial(0.0);
  ASSERT_EQ(path.size(), 7u);  // where it stands, then every cell from its start to the goal
  EXPECT_EQ(path.front(), Vec2(0, 1));
  EXPECT_EQ(path.back(), Vec2(5, 1));
  EXPECT_EQ(ana.mode(), RobotMode::Moving);
  ASSERT_EQ(ana.paths().size(), 1u);
  EXPECT_EQ(ana.paths()[0].reason, "initial");
  EXPECT_DOUBLE_EQ(ana.paths()[0].cost, 5.0);
  // a straight run is one piece: from its start at t = 2 to the goal 5 s later
  expectPoints(ana.scheduleFrom({0, 1}, 2.0), {{{0, 1}, 2.0}, {{5, 1}, 7.0}});
}

TEST(OwnRobot, HaltIntervalsStopItAndLengthenItsSchedule) {
  const WorldSpec world = room();
  OwnRobot ana(0, world);
  ana.planInitial(0.0);
  ana.followHalts({{3.0, 4.0}});
  EXPECT_FALSE(ana.onSchedule());
  // walks until t = 3, stands a second, goes on
  expectPoints(ana.scheduleFrom({0, 1}, 0.0),
               {{{0, 1}, 0.0}, {{3, 1}, 3.0}, {{3, 1}, 4.0}, {{5, 1}, 6.0}});
  const Vec2 moving = ana.command({0, 1}, 0.0, 0.1);
  EXPECT_GT(moving.x(), 0.0);
  EXPECT_EQ(ana.mode(), RobotMode::Moving);
  EXPECT_EQ(ana.command({3, 1}, 3.5, 0.1), Vec2::Zero());
  EXPECT_EQ(ana.mode(), RobotMode::Halted);
}

TEST(OwnRobot, FollowsAScheduleItsOwnScheduleThenReproduces) {
  const WorldSpec world = room();
  OwnRobot ana(0, world);
  ana.planInitial(0.0);
  TimedPath schedule;
  schedule.points = {{{0, 1}, 0.0}, {{2, 1}, 2.0}, {{2, 1}, 5.0}, {{5, 1}, 8.0}};
  ana.followSchedule(schedule, "spacetime");
  EXPECT_TRUE(ana.onSchedule());
  ASSERT_EQ(ana.plannedHalts().size(), 1u);
  EXPECT_DOUBLE_EQ(ana.plannedHalts()[0].first, 2.0);
  EXPECT_DOUBLE_EQ(ana.plannedHalts()[0].second, 5.0);
  expectPoints(ana.scheduleFrom({0, 1}, 0.0), schedule.points);
  // its path is now the schedule's (turns only), recorded with the reason
  ASSERT_EQ(ana.paths().size(), 2u);
  EXPECT_EQ(ana.paths()[1].reason, "spacetime");
  EXPECT_EQ(ana.paths()[1].cells, (std::vector<Cell>{{2, 1}, {5, 1}}));
  EXPECT_DOUBLE_EQ(ana.paths()[1].cost, 5.0);
  // following the same schedule again records nothing new
  ana.followSchedule(schedule, "spacetime");
  EXPECT_EQ(ana.paths().size(), 2u);
}

TEST(OwnRobot, SensingAnUnknownObstacleRepairsItsPathAroundIt) {
  const WorldSpec world = room();
  OwnRobot ana(0, world);
  ana.planInitial(0.0);
  Grid<std::uint8_t> truth(6, 3, 0);
  const GridProbe empty(truth);
  EXPECT_FALSE(ana.senseAndRepair(empty, {0, 1}, 0.1).repaired);  // the world is as believed
  truth.at(2, 1) = 1;
  const GridProbe blocked(truth);
  const OwnRobot::Repair repair = ana.senseAndRepair(blocked, {0, 1}, 0.2);
  EXPECT_TRUE(repair.repaired);
  ASSERT_FALSE(repair.path.empty());
  EXPECT_EQ(repair.path.front(), Vec2(0, 1));  // from where it is
  EXPECT_EQ(repair.path.back(), Vec2(5, 1));
  for (const Vec2& p : repair.path) EXPECT_NE(p, Vec2(2, 1));
  EXPECT_EQ(ana.replans(), 1);
  EXPECT_EQ((ana.belief()[Cell{2, 1}]), 1);
  ASSERT_EQ(ana.paths().size(), 2u);
  EXPECT_EQ(ana.paths()[1].reason, "sensed");
  EXPECT_DOUBLE_EQ(ana.paths()[1].time, 0.2);
  // the round after the repair counts it, the next does not
  PathMessage first = ana.beginRound({0, 1}, 0.3);
  EXPECT_TRUE(first.repaired);
  EXPECT_TRUE(first.touched);
  EXPECT_TRUE(first.replanned);
  EXPECT_TRUE(ana.repairedThisRound());
  EXPECT_FALSE(ana.beginRound({0, 1}, 0.4).repaired);
  EXPECT_FALSE(ana.repairedThisRound());
}

TEST(OwnRobot, ItsRoundMessageTimesItsRemainingPath) {
  const WorldSpec world = room();
  OwnRobot ana(0, world);
  ana.planInitial(0.0);
  const PathMessage m = ana.beginRound({0, 1}, 1.0);
  ASSERT_EQ(m.path.size(), 6u);
  for (std::size_t i = 0; i < m.path.size(); ++i) {
    EXPECT_EQ(m.path[i].position, Vec2(static_cast<double>(i), 1.0));
    EXPECT_DOUBLE_EQ(m.path[i].time, 1.0 + static_cast<double>(i));
  }
  EXPECT_TRUE(m.movable);
  EXPECT_NE(m.model, nullptr);
  EXPECT_EQ(m.anchor, (Cell{0, 1}));
  EXPECT_FALSE(m.touched);
}

TEST(OwnRobot, ATrappedRobotStopsForGoodAndSaysSoOnce) {
  const WorldSpec world = room();
  OwnRobot ana(0, world);
  ana.planInitial(0.0);
  ana.trap();
  EXPECT_EQ(ana.mode(), RobotMode::Trapped);
  EXPECT_TRUE(ana.stuckForGood());
  EXPECT_EQ(ana.command({0, 1}, 0.5, 0.1), Vec2::Zero());
  const PathMessage m = ana.beginRound({0, 1}, 0.5);
  EXPECT_FALSE(m.movable);
  EXPECT_TRUE(m.touched);
  ASSERT_EQ(m.path.size(), 1u);  // it stays where it is
  EXPECT_FALSE(ana.beginRound({0, 1}, 0.6).touched);
  // a schedule does not move it
  TimedPath schedule;
  schedule.points = {{{0, 1}, 0.6}, {{5, 1}, 5.6}};
  ana.followSchedule(schedule, "spacetime");
  EXPECT_EQ(ana.mode(), RobotMode::Trapped);
  EXPECT_TRUE(ana.follower().done());
}

TEST(OwnRobot, ParkingAndUnparking) {
  const WorldSpec world = room();
  OwnRobot ana(0, world);
  ana.planInitial(0.0);
  ana.park();
  EXPECT_EQ(ana.mode(), RobotMode::Deadlocked);
  EXPECT_EQ(ana.command({0, 1}, 0.0, 0.1), Vec2::Zero());
  ana.unpark();
  EXPECT_EQ(ana.mode(), RobotMode::Moving);
  ana.trap();
  ana.park();  // trapped is for good
  EXPECT_EQ(ana.mode(), RobotMode::Trapped);
}

TEST(OwnRobot, AGoalItCannotReachMakesItUnreachable) {
  const WorldSpec world = room("obstacles:\n  - {rect: [3, 0, 3, 2]}\n");
  OwnRobot ana(0, world);
  EXPECT_TRUE(ana.planInitial(0.0).empty());
  EXPECT_EQ(ana.mode(), RobotMode::Unreachable);
  EXPECT_TRUE(ana.paths().empty());
}

}  // namespace
}  // namespace fleet
