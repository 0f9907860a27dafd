#pragma once

#include <map>
#include <memory>

#include "fleet/core/belief_map.hpp"
#include "fleet/core/grid.hpp"
#include "fleet/planning/grid_graph.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet {

/// What every robot of a run knows before it senses anything, built once and shared by all
/// agents (immutable): the prior map, and the prior planning graph for each footprint reach
/// (a robot wider than a cell plans on the map inflated by its reach).
class PriorMaps {
 public:
  /// The prior map of `world` and the graphs of every reach its robots have (`world` must
  /// outlive it).
  explicit PriorMaps(const WorldSpec& world);

  /// The prior map (1 = blocked), shared.
  const std::shared_ptr<const Grid<std::uint8_t>>& blocked() const { return blocked_; }
  /// A belief that is the prior map (no differences yet).
  BeliefMap belief() const { return BeliefMap(blocked_); }
  /// The prior graph of a robot whose footprint reaches `reach` cells beyond its own (a copy
  /// sharing its arrays: free until the robot changes it); built here if no robot has it.
  GridGraph graph(int reach) const;

 private:
  GridGraph build(int reach) const;

  const WorldSpec* world_;
  std::shared_ptr<const Grid<std::uint8_t>> blocked_;
  std::map<int, GridGraph> graphs_;  // by reach
};

}  // namespace fleet
