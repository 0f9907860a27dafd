#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "fleet/physics/physics_world.hpp"
#include "fleet/world/movingai.hpp"

namespace fleet {
namespace {

constexpr double kDt = 1.0 / 60.0;
// Box2D's polygon skin (b2_polygonRadius) plus float rounding.
constexpr double kSkinTolerance = 0.011;

WorldSpec emptyWorld(int width, int height) {
  WorldSpec w;
  w.name = "test";
  w.blocked = Grid<std::uint8_t>(width, height, 0);
  w.elevation = Grid<double>(width, height, 0.0);
  return w;
}

void addRobot(WorldSpec& w, Cell start, double size = 0.8) {
  RobotSpec r;
  r.name = "r" + std::to_string(w.robots.size());
  r.start = start;
  r.goal = start;
  r.size = size;
  w.robots.push_back(r);
}

void block(WorldSpec& w, int x0, int y0, int x1, int y1) {
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) w.blocked.at(x, y) = 1;
}

ObstacleSpec rectCells(int x0, int y0, int x1, int y1) {
  ObstacleSpec o;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) o.cells.push_back({x, y});
  return o;
}

// Drives robot 0 at `v` for `steps` steps, checking every step moves it by exactly v * dt.
void driveFreely(PhysicsWorld& world, const Vec2& v, int steps) {
  for (int i = 0; i < steps; ++i) {
    const Vec2 before = world.position(0);
    world.setVelocity(0, v);
    world.step(kDt);
    const Vec2 expected = before + v * kDt;
    ASSERT_EQ(world.position(0).x(), expected.x()) << "step " << i;
    ASSERT_EQ(world.position(0).y(), expected.y()) << "step " << i;
    ASSERT_EQ(world.velocity(0), v) << "step " << i;
  }
}

bool sameContacts(const std::vector<ContactEvent>& a, const std::vector<ContactEvent>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].time != b[i].time || a[i].kind != b[i].kind || a[i].robot != b[i].robot ||
        a[i].other != b[i].other)
      return false;
  return true;
}

TEST(PhysicsWorld, RobotsStartAtTheirCellCentres) {
  WorldSpec w = emptyWorld(10, 10);
  addRobot(w, {3, 4});
  addRobot(w, {7, 1}, 0.5);
  PhysicsWorld world(w);
  ASSERT_EQ(world.robotCount(), 2);
  EXPECT_EQ(world.position(0), Vec2(3.0, 4.0));
  EXPECT_EQ(world.position(1), Vec2(7.0, 1.0));
  EXPECT_EQ(world.velocity(0), Vec2::Zero());
  EXPECT_EQ(world.time(), 0.0);
  EXPECT_THROW(world.position(2), std::out_of_range);
  EXPECT_THROW(world.setVelocity(-1, Vec2::Zero()), std::out_of_range);
}

TEST(PhysicsWorld, FreeRobotMovesByExactlyVelocityTimesDt) {
  WorldSpec w = emptyWorld(40, 40);
  addRobot(w, {3, 4});
  PhysicsWorld world(w);
  driveFreely(world, Vec2(1.0, 0.5), 300);
  driveFreely(world, Vec2(0.7, -0.3), 300);
  driveFreely(world, Vec2(-1.0 / 3.0, 2.0 / 3.0), 300);
  EXPECT_TRUE(world.contacts().empty());
  EXPECT_NEAR(world.time(), 900 * kDt, 1e-9);
}

TEST(PhysicsWorld, ZeroVelocityStaysPut) {
  WorldSpec w = emptyWorld(10, 10);
  addRobot(w, {3, 4});
  block(w, 5, 0, 5, 9);  // a wall nearby, not touching
  PhysicsWorld world(w);
  for (int i = 0; i < 240; ++i) {
    world.setVelocity(0, Vec2::Zero());
    world.step(kDt);
  }
  EXPECT_EQ(world.position(0), Vec2(3.0, 4.0));
  EXPECT_EQ(world.velocity(0), Vec2::Zero());
  EXPECT_TRUE(world.contacts().empty());
}

