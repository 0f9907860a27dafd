#pragma once

// Prioritised coordination, the fallback for groups too large for the exact N-dimensional
// diagram (docs/design.md "Coordination diagram"): robots in priority order, each planned by the
// same D* over a two-dimensional diagram (its own progress against time) in which the robots
// planned before it move along their fixed profiles.

#include <vector>

#include "fleet/coordination/coordination_diagram.hpp"
#include "fleet/coordination/track.hpp"
#include "fleet/world/coordination_spec.hpp"

namespace fleet {

/// Prioritised coordination of a group: robots by descending priority (ties: lower robot id),
/// each searched against the fixed schedules of those before it; a robot that finds none is
/// moved to the front once and the group re-planned. J is the joint scheduleCost; `states`
/// stays empty; found is false when no order tried gives every robot a schedule.
VelocityProfile planPrioritisedProfile(const std::vector<RobotTrack>& tracks,
                                       const CoordinationSpec& weights, double dt);

}  // namespace fleet
