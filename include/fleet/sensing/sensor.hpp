#pragma once

// A robot's sensor: compares what it sees of the true world with its belief map.

#include <cstdint>
#include <optional>
#include <vector>

#include "fleet/core/belief_map.hpp"
#include "fleet/core/cell.hpp"
#include "fleet/core/grid.hpp"
#include "fleet/core/vec2.hpp"

namespace fleet {

/// What the sensor can ask of the true world (implemented over Box2D queries by the
/// simulation; by hand in tests).
class WorldProbe {
 public:
  virtual ~WorldProbe() = default;
  /// Obstacle cells whose bodies overlap the box [lo, hi] (cell units); sorted, unique.
  virtual std::vector<Cell> obstacleCellsInBox(const Vec2& lo, const Vec2& hi) const = 0;
  /// The nearest point where the segment from -> to hits an obstacle, or nullopt.
  virtual std::optional<Vec2> firstObstacleHit(const Vec2& from, const Vec2& to) const = 0;
};

/// Cells whose state in the belief map was wrong, as found by one sensing pass.
struct Discrepancies {
  std::vector<Cell> nowBlocked;  ///< believed free, seen blocked (sorted)
  std::vector<Cell> nowFree;     ///< believed blocked, seen free (sorted)
  /// True when nothing differed.
  bool empty() const { return nowBlocked.empty() && nowFree.empty(); }
};

/// Sensor settings of one robot.
struct SensorSpec {
  double range = 3.0;       ///< cells: a cell is in range if its centre is within this distance
  bool lineOfSight = true;  ///< cells hidden behind obstacles are not seen
};

/// Senses the cells in range of `position`, compares them with `belief` (1 = blocked),
/// updates `belief` to what was seen and returns what changed. A blocked cell is seen when
/// the ray from the robot to its centre first hits an obstacle inside that cell; a free cell
/// when the ray reaches its centre without a hit (without line of sight: every cell in range
/// is seen). Deterministic: cells are visited row-major.
Discrepancies senseAndUpdate(const SensorSpec& sensor, const Vec2& position,
                             const WorldProbe& world, Grid<std::uint8_t>& belief);

/// The same on a belief kept as the shared prior plus this robot's differences (only the
/// cells that differ from the prior are stored).
Discrepancies senseAndUpdate(const SensorSpec& sensor, const Vec2& position,
                             const WorldProbe& world, BeliefMap& belief);

}  // namespace fleet
