#pragma once

// One agent per robot: its own robot (own_robot.hpp: belief, D*, velocity layer), its view of
// the team (team_view.hpp: what it heard and what its rounds concluded), and the coordination
// protocol between them (propose, adopt). Agents share nothing but messages on the bus (and
// the memo of answers that are pure functions of those messages).

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "fleet/comms/message_bus.hpp"
#include "fleet/control/path_follower.hpp"
#include "fleet/coordination/collision_check.hpp"
#include "fleet/coordination/spacetime_team.hpp"
#include "fleet/coordination/track.hpp"
#include "fleet/core/belief_map.hpp"
#include "fleet/core/vec2.hpp"
#include "fleet/planning/prior_maps.hpp"
#include "fleet/sensing/sensor.hpp"
#include "fleet/sim/own_robot.hpp"
#include "fleet/sim/team_memos.hpp"
#include "fleet/sim/team_view.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet {

/// One robot's agent: its own robot and its view of the team, and the coordination rounds
/// that turn what it heard into the plan its robot follows.
class RobotAgent {
 public:
  /// The agent of robot `id` of `world`, believing the prior map. `priors` (built from the
  /// same world) is shared by the agents of a run, so each holds only what it learnt; without
  /// it the agent builds its own.
  RobotAgent(int id, const WorldSpec& world, std::shared_ptr<const PriorMaps> priors = nullptr);

  /// Shares `memos` with the other agents of the run (they must outlive it).
  void setMemos(TeamMemos* memos) { team_.setMemos(memos); }
  /// Robot id (index in WorldSpec::robots).
  int id() const { return robot_.id(); }
  /// Plans from the start cell and broadcasts the timed path (seed steps 1-2).
  void planInitial(double time, MessageBus& bus);
  /// Senses at `position` and, if the world differs from its belief, calls MODIFY-COST on
  /// the changed cells, repairs its plan from where it is and broadcasts the new path.
  /// Returns true when it repaired.
  bool senseAndRepair(const WorldProbe& world, const Vec2& position, double time, MessageBus& bus);
  /// Takes the messages delivered to it (other robots' paths and proposals).
  void receive(MessageBus& bus) { team_.receive(bus); }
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
  bool wantsFullRound() const { return team_.round().wantsFullRound; }
  /// Broadcasts the proposal propose() made.
  void sendProposal(MessageBus& bus);
  /// Coordination round 3 (seed step 6): adopts the minimum-J proposal for its group (ties:
  /// lowest proposer id) and turns its halts into time intervals. Returns the adopted J
  /// (0 when alone).
  double adopt();
  /// The velocity for the step from `time` to `time + dt` (cells/s): zero while a halt of the
  /// adopted profile covers `time`; once the path is done but the body is not at the goal
  /// (pushed, or held back by a contact), the velocity back to the goal at its speed.
  Vec2 command(const Vec2& position, double time, double dt) {
    return robot_.command(position, time, dt);
  }
  /// After a physics step: where the body is. It arrives (mode Arrived) only when its path is
  /// done and its centre is within kArrivalTolerance of its goal cell's centre.
  void settle(const Vec2& position) { robot_.settle(position); }
  /// A drop blocked the cell it stands in: it halts for good in mode Trapped (its body is
  /// inside an obstacle and cannot leave; the others plan around it).
  void trap();
  /// Halt intervals (absolute seconds) of the adopted profile.
  const std::vector<std::pair<double, double>>& plannedHalts() const {
    return robot_.plannedHalts();
  }
  /// The proposal it adopted last (empty group when it had nobody to coordinate with).
  const ProposalMessage& adopted() const {
    return team_.round().adopted ? *team_.round().adopted : kNoProposal;
  }
  /// The proposals it heard for its group in the last round (proposer order).
  const std::vector<HeardProposal>& heardProposals() const { return team_.heardProposals(); }
  /// Its own last proposal (for coordination.png/json).
  const ProposalMessage& ownProposal() const { return team_.ownProposal(); }
  /// Collisions its last round predicted if nobody waited (times from that round's start).
  const std::vector<CollisionFinding>& predictedCollisions() const {
    return team_.round().predicted ? *team_.round().predicted : kNoFindings;
  }
  /// The tracks of its group in the last round, in group order (what the diagram was built of).
  std::vector<RobotTrack> groupTracks() const { return team_.groupTracks(); }
  /// True when its last round left it in a group without a profile, parked.
  bool deadlocked() const { return team_.round().deadlocked; }
  /// The group without a profile its last round left it in (empty unless deadlocked()).
  const std::vector<int>& blockedGroup() const { return team_.round().blockedGroup; }
  /// The robots its last round planned in space-time (ascending; empty if none).
  const std::vector<int>& spaceTimeGroup() const { return team_.round().spaceTimeGroup; }
  /// True when its last round re-planned only the robots that repaired.
  bool replannedOnlyRepaired() const { return team_.round().onlyRepaired; }
  /// The robots its last round re-coordinated when that was not the whole team (those that
  /// repaired, or the groups that changed and those they met); nullptr for the whole team.
  const std::vector<int>* replannedRobots() const {
    if (team_.round().onlyRepaired) return &team_.round().spaceTimeGroup;
    if (team_.round().local) return &team_.round().local->robots;
    return nullptr;
  }
  /// Every robot's track in its last round (its own remaining path and what it heard).
  const std::vector<RobotTrack>& roundTracks() const {
    return team_.round().tracks ? *team_.round().tracks : kNoTracks;
  }
  /// After a round: remembers the plan it follows from `position` at `time` when the round
  /// re-coordinated it, to tell later whether it kept to it (a robot that fell behind its
  /// plan by more than the safety margin is re-coordinated with its group at the next round).
  void rememberPlan(const Vec2& position, double time) {
    if (team_.inScope()) robot_.rememberPlan(position, time);
  }
  /// Its adopted plan from `position` at `time` as a schedule (halts included).
  TimedPath plannedSchedule(const Vec2& position, double time) const {
    return robot_.scheduleFrom(position, time);
  }