TEST(PhysicsWorld, TimeIsTheSumOfTheSteps) {
  WorldSpec w = emptyWorld(4, 4);
  PhysicsWorld world(w);
  double sum = 0.0;
  for (int i = 0; i < 100; ++i) {
    world.step(kDt);
    sum += kDt;
  }
  EXPECT_EQ(world.time(), sum);
  EXPECT_THROW(world.step(-1.0), std::invalid_argument);
}

TEST(PhysicsWorld, RobotsDrivenIntoEachOtherReportARobotRobotContact) {
  WorldSpec w = emptyWorld(12, 10);
  addRobot(w, {8, 5});  // robot 0 on the right: the lower id must still come first
  addRobot(w, {2, 5});
  PhysicsWorld world(w);
  for (int i = 0; i < 360; ++i) {
    world.setVelocity(0, Vec2(-1.0, 0.0));
    world.setVelocity(1, Vec2(1.0, 0.0));
    world.step(kDt);
  }
  ASSERT_FALSE(world.contacts().empty());
  const ContactEvent& c = world.contacts().front();
  EXPECT_EQ(c.kind, ContactEvent::Kind::RobotRobot);
  EXPECT_EQ(c.robot, 0);
  EXPECT_EQ(c.other, 1);
  EXPECT_LT(c.robot, c.other);
  // Gap 6 - 0.8 = 5.2 closed at 2 cells/s: the fronts meet at 2.6 s (skin: slightly before).
  EXPECT_GT(c.time, 0.0);
  EXPECT_NEAR(c.time, 2.6, 0.05);
  // Box2D keeps them apart: no deep interpenetration.
  EXPECT_GT(world.position(0).x() - world.position(1).x(), 0.8 - 0.02);
}

TEST(PhysicsWorld, RobotDrivenIntoAWallReportsTheBlock) {
  WorldSpec w = emptyWorld(10, 10);
  w.blocked.at(0, 0) = 1;  // block 0
  block(w, 6, 0, 6, 9);    // block 1: the wall, face at x = 5.5
  addRobot(w, {2, 5});
  PhysicsWorld world(w);
  ASSERT_EQ(world.obstacleBlocks().size(), 2u);
  for (int i = 0; i < 300; ++i) {
    world.setVelocity(0, Vec2(1.0, 0.0));
    world.step(kDt);
  }
  ASSERT_EQ(world.contacts().size(), 1u);
  const ContactEvent& c = world.contacts().front();
  EXPECT_EQ(c.kind, ContactEvent::Kind::RobotObstacle);
  EXPECT_EQ(c.robot, 0);
  EXPECT_EQ(c.other, 1);
  EXPECT_NEAR(c.time, 3.1, 0.05);  // front 2.4 -> 5.5 at 1 cell/s
  // Stopped at the wall, not through it.
  EXPECT_LT(world.position(0).x(), 5.1 + 0.02);
  EXPECT_GT(world.position(0).x(), 5.1 - 0.05);
}

TEST(PhysicsWorld, PassingAlongAWallAtClearanceOneTenthReportsNothing) {
  WorldSpec w = emptyWorld(12, 10);
  block(w, 0, 6, 11, 6);  // wall above: bottom face y = 5.5, robot top 5.4
  block(w, 0, 4, 5, 4);   // and below for half the way: top face 4.5, robot bottom 4.6
  addRobot(w, {1, 5});
  PhysicsWorld world(w);
  driveFreely(world, Vec2(1.0, 0.0), 540);
  EXPECT_TRUE(world.contacts().empty());
}

