#pragma once

// Coordination of a whole team (seed steps 3-5 as one agent computes them from the paths it
// received): conflict groups from the collisions nobody waiting would cause, each group
// coordinated on its own (exact or prioritised), on one time grid for the team; groups whose
// adopted schedules would still meet are merged and re-coordinated until no two groups meet.

#include <map>
#include <string>
#include <vector>

#include "fleet/coordination/collision_check.hpp"
#include "fleet/coordination/group_coordination.hpp"
#include "fleet/coordination/track.hpp"
#include "fleet/world/coordination_spec.hpp"

namespace fleet {

/// One group of a team plan.
struct TeamGroup {
  std::vector<int> robots;  ///< robot ids, ascending
  GroupProfile profile;     ///< halted steps per member (in `robots` order) and J
  int freeSteps = 0;        ///< steps until the last member arrives if nobody waited
  int steps = 0;            ///< steps until the last member arrives with the profile's halts
};

/// The team's coordination.
struct TeamPlan {
  double stepSeconds = 1.0;                 ///< seconds per diagram step, for every group
  std::vector<CollisionFinding> predicted;  ///< collisions if nobody waited
  std::vector<TeamGroup> groups;            ///< every group (singletons too), by lowest id
  int merges = 0;                           ///< groups merged because their schedules met
  /// The group containing robot `id` (nullptr if none).
  const TeamGroup* groupOf(int id) const;
  /// Robots in groups without a collision-free profile (waiting alone cannot help them).
  int blockedRobots() const;
  /// Robots in groups of two or more (in a conflict).
  int conflictedRobots() const;
  /// Sum of J over the groups that have a profile (a group of one: its path's distance cost).
  double cost() const;
};

/// True when plan `a` is better than `b`: fewer blocked robots, then a lower cost.
bool betterPlan(const TeamPlan& a, const TeamPlan& b);

/// Seconds per diagram step for a team: the quickest traversal of any segment of at least
/// half a cell (shorter ones are the partial first segment of a robot caught mid-move), 1 s
/// for a team that has no such segment.
double teamStep(const std::vector<RobotTrack>& tracks);

/// Group profiles already computed, keyed by the exact tracks and step they were made from
/// (valid for one CoordinationSpec): re-planning a team after one robot's path changed only
/// re-coordinates the groups that changed.
using GroupCache = std::map<std::string, GroupProfile>;

/// Appends the bytes of everything a track's coordination depends on to `key` (for memos).
void appendTrackKey(const RobotTrack& track, std::string& key);

/// Plans the team's coordination from every robot's track (ids in RobotTrack::robot),
/// reusing and filling `cache` when given.
TeamPlan coordinateTeam(const std::vector<RobotTrack>& tracks, const CoordinationSpec& weights,
                        GroupCache* cache = nullptr);

/// The team plan with the robots of blocked groups parked where they stand (tracks of one
/// point), repeated until every group has a profile (or nothing more can be parked);
/// `blocked` receives the groups that had no profile, as they were before parking; `cache`
/// as for coordinateTeam.
TeamPlan planWithDeadlocksParked(std::vector<RobotTrack> tracks, const CoordinationSpec& weights,
                                 std::vector<TeamGroup>& blocked, GroupCache* cache = nullptr);

}  // namespace fleet
