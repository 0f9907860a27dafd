#pragma once

// One agent per robot: its own belief map, its own D*, its own velocity layer, and what it
// heard from the others. Agents share nothing but messages on the bus.

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fleet/comms/message_bus.hpp"
#include "fleet/control/path_follower.hpp"
#include "fleet/coordination/collision_check.hpp"
#include "fleet/coordination/grid_fallback.hpp"
#include "fleet/coordination/local_round.hpp"
#include "fleet/coordination/spacetime_team.hpp"
#include "fleet/coordination/track.hpp"
#include "fleet/core/belief_map.hpp"
#include "fleet/core/grid.hpp"
#include "fleet/core/memo.hpp"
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

/// The waits-only team plan of strategy `velocity` (robots of groups without a profile parked).
struct VelocityPlan {
  std::vector<CollisionFinding> predicted;  ///< collisions if nobody waited
  TeamPlan plan;                            ///< planWithDeadlocksParked of every track
  std::vector<TeamGroup> blocked;           ///< the groups that had no profile
};

/// What the whole team's fallback is planned from, as the round's messages give it: every
/// movable robot, and the cells the robots' maps block (or robots halted for good stand in).
struct FallbackInputs {
  std::vector<FallbackRobot> robots;  ///< the movable robots, in track order
  Grid<std::uint8_t> others;          ///< cells some robot's map blocks or a halted robot holds
  Grid<std::uint8_t> blocked;         ///< those cells or the shared prior's
  std::string key;                    ///< the robots' bytes (for the plan's memo key)
};

/// Answers every agent computes from the same messages, computed once per round (a pure
/// function of its key: sharing it changes no result, only the work). Keys are exact: the
/// bytes of every input, or the identity of the immutable bus payloads the inputs are (one
/// payload is one content: agents that heard the same messages ask with the same key).
struct TeamMemos {
  SharedMemo<std::vector<RobotTrack>> tracks;  ///< every robot's track, from the round's paths
  SharedMemo<TeamSplit> splits;                ///< the waits-only plan and the space-time group
  SharedMemo<VelocityPlan> velocity;           ///< strategy velocity's team plan
  SharedMemo<FallbackPlan> fallbacks;          ///< the complete fallback for the whole team
  SharedMemo<FallbackInputs> fallbackInputs;   ///< what the fallback is planned from
  SharedMemo<TeamPlan> parked;    ///< the waits-only plan with a deadlocked group parked
  SharedMemo<LocalRound> locals;  ///< the scope of a round after repairs and its plan
  /// Forgets every answer (at the start of a round).
  void clear() {
    tracks.clear();
    splits.clear();
    velocity.clear();
    fallbacks.clear();
    fallbackInputs.clear();
    parked.clear();
    locals.clear();
  }
};

/// A proposal an agent heard for its group in the last round.
struct HeardProposal {
  int proposer = -1;                      ///< robot id of the proposer
  bool found = false;                     ///< it has a plan
  double performanceIndex = 0.0;          ///< its J
  PlanMethod method = PlanMethod::Alone;  ///< how it was made
  int ordersTried = 0;                    ///< priority orders its space-time search tried
};

/// One robot's planner, belief and velocity layer.
class RobotAgent {
 public:
  /// The agent of robot `id` of `world`, believing the prior map. `priors` (built from the
  /// same world) is shared by the agents of a run, so each holds only what it learnt; without
  /// it the agent builds its own.
  RobotAgent(int id, const WorldSpec& world, std::shared_ptr<const PriorMaps> priors = nullptr);

