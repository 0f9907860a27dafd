#pragma once

// Seeded random tasks on a map (`scenario: {random: {agents, seed, min_distance}}`): N robots
// with distinct free starts and goals in the map's largest connected free region, each goal at
// least a given distance from its start, the same robots for the same map and seed.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fleet/core/cell.hpp"
#include "fleet/core/grid.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet {

/// What to draw.
struct RandomScenarioRequest {
  int agents = 1;            ///< robots wanted
  std::uint64_t seed = 0;    ///< generator seed (the same seed gives the same robots)
  double minDistance = 0.0;  ///< least straight-line distance start to goal (cells, centres)
};

/// The robots, or why they cannot be drawn.
struct RandomScenarioResult {
  std::vector<RobotSpec> robots;  ///< r0, r1, ... (empty when `problem` is set)
  /// Set when the request cannot be met: the region is too small for 2 x agents distinct cells
  /// (`tooFewCells`), or no goal far enough was found for some robot.
  std::optional<std::string> problem;
  bool tooFewCells = false;  ///< the problem is the region's size (else the distance)
};

/// Draws `request.agents` robots on `blocked` (1 = blocked), never on a cell of `avoid`
/// (hidden obstacles and drops): starts and goals are 2 x agents distinct cells of the largest
/// 4-connected region of cells free in `blocked` and `avoid` (ties: the region with the lowest
/// row-major first cell), so every goal is reachable; each goal at least minDistance from its
/// start. Deterministic: std::mt19937_64 seeded with `seed`, indices drawn by rejection (no
/// library distribution). Robot i is named `r<i>`, speed 1, size 0.8, defaultRobotColor(i).
RandomScenarioResult drawRandomScenario(const Grid<std::uint8_t>& blocked,
                                        const std::vector<Cell>& avoid,
                                        const RandomScenarioRequest& request);

}  // namespace fleet
