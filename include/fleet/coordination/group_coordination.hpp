#pragma once

// Coordinating one conflict group by waiting (docs/design.md "Coordination diagram"): the
// exact N-dimensional diagram when the group is small enough and its search ends in time,
// prioritised coordination (prioritised.hpp) otherwise; and why the fallback was taken.

#include <string>
#include <vector>

#include "fleet/coordination/coordination_diagram.hpp"
#include "fleet/coordination/track.hpp"
#include "fleet/world/coordination_spec.hpp"

namespace fleet {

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