  /// Shares `memos` with the other agents of the run (they must outlive it).
  void setMemos(TeamMemos* memos) { memos_ = memos; }
  /// Robot id (index in WorldSpec::robots).
  int id() const { return id_; }
  /// Plans from the start cell and broadcasts the timed path (seed steps 1-2).
  void planInitial(double time, MessageBus& bus);
  /// Senses at `position` and, if the world differs from its belief, calls MODIFY-COST on
  /// the changed cells, repairs its plan from where it is and broadcasts the new path.
  /// Returns true when it repaired.
  bool senseAndRepair(const WorldProbe& world, const Vec2& position, double time, MessageBus& bus);
  /// Takes the messages delivered to it (other robots' paths and proposals).
  void receive(MessageBus& bus);
  /// Coordination round 1: broadcasts its remaining path from `position` at `time`.
  void broadcastRemainingPath(const Vec2& position, double time, MessageBus& bus);
  /// Coordination round 2 (seed steps 2-5): from the paths it heard, splits the team (shared
  /// memo): its group's coordination diagram searched by D*, or, for a group waiting does not
  /// settle, a space-time team plan in its own priority order (the first `proposers` agents
  /// of the group). Touches only its own memory.
  /// `full` re-plans the whole team; otherwise, after repairs, only the robots that repaired
  /// are re-planned in space-time among the others' schedules, when that succeeds.
  void propose(const Vec2& position, double time, const CoordinationSpec& weights,
               bool full = false);
  /// True after adopt() when the robots that repaired found no plan among the others'
  /// schedules: the round must be run again with `full` (every agent agrees).
  bool wantsFullRound() const { return wantsFullRound_; }
  /// Broadcasts the proposal propose() made.
  void sendProposal(MessageBus& bus);
  /// Coordination round 3 (seed step 6): adopts the minimum-J proposal for its group (ties:
  /// lowest proposer id) and turns its halts into time intervals. Returns the adopted J
  /// (0 when alone).
  double adopt();
  /// The velocity for the step from `time` to `time + dt` (cells/s): zero while a halt of the
  /// adopted profile covers `time`; once the path is done but the body is not at the goal
  /// (pushed, or held back by a contact), the velocity back to the goal at its speed.
  Vec2 command(const Vec2& position, double time, double dt);
  /// After a physics step: where the body is. It arrives (mode Arrived) only when its path is
  /// done and its centre is within kArrivalTolerance of its goal cell's centre.
  void settle(const Vec2& position);
  /// A drop blocked the cell it stands in: it halts for good in mode Trapped (its body is
  /// inside an obstacle and cannot leave; the others plan around it).
  void trap();
  /// Halt intervals (absolute seconds) of the adopted profile.
  const std::vector<std::pair<double, double>>& plannedHalts() const { return plannedHalts_; }
  /// The proposal it adopted last (empty group when it had nobody to coordinate with).
  const ProposalMessage& adopted() const { return adopted_ ? *adopted_ : kNoProposal; }
  /// The proposals it heard for its group in the last round (proposer order).
  const std::vector<HeardProposal>& heardProposals() const { return heard_; }
  /// Its own last proposal (for coordination.png/json).
  const ProposalMessage& ownProposal() const { return ownProposal_; }
  /// Collisions its last round predicted if nobody waited (times from that round's start).
  const std::vector<CollisionFinding>& predictedCollisions() const {
    return predicted_ ? *predicted_ : kNoFindings;
  }
  /// The tracks of its group in the last round, in group order (what the diagram was built of).
  std::vector<RobotTrack> groupTracks() const;
  /// True when its last round left it in a group without a profile, parked.
  bool deadlocked() const { return deadlocked_; }
  /// The group without a profile its last round left it in (empty unless deadlocked()).
  const std::vector<int>& blockedGroup() const { return blockedGroup_; }
  /// The robots its last round planned in space-time (ascending; empty if none).
  const std::vector<int>& spaceTimeGroup() const { return spacetimeGroup_; }
  /// True when its last round re-planned only the robots that repaired.
  bool replannedOnlyRepaired() const { return incremental_; }
  /// The robots its last round re-coordinated when that was not the whole team (those that
  /// repaired, or the groups that changed and those they met); nullptr for the whole team.
  const std::vector<int>* replannedRobots() const {
    if (incremental_) return &spacetimeGroup_;
    if (local_) return &local_->robots;
    return nullptr;
  }
  /// Every robot's track in its last round (its own remaining path and what it heard).
  const std::vector<RobotTrack>& roundTracks() const {
    return roundTracks_ ? *roundTracks_ : kNoTracks;
  }
  /// After a round: remembers the plan it follows from `position` at `time` when the round
  /// re-coordinated it, to tell later whether it kept to it (a robot that fell behind its
  /// plan by more than the safety margin is re-coordinated with its group at the next round).
  void rememberPlan(const Vec2& position, double time) {
    if (inScope()) lastPlan_ = scheduleFrom(position, time);
  }
  /// Its adopted plan from `position` at `time` as a schedule (halts included).
  TimedPath plannedSchedule(const Vec2& position, double time) const {
    return scheduleFrom(position, time);
  }

