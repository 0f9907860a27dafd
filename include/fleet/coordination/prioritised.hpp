#pragma once

// Prioritised coordination, the fallback for groups too large for the exact N-dimensional
// diagram (docs/design.md "Coordination diagram"): robots in priority order, each planned by the
// same D* over a two-dimensional diagram (its own progress against time) in which the robots
// planned before it move along their fixed profiles. And the cost of any joint schedule,
// with the exact diagram's move-cost terms, for groups of any size.

#include <string>
#include <vector>

#include "fleet/coordination/coordination_diagram.hpp"
#include "fleet/coordination/track.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet {

/// Index of one robot at every step of a schedule (one index per step while it moves, the
/// same index while it halts; the last entry is its arrival index).
std::vector<int> scheduleOf(int end, const std::vector<int>& haltedSteps);

/// J of a joint schedule given as each robot's halted steps (axis order = tracks order), move
/// by move with the terms of moveCost (move_cost.hpp); +infinity when two robots meet.
double scheduleCost(const std::vector<RobotTrack>& tracks, const CoordinationSpec& weights,
                    double dt, const std::vector<std::vector<int>>& haltedSteps);

/// Prioritised coordination of a group: robots by descending priority (ties: lower robot id),
/// each searched against the fixed schedules of those before it; a robot that finds none is
/// moved to the front once and the group re-planned. J is the joint scheduleCost; `states`
/// stays empty; found is false when no order tried gives every robot a schedule.
VelocityProfile planPrioritisedProfile(const std::vector<RobotTrack>& tracks,
                                       const CoordinationSpec& weights, double dt);

/// How a group's profile was made.
enum class CoordinationMethod {
  None,         ///< a group of one: nothing to coordinate
  Exact,        ///< the N-dimensional diagram searched by Focussed D*
  Prioritised,  ///< one robot at a time against the fixed profiles of the others
};

/// Name of a method (`none`, `exact`, `prioritised`).
const char* toString(CoordinationMethod method);

/// A group's profile and how it was made.
struct GroupProfile {
  VelocityProfile profile;                               ///< halted steps and J
  CoordinationMethod method = CoordinationMethod::None;  ///< which search produced it
  std::string reason;  ///< why the fallback was taken (empty for exact); {k} = reasonRobots[k]
  std::vector<int> reasonRobots;  ///< robot ids the reason names
};

/// Coordinates a group: the exact diagram when it has at most weights.maxExactRobots robots
/// and the search ends within weights.maxExpansions expansions, prioritised otherwise.
GroupProfile coordinateGroup(const std::vector<RobotTrack>& tracks, const CoordinationSpec& weights,
                             double dt);

}  // namespace fleet