TEST(PhysicsWorld, RobotPassesAOneCellCorridor) {
  WorldSpec w = emptyWorld(16, 16);
  block(w, 3, 4, 12, 4);  // horizontal corridor along y = 5, x = 3..12
  block(w, 3, 6, 12, 6);
  block(w, 6, 8, 6, 15);  // vertical corridor along x = 7, y = 8..15
  block(w, 8, 8, 8, 15);
  addRobot(w, {1, 5});
  PhysicsWorld world(w);
  driveFreely(world, Vec2(1.0, 0.0), 14 * 60);  // ends near x = 15
  EXPECT_GT(world.position(0).x(), 14.5);
  EXPECT_TRUE(world.contacts().empty());

  WorldSpec v = emptyWorld(16, 16);
  block(v, 6, 3, 6, 12);
  block(v, 8, 3, 8, 12);
  addRobot(v, {7, 1});
  PhysicsWorld vertical(v);
  driveFreely(vertical, Vec2(0.0, 1.0), 13 * 60);
  EXPECT_GT(vertical.position(0).y(), 13.5);
  EXPECT_TRUE(vertical.contacts().empty());
}

TEST(PhysicsWorld, HiddenObstaclesAreBlocksAfterThePriorMapWithoutDuplicates) {
  WorldSpec w = emptyWorld(10, 10);
  block(w, 2, 2, 3, 3);
  w.hiddenObstacles.push_back(rectCells(3, 3, 5, 3));  // (3,3) is already in the prior map
  w.hiddenObstacles.push_back(rectCells(5, 3, 5, 4));  // (5,3) twice in the hidden list
  PhysicsWorld world(w);
  const auto& blocks = world.obstacleBlocks();
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[0].source, 0);
  EXPECT_EQ(blocks[0].lo, (Cell{2, 2}));
  EXPECT_EQ(blocks[0].hi, (Cell{3, 3}));
  EXPECT_EQ(blocks[1].source, 1);
  EXPECT_EQ(blocks[1].lo, (Cell{4, 3}));
  EXPECT_EQ(blocks[1].hi, (Cell{5, 3}));
  EXPECT_EQ(blocks[2].source, 1);
  EXPECT_EQ(blocks[2].lo, (Cell{5, 4}));
  EXPECT_EQ(blocks[2].hi, (Cell{5, 4}));
  EXPECT_EQ(blocks[1].eventIndex, -1);
  const std::vector<Cell> expected{{2, 2}, {3, 2}, {2, 3}, {3, 3}, {4, 3}, {5, 3}, {5, 4}};
  EXPECT_EQ(world.obstacleCellsInBox({0, 0}, {9, 9}), expected);
}

TEST(PhysicsWorld, DropIsAbsentBeforeAndPresentAfterAndIsHit) {
  WorldSpec w = emptyWorld(12, 10);
  w.events.push_back(DropEvent{1.0, rectCells(6, 4, 7, 6)});
  addRobot(w, {2, 5});
  PhysicsWorld world(w);
  EXPECT_TRUE(world.obstacleCellsInBox({0, 0}, {11, 9}).empty());
  EXPECT_FALSE(world.firstObstacleHit({2, 5}, {11, 5}).has_value());
  for (int i = 0; i < 60; ++i) {
    world.setVelocity(0, Vec2(1.0, 0.0));
    world.step(kDt);
  }
  world.dropObstacle(0);
  const std::vector<Cell> expected{{6, 4}, {7, 4}, {6, 5}, {7, 5}, {6, 6}, {7, 6}};
  EXPECT_EQ(world.obstacleCellsInBox({0, 0}, {11, 9}), expected);
  ASSERT_EQ(world.obstacleBlocks().size(), 1u);
  EXPECT_EQ(world.obstacleBlocks()[0].source, 2);
  EXPECT_EQ(world.obstacleBlocks()[0].eventIndex, 0);
  world.dropObstacle(0);  // dropping again adds nothing
  EXPECT_EQ(world.obstacleBlocks().size(), 1u);
  EXPECT_THROW(world.dropObstacle(1), std::out_of_range);

  for (int i = 0; i < 240; ++i) {
    world.setVelocity(0, Vec2(1.0, 0.0));
    world.step(kDt);
  }
  ASSERT_EQ(world.contacts().size(), 1u);
  EXPECT_EQ(world.contacts()[0].kind, ContactEvent::Kind::RobotObstacle);
  EXPECT_EQ(world.contacts()[0].other, 0);
  EXPECT_NEAR(world.contacts()[0].time, 3.1, 0.05);  // front 2.4 -> 5.5
  EXPECT_LT(world.position(0).x(), 5.1 + 0.02);
}

