#pragma once

// The true world as Box2D bodies. Only src/physics/ includes Box2D; this header does not.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "fleet/core/cell.hpp"
#include "fleet/core/vec2.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet {

/// A static obstacle body: an inclusive rectangle of blocked cells.
struct ObstacleBlock {
  Cell lo;              ///< lower-left cell
  Cell hi;              ///< upper-right cell (inclusive)
  int source = 0;       ///< 0 = prior map / `obstacles`, 1 = `hidden_obstacles`, 2 = a drop
  int eventIndex = -1;  ///< index into WorldSpec::events for drops, else -1
};

/// What touched what, and when (a Box2D begin-contact report).
struct ContactEvent {
  /// Kinds of contact.
  enum class Kind : std::uint8_t { RobotRobot, RobotObstacle };
  double time = 0.0;  ///< simulated seconds
  Kind kind = Kind::RobotRobot;
  int robot = 0;  ///< robot id (index in WorldSpec::robots); the lower id for RobotRobot
  int other = 0;  ///< the other robot's id, the obstacle block's index, or -1: the grid's border
};

/// Box2D world: robots are dynamic bodies with square fixtures (side = robot size, cells),
/// zero gravity, fixed rotation, velocity set every step; obstacles are static bodies, blocked
/// cells merged into rectangles; the grid's border is a static wall around the map, so no
/// body ever leaves the world. Units: 1 Box2D metre = 1 cell. Obstacle blocks are bodies only
/// while a robot or a query is near them (tiles of the grid streamed in and out), so a large
/// map costs nothing per step; bodies are created in an order fixed by the run, so runs are
/// reproducible.
class PhysicsWorld {
 public:
  /// Builds the true world: prior-map cells (`WorldSpec::blocked`) and hidden obstacles as
  /// static bodies, robots at their start cells' centres.
  explicit PhysicsWorld(const WorldSpec& world);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Adds a dropped obstacle (WorldSpec::events[eventIndex]) as static bodies; call between
  /// steps.
  void dropObstacle(int eventIndex);
  /// Sets a robot's velocity (cells/s) for the next step.
  void setVelocity(int robot, const Vec2& velocity);
  /// Advances by dt seconds (one fixed step) and records the contacts that began.
  void step(double dt);
  /// Holds a robot where it stands for good (a trapped robot): its body becomes static, its
  /// velocity zero; other robots still collide with it.
  void freeze(int robot);
  /// True once freeze(robot) was called.
  bool frozen(int robot) const;

  /// Simulated time: the sum of the steps taken.
  double time() const;
  /// A robot's centre (cells).
  Vec2 position(int robot) const;
  /// A robot's velocity (cells/s): during a step without contact the commanded one (which it
  /// followed exactly), after a step in contact the one Box2D's solver left it with.
  Vec2 velocity(int robot) const;
  /// Number of robots.
  int robotCount() const;

  /// The first kMaxRecordedContacts contacts that began, in the order Box2D reported them
  /// (the counts below count every one: memory does not grow with a long run's contacts).
  const std::vector<ContactEvent>& contacts() const;
  /// Every robot-robot begin-contact so far.
  std::uint64_t robotRobotContacts() const;
  /// Every robot-obstacle (or robot-border) begin-contact so far.
  std::uint64_t robotObstacleContacts() const;
  /// How many contact events contacts() keeps.
  static constexpr std::size_t kMaxRecordedContacts = 4096;
  /// The obstacle blocks created so far (index = ContactEvent::other for RobotObstacle).
  const std::vector<ObstacleBlock>& obstacleBlocks() const;

  /// Obstacle blocks that are Box2D bodies now (those near a robot or a recent query).
  std::size_t liveObstacleBodies() const;

  /// Cells of obstacle fixtures whose AABB overlaps the box [lo, hi] (cell units), found with
  /// a Box2D AABB query (after making the blocks near the box bodies); sorted, unique.
  /// Robots are not obstacles. Not safe to call from several threads at once.
  std::vector<Cell> obstacleCellsInBox(const Vec2& lo, const Vec2& hi) const;
  /// The nearest point where the segment from -> to hits an obstacle fixture (Box2D ray cast,
  /// after making the blocks near the segment bodies; robots are ignored), or nullopt if it
  /// hits none. Not safe to call from several threads at once.
  std::optional<Vec2> firstObstacleHit(const Vec2& from, const Vec2& to) const;
  /// A hash of every robot's position and velocity bits (for determinism tests).
  std::uint64_t stateHash() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Merges blocked cells into rectangles (greedy, row-major, maximal runs then grown upward):
/// deterministic, covers exactly the blocked cells, no two rectangles overlap.
std::vector<ObstacleBlock> mergeIntoBlocks(const Grid<std::uint8_t>& blocked, int source,
                                           int eventIndex = -1);

}  // namespace fleet