  /// Current mode.
  RobotMode mode() const { return mode_; }
  /// Starts a coordination round (forgets the answers of the last one it kept itself; a
  /// shared memo is cleared by its owner).
  void beginCoordination() { ownMemos_.clear(); }
  /// Every path it adopted, oldest first.
  const std::vector<PathRecord>& paths() const { return paths_; }
  /// Its belief map (1 = blocked): the shared prior plus the cells it sensed to differ.
  const BeliefMap& belief() const { return belief_; }
  /// The latest path each other robot broadcast, by sender id (the bus's shared payloads).
  const std::map<int, std::shared_ptr<const PathMessage>>& othersPaths() const {
    return othersPaths_;
  }
  /// Repairs made after sensed changes.
  int replans() const { return replans_; }
  /// The velocity layer (its progress along the current path).
  const PathFollower& follower() const { return follower_; }

 private:
  // Unreachable or Trapped: it will not move again
  bool stuckForGood() const {
    return mode_ == RobotMode::Unreachable || mode_ == RobotMode::Trapped;
  }
  // the mode once its path is done: Arrived only at the goal
  RobotMode doneMode() const { return atGoal_ ? RobotMode::Arrived : RobotMode::Moving; }
  // the cell it plans from (the one it is heading for, or the one it left when that is now
  // blocked) and the heading it enters it with
  std::pair<Cell, int> anchor(const Vec2& position) const;
  // the same for a space-time plan: the cell whose centre it stands on, else anchor()
  std::pair<Cell, int> spaceTimeAnchor(const Vec2& position) const;
  // waits-only proposal (the report's method) from a team plan
  void proposeWaitsOnly(const TeamPlan& plan, const std::vector<TeamGroup>& blocked,
                        const std::shared_ptr<const std::vector<RobotTrack>>& all, double time);
  // its plan from `time` on as a schedule (path at its speed, halts included)
  TimedPath scheduleFrom(const Vec2& position, double time) const;
  // after repairs: re-plans only the robots that repaired, among the others' schedules
  bool proposeRepaired(const std::vector<RobotTrack>& all, double time,
                       const CoordinationSpec& weights);
  // after repairs: re-coordinates only the groups that changed and those their plan meets
  // (planLocalRound, a memo); false when that is nobody or the whole team
  bool proposeLocal(const std::shared_ptr<const std::vector<RobotTrack>>& all, double time,
                    const CoordinationSpec& weights);
  // whether this round re-coordinates it
  bool inScope() const {
    return local_ == nullptr ||
           std::binary_search(local_->robots.begin(), local_->robots.end(), id_);
  }
  // space-time proposal for the group `spacetimeGroup_`
  void proposeSpaceTime(const std::vector<RobotTrack>& all, double time,
                        const CoordinationSpec& weights,
                        const std::vector<TimedPath>* keptSchedules = nullptr);
  // the whole team's fallback plan (memo), adopted when no space-time proposal was found
  void adoptFallback(const CoordinationSpec& weights);
  // the fallback's inputs from every robot's message (its own as it broadcast it): a memo
  std::shared_ptr<const FallbackInputs> fallbackInputs();
  // follows a schedule: its positions as the path, its halts as holds
  void followSchedule(const TimedPath& schedule, const char* reason);
  // the adopted waits-only profile of its group turned into halt intervals
  void adoptWaitsOnly(std::shared_ptr<const ProposalMessage> best);
  TeamMemos& memos() { return memos_ != nullptr ? *memos_ : ownMemos_; }
  // every robot's remaining path as a track, from the paths of this round (its own included,
  // as it broadcast it): a memo keyed by the payloads
  std::shared_ptr<const std::vector<RobotTrack>> tracks();
  // adopts a planned path: follower from `position`, record, broadcast
  // the path still ahead (just `position` once arrived or stuck)
  std::vector<Vec2> remaining(const Vec2& position) const;
  void followPath(const GridPlan& plan, const Vec2& position, double time, const char* reason,
                  MessageBus& bus);
  // a robot wider than a cell plans on its belief inflated by its footprint: the planner's
  // cells that changed with the belief's `changed` cells
  void updateFootprintCells(const std::vector<Cell>& changed);