TEST(PhysicsWorld, ObstacleCellsInBoxMatchesTheTrueCellsOverlappingTheBox) {
  std::mt19937 rng(7);
  WorldSpec w = emptyWorld(30, 24);
  std::bernoulli_distribution blockedDist(0.25);
  for (std::size_t i = 0; i < w.blocked.size(); ++i) w.blocked[i] = blockedDist(rng) ? 1 : 0;
  Grid<std::uint8_t> truth = w.blocked;
  for (int k = 0; k < 6; ++k) {
    const int x = static_cast<int>(rng() % 27);
    const int y = static_cast<int>(rng() % 21);
    w.hiddenObstacles.push_back(rectCells(x, y, x + 2, y + 2));
    for (const Cell c : w.hiddenObstacles.back().cells) truth[c] = 1;
  }
  addRobot(w, {0, 0});
  PhysicsWorld world(w);

  std::uniform_real_distribution<double> coord(-3.0, 33.0);
  for (int trial = 0; trial < 300; ++trial) {
    Vec2 lo(coord(rng), coord(rng));
    Vec2 hi = lo + Vec2(std::abs(coord(rng)) / 4.0, std::abs(coord(rng)) / 4.0);
    if (trial % 10 == 0) {  // boxes on exact cell borders: closed intervals
      lo = Vec2(std::floor(lo.x()) + 0.5, std::floor(lo.y()) + 0.5);
      hi = lo + Vec2(2.0, 3.0);
    }
    std::vector<Cell> expected;
    for (int y = 0; y < truth.height(); ++y)
      for (int x = 0; x < truth.width(); ++x)
        if (truth.at(x, y) != 0 && x >= lo.x() - 0.5 && x <= hi.x() + 0.5 && y >= lo.y() - 0.5 &&
            y <= hi.y() + 0.5)
          expected.push_back({x, y});
    ASSERT_EQ(world.obstacleCellsInBox(lo, hi), expected) << "trial " << trial;
  }
  EXPECT_TRUE(world.obstacleCellsInBox({5, 5}, {4, 4}).empty());  // empty box
}

TEST(PhysicsWorld, RobotsAreNotObstacles) {
  WorldSpec w = emptyWorld(10, 10);
  addRobot(w, {4, 4});
  addRobot(w, {5, 4});
  PhysicsWorld world(w);
  EXPECT_TRUE(world.obstacleCellsInBox({0, 0}, {9, 9}).empty());
  EXPECT_FALSE(world.firstObstacleHit({0, 4}, {9, 4}).has_value());
}