  /// Current mode.
  RobotMode mode() const { return robot_.mode(); }
  /// Starts a coordination round (forgets the answers of the last one it kept itself; a
  /// shared memo is cleared by its owner).
  void beginCoordination() { team_.clearOwnMemos(); }
  /// Every path it adopted, oldest first.
  const std::vector<PathRecord>& paths() const { return robot_.paths(); }
  /// Its belief map (1 = blocked): the shared prior plus the cells it sensed to differ.
  const BeliefMap& belief() const { return robot_.belief(); }
  /// The latest path each other robot broadcast, by sender id (the bus's shared payloads).
  const std::map<int, std::shared_ptr<const PathMessage>>& othersPaths() const {
    return team_.othersPaths();
  }
  /// Repairs made after sensed changes.
  int replans() const { return robot_.replans(); }
  /// The velocity layer (its progress along the current path).
  const PathFollower& follower() const { return robot_.follower(); }
  /// Its own robot (belief, planner, follower, plan).
  const OwnRobot& robot() const { return robot_; }
  /// Its view of the team (what it heard, what its rounds concluded).
  const TeamView& team() const { return team_; }

 private:
  // broadcasts a path it adopted from its planner (`waypoints` from where it is)
  void broadcastAdopted(const std::vector<Vec2>& waypoints, double time, MessageBus& bus);
  // waits-only proposal (the report's method) from a team plan
  void proposeWaitsOnly(const TeamPlan& plan, const std::vector<TeamGroup>& blocked,
                        const std::shared_ptr<const std::vector<RobotTrack>>& all, double time);
  // after repairs: re-plans only the robots that repaired, among the others' schedules
  bool proposeRepaired(const std::vector<RobotTrack>& all, double time,
                       const CoordinationSpec& weights);
  // after repairs: re-coordinates only the groups that changed and those their plan meets
  // (planLocalRound, a memo); false when that is nobody or the whole team
  bool proposeLocal(const std::shared_ptr<const std::vector<RobotTrack>>& all, double time,
                    const CoordinationSpec& weights);
  // space-time proposal for the round's space-time group
  void proposeSpaceTime(const std::vector<RobotTrack>& all, double time,
                        const CoordinationSpec& weights,
                        const std::vector<TimedPath>* keptSchedules = nullptr);
  // follows the schedule of `proposal` for it (a space-time or fallback plan)
  void followScheduleOf(std::shared_ptr<const ProposalMessage> proposal, std::size_t k,
                        const char* reason);
  // the whole team's fallback plan (memo), adopted when no space-time proposal was found
  void adoptFallback(const CoordinationSpec& weights);
  // the fallback's inputs from every robot's message (its own as it broadcast it): a memo
  std::shared_ptr<const FallbackInputs> fallbackInputs();
  // the adopted waits-only profile of its group turned into halt intervals
  void adoptWaitsOnly(std::shared_ptr<const ProposalMessage> best);

  static inline const std::vector<CollisionFinding> kNoFindings{};
  static inline const std::vector<RobotTrack> kNoTracks{};
  static inline const ProposalMessage kNoProposal{};
  OwnRobot robot_;
  TeamView team_;
  CoordinationSpec coordination_;  // the world's coordination settings
  double pad_ = 0.0;               // seconds of slack around others' schedules (execution)
};

}  // namespace fleet
