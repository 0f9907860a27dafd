#pragma once

// A team planned in space-time by prioritised planning (cf. M. Čáp, P. Novák, A. Kleiner and
// M. Selecký, "Prioritized Planning Algorithms for Trajectory Coordination of Multiple Mobile
// Robots", IEEE T-ASE 2015): robots in an order, each planned by SIPP against the fixed
// schedules and the plans of the robots before it. A robot that finds no plan moves ahead of
// the robots that blocked it and the order is retried, within a budget of orders.

#include <memory>
#include <string>
#include <vector>

#include "fleet/coordination/spacetime_planner.hpp"
#include "fleet/coordination/team_coordination.hpp"
#include "fleet/coordination/timed_path.hpp"
#include "fleet/coordination/track.hpp"
#include "fleet/world/coordination_spec.hpp"

namespace fleet {

/// One robot to plan in space-time.
struct SpaceTimeRobot {
  int robot = 0;                          ///< robot id
  std::shared_ptr<const CostToGo> model;  ///< its graph and cost to go
  Vec2 position;                          ///< where it is now
  Cell anchor;                            ///< the cell it plans from
  int heading = GridGraph::kNoHeading;    ///< heading it enters the anchor with
  double speed = 1.0;                     ///< cells/s
  double size = 0.8;                      ///< footprint side (cells)
  double priority = 1.0;                  ///< importance
};

/// Settings of a team search.
struct SpaceTimeTeamOptions {
  double startTime = 0.0;                ///< seconds (every robot's plan starts here)
  double margin = 0.1;                   ///< safety margin (cells)
  double pad = 0.0;                      ///< seconds of slack around every unsafe interval
  int maxOrders = 8;                     ///< orders tried before giving up
  std::uint64_t maxExpansions = 200000;  ///< SIPP budget per robot and order
  double startHold = 0.0;  ///< seconds a robot not planned yet is assumed to stand still
};

/// A team plan in space-time.
struct SpaceTimeTeamPlan {
  bool found = false;            ///< every robot has a plan
  std::vector<TimedPath> paths;  ///< per robot, in the input order (when found)
  std::vector<int> order;        ///< robot ids in the order that succeeded (or the last tried)
  int ordersTried = 0;           ///< orders searched
  std::uint64_t expansions = 0;  ///< SIPP expansions, all orders
  int failedRobot = -1;          ///< robot id that found no plan in the last order tried
  std::string reason;            ///< why not found (else empty)
};

/// Plans `robots` in the given order (indices into robots) among `fixed` schedules on a
/// width x height grid.
SpaceTimeTeamPlan planTeamSpaceTime(const std::vector<SpaceTimeRobot>& robots,
                                    const std::vector<TimedPath>& fixed, std::vector<int> order,
                                    int width, int height, const SpaceTimeTeamOptions& options);

/// The default order (indices into robots): priority descending, then the shortest cost to
/// go first, then robot id.
std::vector<int> priorityOrder(const std::vector<SpaceTimeRobot>& robots);

/// A different deterministic order per seed: as priorityOrder, with each cost to go stretched
/// by a random factor in [1, 1.5) from a generator seeded with `seed` (0 gives priorityOrder).
std::vector<int> shuffledOrder(const std::vector<SpaceTimeRobot>& robots, unsigned seed);

/// How a team is planned in one round: the waits-only team plan, and the robots of the groups
/// it does not settle, which are planned in space-time instead.
struct TeamSplit {
  TeamPlan diagram;            ///< coordinateTeam of every track
  std::vector<int> spacetime;  ///< robot ids (ascending) to plan in space-time
  bool diagramFound = false;   ///< every group of `spacetime` has a waits-only profile too
};

/// Splits a team: with strategy `combined`, groups the exact diagram settles within the wait
/// bound keep it, the others (no profile, a prioritised diagram, or waits stretching the
/// group's makespan by more than wait_bound) go to space-time; `detour` sends every group of
/// two or more; `velocity` none. Robots listed in `immovable` are never planned.
TeamSplit splitTeam(const std::vector<RobotTrack>& tracks, const CoordinationSpec& weights,
                    const std::vector<int>& immovable, GroupCache* cache = nullptr);

/// The schedule of a robot that walks `track` from startTime, halting in the diagram steps
/// (of dt seconds) listed in haltedSteps.
TimedPath timedPathOf(const RobotTrack& track, const std::vector<int>& haltedSteps,
                      double startTime, double dt);

/// J of space-time schedules with the coordination weights: per robot, distance x length +
/// (idle + giveway x priority) x halted seconds; `priorities` in paths order.
double scheduleCostOf(const std::vector<TimedPath>& paths, const std::vector<double>& priorities,
                      const CoordinationSpec& weights);

}  // namespace fleet
