#pragma once

// What an agent knows and does about its own robot: its belief map, its D* planner, its
// velocity layer (path follower), the halts of the plan it follows and the paths it adopted.
// Nothing here knows about the other robots; the team view (team_view.hpp) holds that.

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fleet/comms/message_bus.hpp"
#include "fleet/control/path_follower.hpp"
#include "fleet/coordination/timed_path.hpp"
#include "fleet/core/belief_map.hpp"
#include "fleet/core/grid.hpp"
#include "fleet/core/vec2.hpp"
#include "fleet/planning/grid_planner.hpp"
#include "fleet/planning/prior_maps.hpp"
#include "fleet/sensing/sensor.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet {

/// What a robot is doing.
enum class RobotMode : std::uint8_t {
  Moving,       ///< following its path at its fixed speed
  Halted,       ///< stopped before its goal (waiting)
  Arrived,      ///< at its goal
  Unreachable,  ///< its goal cannot be reached on what it knows: halted for good
  Deadlocked,   ///< neither waiting nor a detour gets it past another robot: halted
  Trapped,      ///< a drop blocked the cell its centre is in: inside an obstacle, halted for good
};

/// How close (cells, Euclidean) a robot's centre must be to its goal cell's centre to arrive.
inline constexpr double kArrivalTolerance = 0.1;

/// Lower-case name of a mode as written in trace.csv (`moving`, `halted`, ...).
const char* toString(RobotMode mode);

/// A path an agent adopted, and why.
struct PathRecord {
  double time = 0.0;             ///< simulated seconds when it was made
  std::string reason;            ///< `initial`, `sensed`, `spacetime`, `waits` or `fallback`
  std::vector<Cell> cells;       ///< from the cell it planned from to the goal
  double cost = 0.0;             ///< D* cost of the path
  std::uint64_t expansions = 0;  ///< D* expansions spent making it
};

/// The timed path of `points` walked at `speed` from `startTime`: each waypoint's time is the
/// cumulative distance to it / speed (seed step 2). The one builder of broadcast paths.
std::vector<TimedWaypoint> timedWaypoints(const std::vector<Vec2>& points, double startTime,
                                          double speed);

/// A robot's own state: belief, D* planner, velocity layer, mode and the plan it follows.
class OwnRobot {
 public:
  /// Robot `id` of `world`, believing the prior map (`priors`, shared by the agents of a run;
  /// without it the robot builds its own).
  OwnRobot(int id, const WorldSpec& world, std::shared_ptr<const PriorMaps> priors = nullptr);

  /// Robot id (index in WorldSpec::robots).
  int id() const { return id_; }
  /// Its spec from the world (start, goal, speed, size, priority, sensor).
  const RobotSpec& spec() const { return spec_; }
  /// Current mode.
  RobotMode mode() const { return mode_; }
  /// Unreachable or Trapped: it will not move again.
  bool stuckForGood() const {
    return mode_ == RobotMode::Unreachable || mode_ == RobotMode::Trapped;
  }
  /// Its belief map (1 = blocked): the shared prior plus the cells it sensed to differ.
  const BeliefMap& belief() const { return belief_; }
  /// The velocity layer (its progress along the current path).
  const PathFollower& follower() const { return follower_; }
  /// Every path it adopted, oldest first.
  const std::vector<PathRecord>& paths() const { return paths_; }
  /// Repairs made after sensed changes.
  int replans() const { return replans_; }
  /// Halt intervals (absolute seconds) of the plan it follows.
  const std::vector<std::pair<double, double>>& plannedHalts() const { return plannedHalts_; }
  /// True while it follows a space-time schedule (halts tied to places), not halt intervals.
  bool onSchedule() const { return onSchedule_; }
  /// True when it had repaired its path when the current round began (beginRound()).
  bool repairedThisRound() const { return repairedNow_; }
  /// Its map and exact cost to go from its planner (immutable; shared with the messages).
  std::shared_ptr<const CostToGo> costToGo() { return planner_->costToGo(); }