TEST(PhysicsWorld, FirstObstacleHitFindsTheNearFace) {
  WorldSpec w = emptyWorld(20, 10);
  block(w, 10, 3, 11, 6);                                // x in [9.5, 11.5], y in [2.5, 6.5]
  w.hiddenObstacles.push_back(rectCells(15, 8, 15, 9));  // x in [14.5, 15.5], y in [7.5, 9.5]
  addRobot(w, {6, 5});                                   // on the first ray: ignored
  PhysicsWorld world(w);

  auto hit = world.firstObstacleHit({2, 5}, {18, 5});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->x(), 9.5, 1e-6 + kSkinTolerance);
  EXPECT_NEAR(hit->x(), 9.5, 1e-12);  // the point is put on Box2D's face exactly
  EXPECT_NEAR(hit->y(), 5.0, 1e-6);

  hit = world.firstObstacleHit({18, 4.25}, {2, 4.25});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->x(), 11.5, 1e-6 + kSkinTolerance);
  EXPECT_NEAR(hit->y(), 4.25, 1e-6);

  hit = world.firstObstacleHit({10.3, 0}, {10.3, 9});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->y(), 2.5, 1e-6 + kSkinTolerance);
  EXPECT_NEAR(hit->x(), 10.3, 1e-6);

  hit = world.firstObstacleHit({2, 1}, {12, 6});  // y = 1 + (x - 2) / 2: x = 9.5 at y = 4.75
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->x(), 9.5, 1e-6 + kSkinTolerance);
  EXPECT_NEAR(hit->y(), 4.75, 1e-5);

  hit = world.firstObstacleHit({12, 8.5}, {19, 8.5});  // the hidden obstacle
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->x(), 14.5, 1e-6 + kSkinTolerance);

  EXPECT_FALSE(world.firstObstacleHit({2, 8}, {13, 8}).has_value());   // clear line
  EXPECT_FALSE(world.firstObstacleHit({2, 5}, {9.4, 5}).has_value());  // stops short
  EXPECT_FALSE(world.firstObstacleHit({2, 5}, {2, 5}).has_value());    // degenerate
  // Starting inside an obstacle: hit at the start.
  hit = world.firstObstacleHit({10.5, 5}, {18, 5});
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(*hit, Vec2(10.5, 5));
}

TEST(PhysicsWorld, BerlinBuildsWithTheMergedBlocks) {
  const MovingAiMap map = loadMovingAiMap(FLEET_TEST_DATA_DIR "/movingai/Berlin_1_256.map");
  WorldSpec w;
  w.blocked = map.blocked;
  w.elevation = Grid<double>(map.blocked.width(), map.blocked.height(), 0.0);
  PhysicsWorld world(w);
  EXPECT_EQ(world.obstacleBlocks().size(), mergeIntoBlocks(map.blocked, 0).size());
  std::size_t cells = 0;
  for (const auto v : map.blocked.data()) cells += v != 0 ? 1 : 0;
  EXPECT_EQ(world.obstacleCellsInBox({-1, -1}, {257, 257}).size(), cells);
}

// A fixed small scenario: a 12x12 room with a pillar, three robots driven by fixed commands
// that make them meet (robot-robot and robot-obstacle contacts), and a drop at step 100.
PhysicsWorld& runScenario(PhysicsWorld& world) {
  for (int i = 0; i < 400; ++i) {
    if (i == 100) world.dropObstacle(0);
    const double s = static_cast<double>(i) * kDt;
    world.setVelocity(0, Vec2(1.0, 0.3 * std::sin(s)));
    world.setVelocity(1, Vec2(-1.0, 0.2));
    world.setVelocity(2, Vec2(0.1, i < 100 ? 1.0 : -1.0));
    world.step(kDt);
  }
  return world;
}

WorldSpec scenarioWorld() {
  WorldSpec w = emptyWorld(12, 12);
  block(w, 0, 0, 11, 0);
  block(w, 5, 8, 6, 9);
  w.hiddenObstacles.push_back(rectCells(9, 2, 9, 3));
  w.events.push_back(DropEvent{100 * kDt, rectCells(2, 9, 3, 10)});
  addRobot(w, {2, 5});
  addRobot(w, {9, 5});
  addRobot(w, {3, 2}, 0.6);
  return w;
}

TEST(PhysicsWorld, IdenticalWorldsStepIdentically) {
  const WorldSpec w = scenarioWorld();
  PhysicsWorld a(w);
  PhysicsWorld b(w);
  runScenario(a);
  runScenario(b);
  EXPECT_EQ(a.stateHash(), b.stateHash());
  EXPECT_TRUE(sameContacts(a.contacts(), b.contacts()));
  bool robotRobot = false;
  bool robotObstacle = false;
  for (const ContactEvent& c : a.contacts()) {
    robotRobot |= c.kind == ContactEvent::Kind::RobotRobot;
    robotObstacle |= c.kind == ContactEvent::Kind::RobotObstacle;
  }
  EXPECT_TRUE(robotRobot);
  EXPECT_TRUE(robotObstacle);
}

