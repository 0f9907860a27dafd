#pragma once

// The sensing layer's view of the true world through a PhysicsWorld's Box2D queries.

#include <optional>
#include <vector>

#include "fleet/physics/physics_world.hpp"
#include "fleet/sensing/sensor.hpp"

namespace fleet {

/// A WorldProbe answered by the physics world's queries (what the simulation's sensors use).
class PhysicsProbe final : public WorldProbe {
 public:
  /// Queries `physics`, which must outlive the probe.
  explicit PhysicsProbe(const PhysicsWorld& physics) : physics_(physics) {}
  /// The obstacle cells overlapping the box [lo, hi].
  std::vector<Cell> obstacleCellsInBox(const Vec2& lo, const Vec2& hi) const override {
    return physics_.obstacleCellsInBox(lo, hi);
  }
  /// The first obstacle point on the segment from `from` to `to`, if any.
  std::optional<Vec2> firstObstacleHit(const Vec2& from, const Vec2& to) const override {
    return physics_.firstObstacleHit(from, to);
  }

 private:
  const PhysicsWorld& physics_;
};

}  // namespace fleet