  int id_;
  RobotSpec spec_;
  SensorSpec sensor_;
  BeliefMap belief_;  // the shared prior map and what it sensed to differ
  int reach_ = 0;     // cells its footprint reaches beyond its own (footprintReach)
  std::unique_ptr<GridPlanner> planner_;
  PathFollower follower_;
  RobotMode mode_ = RobotMode::Moving;
  bool atGoal_ = false;  // its centre was within kArrivalTolerance of the goal (settle())
  std::vector<PathRecord> paths_;
  std::map<int, std::shared_ptr<const PathMessage>> othersPaths_;
  // by proposer, from the current round (the bus's shared payloads)
  std::map<int, std::shared_ptr<const ProposalMessage>> proposals_;
  ProposalMessage ownProposal_;
  // its group's tracks of the last round: indices into the tracks they were taken from (the
  // round's, shared with every agent, or the round's with a group parked)
  std::shared_ptr<const std::vector<RobotTrack>> groupSource_;
  std::vector<std::size_t> groupIndex_;
  const RobotTrack& groupTrack(std::size_t k) const { return (*groupSource_)[groupIndex_[k]]; }
  // points groupSource_/groupIndex_ at the tracks of `group` among `all`
  void takeGroupTracks(const std::shared_ptr<const std::vector<RobotTrack>>& all,
                       const std::vector<int>& group);
  static inline const std::vector<CollisionFinding> kNoFindings{};
  static inline const std::vector<RobotTrack> kNoTracks{};
  std::shared_ptr<const std::vector<CollisionFinding>> predicted_;  // a memo's answer
  static inline const ProposalMessage kNoProposal{};
  std::shared_ptr<const ProposalMessage> adopted_;  // often a proposal the bus shares
  std::vector<std::pair<double, double>> plannedHalts_;
  int replans_ = 0;
  bool deadlocked_ = false;                 // in a blocked group, parked
  std::vector<int> blockedGroup_;           // that group (for the outputs)
  CoordinationSpec coordination_;           // the world's coordination settings
  double pad_ = 0.0;                        // seconds of slack around others' schedules (execution)
  TeamMemos* memos_ = nullptr;              // shared with the other agents of the run
  TeamMemos ownMemos_;                      // used when nobody shares
  std::shared_ptr<const TeamSplit> split_;  // this round's split of the team
  std::vector<int> spacetimeGroup_;         // robots planned in space-time this round
  std::shared_ptr<const std::vector<RobotTrack>> roundTracks_;  // every track this round
  std::shared_ptr<const PathMessage> ownPath_;  // its remaining path as broadcast this round
  // space-time execution: halt at `s` (cells along the path) until `until` (s)
  struct Hold {
    double s;
    double until;
  };
  std::vector<Hold> holds_;
  std::vector<HeardProposal> heard_;  // for the summary
  std::size_t nextHold_ = 0;
  bool onSchedule_ = false;          // following a space-time schedule (holds), not halt intervals
  bool repairedSinceRound_ = false;  // repaired its path since the last coordination round
  bool repairedNow_ = false;         // it had repaired when this round began
  bool incremental_ = false;         // this round re-plans only the robots that repaired
  bool wantsFullRound_ = false;      // the incremental round found no plan
  bool trappedSinceRound_ = false;   // trapped since the last coordination round
  std::shared_ptr<const LocalRound> local_;  // this round's scope when only groups re-plan
  TimedPath lastPlan_;  // the plan of the last round that re-coordinated it (rememberPlan)
};

}  // namespace fleet