TEST(PhysicsWorld, GoldenStateHash) {
  // stateHash() after runScenario(scenarioWorld()): 400 steps of 1/60 s, Box2D 2.4.1
  // (Debian 12, x86-64). A change here means the physics changed: check it is intended.
  PhysicsWorld world(scenarioWorld());
  runScenario(world);
  EXPECT_EQ(world.stateHash(), 0x4cbef3258e44c05bull) << std::hex << world.stateHash();
  // Its contacts: robots 0 and 1 meet head-on when their fronts meet (186 steps: gap
  // 7 - 0.8 closed at 2 cells/s); robot 2 (size 0.6) comes down onto the floor (block 0).
  const auto& contacts = world.contacts();
  ASSERT_EQ(contacts.size(), 2u);
  EXPECT_EQ(contacts[0].kind, ContactEvent::Kind::RobotRobot);
  EXPECT_EQ(contacts[0].robot, 0);
  EXPECT_EQ(contacts[0].other, 1);
  EXPECT_NEAR(contacts[0].time, 186 * kDt, 1e-9);
  EXPECT_EQ(contacts[1].kind, ContactEvent::Kind::RobotObstacle);
  EXPECT_EQ(contacts[1].robot, 2);
  EXPECT_EQ(contacts[1].other, 0);
  EXPECT_NEAR(contacts[1].time, 4.5167, 1e-3);
}

// The grid's border is a wall: a robot driven at the edge stops there and the contact is a
// robot-obstacle contact with the border (other = -1).
TEST(PhysicsWorld, TheGridsBorderIsAWall) {
  WorldSpec w = emptyWorld(6, 4);
  addRobot(w, {0, 1});
  addRobot(w, {5, 3});
  PhysicsWorld world(w);
  for (int i = 0; i < 120; ++i) {
    world.setVelocity(0, {-1.0, 0.0});
    world.setVelocity(1, {1.0, 1.0});
    world.step(kDt);
  }
  EXPECT_NEAR(world.position(0).x() - 0.4, -0.5, kSkinTolerance + 0.01);
  EXPECT_NEAR(world.position(1).x() + 0.4, 5.5, kSkinTolerance + 0.01);
  EXPECT_NEAR(world.position(1).y() + 0.4, 3.5, kSkinTolerance + 0.01);
  ASSERT_FALSE(world.contacts().empty());
  for (const ContactEvent& c : world.contacts()) {
    EXPECT_EQ(c.kind, ContactEvent::Kind::RobotObstacle);
    EXPECT_EQ(c.other, -1);
  }
  EXPECT_EQ(world.robotObstacleContacts(), world.contacts().size());
  EXPECT_TRUE(world.obstacleBlocks().empty());  // the border is not a block of cells
}

// A robot pushed by another towards the edge stops at the border, inside the grid.
TEST(PhysicsWorld, ARobotCannotBePushedOffTheGrid) {
  WorldSpec w = emptyWorld(10, 3);
  addRobot(w, {1, 1});
  addRobot(w, {3, 1});
  PhysicsWorld world(w);
  for (int i = 0; i < 240; ++i) {
    world.setVelocity(0, Vec2::Zero());
    world.setVelocity(1, {-1.0, 0.0});
    world.step(kDt);
    ASSERT_GE(world.position(0).x() - 0.4, -0.5 - kSkinTolerance - 0.01) << "step " << i;
  }
  EXPECT_LT(world.position(0).x(), 0.0);  // it was pushed all the way to the border
  EXPECT_EQ(world.robotRobotContacts(), 1u);
  EXPECT_GE(world.robotObstacleContacts(), 1u);
}

