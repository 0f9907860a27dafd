#pragma once

// A coordination round after repairs that re-coordinates only what changed (issue 15): the
// groups of the robots whose paths changed, and every group whose schedule the new plan of
// those groups now meets, grown until nothing kept is met. Everyone else keeps its schedule.

#include <memory>
#include <vector>

#include "fleet/coordination/collision_check.hpp"
#include "fleet/coordination/spacetime_team.hpp"
#include "fleet/coordination/team_coordination.hpp"
#include "fleet/coordination/timed_path.hpp"
#include "fleet/coordination/track.hpp"
#include "fleet/world/coordination_spec.hpp"

namespace fleet {

/// What a round knows of one robot besides its track (from its message).
struct KeptRobot {
  TimedPath schedule;      ///< what it does from now on if it is not re-coordinated
  std::vector<int> group;  ///< robot ids it was coordinated with last round (itself included)
  bool touched = false;    ///< its path changed since the last round (repaired, trapped) or it is
                           ///< deadlocked: its group must be re-coordinated
  bool movable = true;     ///< false when it is halted for good
};

/// The robots a round re-coordinates and their waits-only plan.
struct LocalRound {
  std::vector<int> robots;  ///< robot ids re-coordinated (the scope), ascending
  std::shared_ptr<const std::vector<RobotTrack>> tracks;  ///< their tracks, in input order
  TeamSplit split;                          ///< splitTeam of those tracks (strategy velocity:
                                            ///< the waits-only plan with blocked groups parked)
  std::vector<TeamGroup> blocked;           ///< strategy velocity: the groups parked
  std::vector<CollisionFinding> predicted;  ///< collisions among those tracks if nobody waited
  std::vector<TimedPath> kept;              ///< the schedules of everyone else, in input order
  bool everyone = false;                    ///< the scope is the whole team
  int grown = 0;                            ///< times the scope grew by a group its plan met
};

/// The scope and plan of a round from every robot's track (`tracks`, ascending robot ids) and
/// what it kept (`robots`, same order) at `now`: starts from the groups of the touched robots
/// and adds the group of every robot whose kept schedule meets a re-planned robot's waits-only
/// schedule (a robot parked or without a profile is planned in space-time among the kept
/// schedules, so it adds nothing). Empty scope when nobody was touched.
LocalRound planLocalRound(const std::vector<RobotTrack>& tracks,
                          const std::vector<KeptRobot>& robots, const CoordinationSpec& weights,
                          double now);

}  // namespace fleet
