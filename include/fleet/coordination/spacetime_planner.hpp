#pragma once

// One robot among fixed schedules, planned in space-time: Safe Interval Path Planning
// (M. Phillips and M. Likhachev, "SIPP: Safe Interval Path Planning for Dynamic
// Environments", ICRA 2011) on the robot's own grid graph (8-connected, no corner cutting, its
// cost function, headings when the turn weight is on), in continuous time. A state is (graph
// state, safe interval of its cell); actions are "move to a neighbour at the fixed speed" and
// "halt for any duration". The collision predicate is the reservation table's (square
// footprints plus the safety margin, the collision check's own). The heuristic is the robot's
// exact D* cost to go, consistent, so the first goal state taken from OPEN is optimal.
//
// Cost: the grid arc costs of the moves plus `waitCost` per second halted. With the default
// weights (distance only) and waitCost = distance weight x speed, the cost is proportional to
// the arrival time, and the plan is the earliest arrival.

#include <cstdint>
#include <memory>

#include "fleet/coordination/reservation_table.hpp"
#include "fleet/coordination/timed_path.hpp"
#include "fleet/planning/grid_planner.hpp"

namespace fleet {

/// One space-time query.
struct SpaceTimeQuery {
  int robot = 0;                         ///< robot id (written into the path)
  const CostToGo* model = nullptr;       ///< its graph and cost to go (required)
  Vec2 position;                         ///< where it is at startTime (cells)
  Cell anchor;                           ///< the cell it plans from (reached first, straight)
  int heading = GridGraph::kNoHeading;   ///< heading it enters `anchor` with
  double startTime = 0.0;                ///< seconds
  double speed = 1.0;                    ///< cells/s, > 0
  double size = 0.8;                     ///< footprint side (cells)
  double waitCost = 1.0;                 ///< cost per second halted
  std::uint64_t maxExpansions = 200000;  ///< search budget
};

/// The answer.
struct SpaceTimePlan {
  bool found = false;            ///< a collision-free plan that ends parked on the goal
  bool limitReached = false;     ///< the budget ran out first
  TimedPath path;                ///< from `position` at startTime to the goal
  double cost = 0.0;             ///< arc costs + waitCost x halted seconds
  std::uint64_t expansions = 0;  ///< states taken from OPEN
};

/// Plans `query` against the schedules in `table` (which must not hold the robot itself).
SpaceTimePlan planSpaceTime(const SpaceTimeQuery& query, const ReservationTable& table);

}  // namespace fleet
