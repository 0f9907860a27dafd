#include "fleet/planning/prior_maps.hpp"

#include "fleet/world/footprint.hpp"

namespace fleet {

PriorMaps::PriorMaps(const WorldSpec& world)
    : world_(&world), blocked_(std::make_shared<const Grid<std::uint8_t>>(world.blocked)) {
  for (const RobotSpec& r : world.robots) {
    const int reach = footprintReach(r.size);
    if (!graphs_.contains(reach)) graphs_.emplace(reach, build(reach));
  }
}

GridGraph PriorMaps::graph(int reach) const {
  const auto it = graphs_.find(reach);
  return it != graphs_.end() ? it->second : build(reach);
}

GridGraph PriorMaps::build(int reach) const {
  return GridGraph(inflateBlocked(world_->blocked, reach), world_->elevation, world_->cellSize,
                   world_->weights);
}

}  // namespace fleet
