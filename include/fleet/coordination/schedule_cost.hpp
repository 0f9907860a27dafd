#pragma once

// A joint schedule of a group given as each robot's halted steps: where every robot is at each
// step, and the schedule's J with the move-cost terms of the coordination diagram
// (move_cost.hpp), for groups of any size.

#include <vector>

#include "fleet/coordination/track.hpp"
#include "fleet/world/coordination_spec.hpp"

namespace fleet {

/// Index of one robot at every step of a schedule (one index per step while it moves, the
/// same index while it halts; the last entry is its arrival index).
std::vector<int> scheduleOf(int end, const std::vector<int>& haltedSteps);

/// J of a joint schedule given as each robot's halted steps (axis order = tracks order), move
/// by move with the terms of moveCost (move_cost.hpp); +infinity when two robots meet.
double scheduleCost(const std::vector<RobotTrack>& tracks, const CoordinationSpec& weights,
                    double dt, const std::vector<std::vector<int>>& haltedSteps);

}  // namespace fleet