// A frozen robot does not move, is not moved, and others still collide with it.
TEST(PhysicsWorld, AFrozenRobotStaysAndStillBlocks) {
  WorldSpec w = emptyWorld(10, 3);
  addRobot(w, {5, 1});
  addRobot(w, {2, 1});
  PhysicsWorld world(w);
  world.freeze(0);
  EXPECT_TRUE(world.frozen(0));
  EXPECT_FALSE(world.frozen(1));
  for (int i = 0; i < 240; ++i) {
    world.setVelocity(0, {1.0, 0.0});  // ignored
    world.setVelocity(1, {1.0, 0.0});
    world.step(kDt);
  }
  EXPECT_EQ(world.position(0), Vec2(5.0, 1.0));
  EXPECT_EQ(world.velocity(0), Vec2::Zero());
  EXPECT_NEAR(world.position(1).x(), 5.0 - 0.8, kSkinTolerance + 0.01);  // pushed against it
  EXPECT_EQ(world.robotRobotContacts(), 1u);
}

// Contacts are counted without limit but kept as events only up to kMaxRecordedContacts, so
// a long run of touch-and-leave does not grow memory per step.
TEST(PhysicsWorld, ContactEventsAreCappedButCounted) {
  WorldSpec w = emptyWorld(4, 3);
  addRobot(w, {0, 1});
  PhysicsWorld world(w);
  const std::uint64_t touches = PhysicsWorld::kMaxRecordedContacts + 100;
  std::uint64_t steps = 0;
  while (world.robotObstacleContacts() < touches && steps < 100 * touches) {
    // into the border and out again, 0.3 cells each way
    world.setVelocity(0, {steps % 4 < 2 ? -9.0 : 9.0, 0.0});
    world.step(kDt);
    ++steps;
  }
  EXPECT_EQ(world.robotObstacleContacts(), touches);
  EXPECT_EQ(world.contacts().size(), PhysicsWorld::kMaxRecordedContacts);
}

// Streaming: obstacle blocks are Box2D bodies only near robots and queries.

// Drives robot 0 at `v` for `steps` steps; returns the most obstacle bodies live after a step.
std::size_t drive(PhysicsWorld& world, const Vec2& v, int steps) {
  std::size_t most = 0;
  for (int i = 0; i < steps; ++i) {
    world.setVelocity(0, v);
    world.step(kDt);
    most = std::max(most, world.liveObstacleBodies());
  }
  return most;
}

// A block that becomes a body only when the robot comes near behaves exactly as one that was
// a body all along (there, a second robot parked by it keeps it live from the start).
TEST(PhysicsWorld, ABlockStreamedInBehavesAsOneThatWasAlwaysABody) {
  WorldSpec w = emptyWorld(64, 40);
  block(w, 50, 0, 50, 39);  // one block: a wall, face at x = 49.5
  addRobot(w, {2, 5});
  addRobot(w, {40, 36});  // far from robot 0, but within reach of the wall's top tile
  WorldSpec parked = w;
  parked.robots[1].start = {48, 36};
  PhysicsWorld streamed(w);
  PhysicsWorld always(parked);
  streamed.step(kDt);
  always.step(kDt);
  EXPECT_EQ(streamed.liveObstacleBodies(), 0u);  // nothing near either robot yet
  EXPECT_EQ(always.liveObstacleBodies(), 1u);    // the wall, by robot 1
  for (int i = 0; i < 60 * 12; ++i) {
    for (PhysicsWorld* world : {&streamed, &always}) {
      world->setVelocity(0, Vec2(5.0, 0.5 * std::sin(0.01 * i)));
      world->step(kDt);
    }
    ASSERT_EQ(streamed.position(0), always.position(0)) << "step " << i;
    ASSERT_EQ(streamed.velocity(0), always.velocity(0)) << "step " << i;
  }
  ASSERT_EQ(streamed.contacts().size(), 1u);
  ASSERT_EQ(always.contacts().size(), 1u);
  EXPECT_EQ(streamed.contacts()[0].other, 0);
  EXPECT_EQ(streamed.contacts()[0].time, always.contacts()[0].time);
  EXPECT_LT(streamed.position(0).x(), 49.1 + 0.02);  // stopped at the wall
  EXPECT_EQ(streamed.liveObstacleBodies(), 1u);
}

