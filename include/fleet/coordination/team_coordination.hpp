#pragma once

// Coordination of a whole team (seed steps 3-5 as one agent computes them from the paths it
// received): conflict groups from the collisions nobody waiting would cause, each group
// coordinated on its own (exact or prioritised), on one time grid for the team; groups whose
// adopted schedules would still meet are merged and re-coordinated until no two groups meet.

#include <vector>

#include "fleet/coordination/collision_check.hpp"
#include "fleet/coordination/prioritised.hpp"
#include "fleet/coordination/track.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet {

/// One group of a team plan.
struct TeamGroup {
  std::vector<int> robots;  ///< robot ids, ascending
  GroupProfile profile;     ///< halted steps per member (in `robots` order) and J
};

/// The team's coordination.
struct TeamPlan {
  double stepSeconds = 1.0;                 ///< seconds per diagram step, for every group
  std::vector<CollisionFinding> predicted;  ///< collisions if nobody waited
  std::vector<TeamGroup> groups;            ///< every group (singletons too), by lowest id
  int merges = 0;                           ///< groups merged because their schedules met
  /// The group containing robot `id` (nullptr if none).
  const TeamGroup* groupOf(int id) const;
};

/// Seconds per diagram step for a team: the quickest traversal of any segment of at least
/// half a cell (shorter ones are the partial first segment of a robot caught mid-move), 1 s
/// for a team that has no such segment.
double teamStep(const std::vector<RobotTrack>& tracks);

/// Plans the team's coordination from every robot's track (ids in RobotTrack::robot).
TeamPlan coordinateTeam(const std::vector<RobotTrack>& tracks, const CoordinationSpec& weights);

}  // namespace fleet
