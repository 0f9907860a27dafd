#pragma once

// What a run produced, as written to summary.json (docs/outputs.md).

#include <optional>
#include <string>
#include <vector>

namespace fleet {

/// A time interval during which a robot halted although it had not reached its goal.
struct HaltInterval {
  double from = 0.0;  ///< simulated seconds
  double to = 0.0;    ///< simulated seconds
};

/// One robot's outcome.
struct RobotSummary {
  std::string name;                   ///< robot name
  bool reachedGoal = false;           ///< true if it arrived
  bool unreachable = false;           ///< true if its goal became unreachable (it halted)
  bool deadlocked = false;            ///< true if it ended halted in a deadlock
  bool trapped = false;               ///< true if a drop blocked the cell it stood in (halted)
  std::optional<double> arrivalTime;  ///< seconds; empty (null) if it never arrived
  double pathLength = 0.0;            ///< cells actually travelled
  double idleTime = 0.0;              ///< seconds halted before arriving
  int replans = 0;                    ///< D* repairs after sensed changes
  int detours = 0;  ///< coordination rounds whose adopted plan took it off its own path
  std::vector<HaltInterval> halts;  ///< when it halted
  /// Whom its halts yield to, in order of first appearance: over every round, each halt
  /// that began before a later round re-planned it, the robots that pass first the region it
  /// waits to enter (RoundHalt::yieldsTo).
  std::vector<std::string> waitsFor;
};

/// One coordinated group of the latest coordination round.
/// A proposal a group received, as the summary reports it.
struct ProposalSummary {
  std::string proposer;           ///< robot name
  bool found = false;             ///< it had a plan
  double performanceIndex = 0.0;  ///< its J
  std::string method;             ///< diagram | spacetime
  int ordersTried = 0;            ///< priority orders its space-time search tried
};

/// One coordinated group of a round, as adopted.
struct GroupSummary {
  std::vector<std::string> robots;         ///< member names, by id
  std::string method;                      ///< diagram | spacetime | fallback
  std::string search;                      ///< for diagram: exact | prioritised (else empty)
  std::string reason;                      ///< why the exact diagram was not enough (may be empty)
  bool found = false;                      ///< a collision-free plan was adopted
  double performanceIndex = 0.0;           ///< the group's J
  int ordersTried = 0;                     ///< orders the adopted space-time proposal tried
  std::vector<ProposalSummary> proposals;  ///< every proposal received for the group
};

/// The outcome of a run.
struct RunSummary {
  std::string world;              ///< world name
  std::string status = "ok";      ///< ok | timeout | unreachable | trapped | deadlock
  double time = 0.0;              ///< simulated seconds at the end
  double makespan = 0.0;          ///< latest arrival time (seconds)
  int robotRobotContacts = 0;     ///< Box2D begin-contacts between robots
  int robotObstacleContacts = 0;  ///< Box2D begin-contacts between robots and obstacles
  double performanceIndex = 0.0;  ///< J of the adopted coordination (0 without)
  int framesWritten = 0;          ///< PNG frames written
  int coordinationRounds = 0;     ///< times the team coordinated (t = 0 and after repairs)
  /// The groups whose plans some robot follows after the latest round: two or more robots,
  /// a robot re-planned alone in space-time after its repair, or a group left without a plan
  /// (`found` false and the reason)
  std::vector<GroupSummary> groups;
  std::vector<std::string> deadlocked;  ///< robots halted in a deadlock (latest round)
  std::string deadlockReason;           ///< why (the first deadlocked robot's group)
  std::vector<RobotSummary> robots;     ///< in robot id order
};

/// One expectation that did not hold.
struct ExpectationFailure {
  std::string what;      ///< e.g. `makespan` or `robots.Jay.replans`
  std::string expected;  ///< e.g. `<= 40`
  std::string got;       ///< e.g. `41.25`
};

/// `text` with each `{k}` replaced by the name of robot ids[k] (coordination names robots
/// by id; outputs by name).
std::string withRobotNames(const std::string& text, const std::vector<int>& ids,
                           const std::vector<std::string>& names);

}  // namespace fleet