// A robot crossing a long map keeps only the blocks near it as bodies, and drops those it
// left a second ago; the blocks far from its way never become bodies.
TEST(PhysicsWorld, OnlyBlocksNearARobotAreBodies) {
  WorldSpec w = emptyWorld(256, 32);
  for (int x = 10; x < 250; x += 10) w.blocked.at(x, 7) = 1;  // along its way, 1.1 clear
  for (int x = 0; x < 256; x += 2) w.blocked.at(x, 30) = 1;   // far from it
  addRobot(w, {2, 5});
  PhysicsWorld world(w);
  ASSERT_EQ(world.obstacleBlocks().size(), 24u + 128u);
  EXPECT_EQ(world.liveObstacleBodies(), 0u);
  const std::size_t most = drive(world, Vec2(8.0, 0.0), 60 * 30);  // to x = 242
  EXPECT_GT(world.position(0).x(), 241.0);
  EXPECT_TRUE(world.contacts().empty());
  EXPECT_GE(most, 1u);
  EXPECT_LE(most, 4u);                // the blocks within a second's drive, never the far row
  drive(world, Vec2(0.0, 0.0), 120);  // stand still for 2 s
  EXPECT_EQ(world.liveObstacleBodies(), 1u);  // (240, 7), in its tile: those behind dropped
}

// Queries see every block, bodies or not: they make the blocks they cover bodies, which are
// dropped again a second after the last query if no robot is near.
TEST(PhysicsWorld, QueriesSeeBlocksThatAreNotBodies) {
  WorldSpec w = emptyWorld(200, 20);
  block(w, 150, 0, 150, 19);  // face at x = 149.5
  block(w, 120, 10, 130, 12);
  addRobot(w, {2, 5});
  PhysicsWorld world(w);
  const std::optional<Vec2> hit = world.firstObstacleHit({2, 5}, {190, 5});
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(*hit, Vec2(149.5, 5));
  EXPECT_EQ(world.obstacleCellsInBox({125, 11}, {125.2, 13}),
            (std::vector<Cell>{{125, 11}, {125, 12}}));
  EXPECT_EQ(world.obstacleCellsInBox({-5, -5}, {300, 300}).size(), 20u + 33u);
  EXPECT_EQ(world.liveObstacleBodies(), 2u);
  drive(world, Vec2(0.0, 0.0), 70);  // more than a second: dropped
  EXPECT_EQ(world.liveObstacleBodies(), 0u);
  EXPECT_EQ(world.firstObstacleHit({2, 5}, {190, 5}), hit);  // and found again
}

// A drop far from every robot is not a body until a robot comes near; then it is hit.
TEST(PhysicsWorld, ADropFarFromEveryRobotIsHitWhenARobotComesNear) {
  WorldSpec w = emptyWorld(120, 12);
  w.events.push_back(DropEvent{0.0, rectCells(100, 3, 101, 7)});  // face at x = 99.5
  addRobot(w, {2, 5});
  PhysicsWorld world(w);
  world.step(kDt);
  world.dropObstacle(0);
  EXPECT_EQ(world.liveObstacleBodies(), 0u);
  drive(world, Vec2(6.0, 0.0), 60 * 20);
  ASSERT_EQ(world.contacts().size(), 1u);
  EXPECT_EQ(world.contacts()[0].kind, ContactEvent::Kind::RobotObstacle);
  EXPECT_EQ(world.contacts()[0].other, 0);
  EXPECT_LT(world.position(0).x(), 99.1 + 0.02);
  EXPECT_GT(world.position(0).x(), 99.1 - 0.05);
}

}  // namespace
}  // namespace fleet