  /// Plans from the start cell and follows the path (mode Unreachable when there is none).
  /// Returns the path's waypoints from its start (empty when unreachable).
  std::vector<Vec2> planInitial(double time);
  /// What senseAndRepair() did.
  struct Repair {
    bool repaired = false;   ///< its belief changed and it repaired (or gave up)
    std::vector<Vec2> path;  ///< the new path's waypoints from where it is (empty if none)
  };
  /// Senses at `position` and, if the world differs from its belief, calls MODIFY-COST on
  /// the changed cells and repairs its plan from where it is (Unreachable when that fails).
  Repair senseAndRepair(const WorldProbe& world, const Vec2& position, double time);
  /// Starts a coordination round: its remaining path from `position` at `time` as it
  /// broadcasts it (everything but its group); a repair or trap since the last round is
  /// this round's.
  PathMessage beginRound(const Vec2& position, double time);
  /// The cell a space-time plan starts it from (the one whose centre it stands on, else the
  /// one it is heading for) and the heading it enters it with.
  std::pair<Cell, int> spaceTimeAnchor(const Vec2& position) const;
  /// Its plan from `position` at `time` on as a schedule (path at its speed, halts included;
  /// times add up segment by segment, not as timedWaypoints' cumulative distance / speed).
  TimedPath scheduleFrom(const Vec2& position, double time) const;
  /// Remembers the plan it follows from `position` at `time`, to tell at the next round
  /// whether it fell behind it by more than the safety margin.
  void rememberPlan(const Vec2& position, double time) { lastPlan_ = scheduleFrom(position, time); }

  /// Follows a schedule: its positions as the path, its standstills as holds (a changed path
  /// is recorded with `reason`). A trapped robot ignores it.
  void followSchedule(const TimedPath& schedule, const char* reason);
  /// Keeps its path and halts in the intervals `halts` (absolute seconds).
  void followHalts(std::vector<std::pair<double, double>> halts);
  /// Parks it (mode Deadlocked) if it is moving or halted.
  void park();
  /// Leaves mode Deadlocked (moving again, or arrived when its path is done at the goal).
  void unpark();

  /// The velocity for the step from `time` to `time + dt` (cells/s): zero while a halt of its
  /// plan covers `time`; once the path is done but the body is not at the goal (pushed, or
  /// held back by a contact), the velocity back to the goal at its speed.
  Vec2 command(const Vec2& position, double time, double dt);
  /// After a physics step: where the body is. It arrives (mode Arrived) only when its path is
  /// done and its centre is within kArrivalTolerance of its goal cell's centre.
  void settle(const Vec2& position);
  /// A drop blocked the cell it stands in: it halts for good in mode Trapped.
  void trap();

 private:
  // the mode once its path is done: Arrived only at the goal
  RobotMode doneMode() const { return atGoal_ ? RobotMode::Arrived : RobotMode::Moving; }
  // the cell it plans from (the one it is heading for, or the one it left when that is now
  // blocked) and the heading it enters it with
  std::pair<Cell, int> anchor(const Vec2& position) const;
  // the path still ahead (just `position` once arrived or stuck)
  std::vector<Vec2> remaining(const Vec2& position) const;
  // adopts a planned path: follower from `position`, record; returns its waypoints
  std::vector<Vec2> followPath(const GridPlan& plan, const Vec2& position, double time,
                               const char* reason);
  // a robot wider than a cell plans on its belief inflated by its footprint: the planner's
  // cells that changed with the belief's `changed` cells
  void updateFootprintCells(const std::vector<Cell>& changed);

  int id_;
  RobotSpec spec_;
  SensorSpec sensor_;
  CoordinationSpec::Strategy strategy_;  // the world's coordination strategy
  double safetyMargin_;                  // the world's safety margin (cells)
  BeliefMap belief_;                     // the shared prior map and what it sensed to differ
  int reach_ = 0;                        // cells its footprint reaches beyond its own
  std::unique_ptr<GridPlanner> planner_;
  PathFollower follower_;
  RobotMode mode_ = RobotMode::Moving;
  bool atGoal_ = false;  // its centre was within kArrivalTolerance of the goal (settle())
  std::vector<PathRecord> paths_;
  int replans_ = 0;
  std::vector<std::pair<double, double>> plannedHalts_;
  // space-time execution: halt at `s` (cells along the path) until `until` (s)
  struct Hold {
    double s;
    double until;
  };
  std::vector<Hold> holds_;
  std::size_t nextHold_ = 0;
  bool onSchedule_ = false;          // following a space-time schedule (holds), not halt intervals
  bool repairedSinceRound_ = false;  // repaired its path since the last coordination round
  bool repairedNow_ = false;         // it had repaired when this round began
  bool trappedSinceRound_ = false;   // trapped since the last coordination round
  TimedPath lastPlan_;  // the plan of the last round that re-coordinated it (rememberPlan)
};

}  // namespace fleet
