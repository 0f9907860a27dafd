#pragma once

// What one coordination round decided and why (coordination.json's `rounds[]`): when and why
// it ran, the collisions it predicted, the groups it planned and every robot's planned halts
// with the robots each halt yields to.

#include <string>
#include <vector>

#include "fleet/coordination/collision_check.hpp"
#include "fleet/coordination/group_coordination.hpp"
#include "fleet/coordination/plan_method.hpp"
#include "fleet/coordination/track.hpp"
#include "fleet/core/vec2.hpp"
#include "fleet/sim/agent.hpp"

namespace fleet {

/// A halt a round planned for a robot.
struct RoundHalt {
  double from = 0.0;  ///< simulated seconds
  double to = 0.0;    ///< simulated seconds
  Vec2 place;         ///< where it halts (cells)
  /// Robot ids it yields to: those whose adopted schedule overlaps (footprints with the
  /// safety margin, at some time from `from` on) the schedule this robot would have had
  /// without this halt (going on at once, the rest of its schedule, later halts included,
  /// brought forward by the halt's length) — the robots that pass first the region it waits
  /// to enter. A robot that goes after it is not listed: going earlier keeps it ahead of
  /// that one. Ascending.
  std::vector<int> yieldsTo;
};

/// One robot in a round.
struct RoundRobot {
  int robot = 0;                 ///< robot id
  bool replanned = false;        ///< this round planned it (else it kept an earlier plan)
  bool detour = false;           ///< its adopted space-time/fallback plan left its D* path
  bool deadlocked = false;       ///< the round left it halted in a deadlock
  std::vector<RoundHalt> halts;  ///< the halts its adopted plan holds from the round on
};

/// One group a round coordinated (two or more robots, or a group left without a plan).
struct RoundGroup {
  std::vector<int> robots;                               ///< member ids, ascending
  PlanMethod method = PlanMethod::Diagram;               ///< how its plan was made
  CoordinationMethod search = CoordinationMethod::None;  ///< the diagram's search
  bool found = false;                                    ///< a collision-free plan exists
  double performanceIndex = 0.0;                         ///< its J
  std::string reason;                                    ///< why (robots as {k})
  std::vector<int> reasonRobots;                         ///< ids the reason names
  int ordersTried = 0;                                   ///< space-time orders tried
  std::vector<HeardProposal> proposals;                  ///< every proposal received
  double startTime = 0.0;                                ///< step 0 of the profile (s)
  double stepSeconds = 0.0;                              ///< diagram step; 0: no diagram
  std::vector<std::vector<int>> haltedSteps;             ///< diagram moves each member halts
  std::vector<RobotTrack> tracks;                        ///< the diagram's tracks (members)
  /// True when the group has a coordination diagram to draw.
  bool hasDiagram() const { return found && stepSeconds > 0.0 && tracks.size() == robots.size(); }
};

/// Why a round ran.
enum class RoundTrigger {
  Start,    ///< t = 0: everyone planned
  Repair,   ///< robots repaired their D* paths after sensing a change
  Trapped,  ///< a drop trapped robots where they stood (they stand there for good)
};

/// Name of a trigger (`start`, `repair`, `trapped`).
const char* toString(RoundTrigger trigger);

/// One coordination round.
struct CoordinationRound {
  int index = 0;                               ///< 0 for the start, then 1, 2, ...
  double time = 0.0;                           ///< simulated seconds when it ran
  RoundTrigger trigger = RoundTrigger::Start;  ///< why it ran
  std::vector<int> repaired;                   ///< robots whose repair triggered it
  std::vector<int> unreachable;                ///< of those, robots that found no path
  std::vector<int> trapped;                    ///< robots trapped by a drop by then
  /// `team` when the whole team was planned, `repaired` when only the robots that repaired
  /// were re-planned among the others' schedules (the others kept their plans).
  std::string scope = "team";
  /// Collisions if nobody waited (times from `time`); in a `repaired` round, the pairs with a
  /// repaired robot.
  std::vector<CollisionFinding> collisions;
  std::vector<RoundGroup> groups;  ///< groups it planned, by lowest id
  std::vector<RoundRobot> robots;  ///< every robot, by id
  double performanceIndex = 0.0;   ///< the team's J after it
};

/// When what rounds[k] planned for `robot` stopped being followed: the time of the next round
/// that re-planned it (+infinity if none did).
double supersededAt(const std::vector<CoordinationRound>& rounds, std::size_t k, int robot);

}  // namespace fleet
