#pragma once

// One agent per robot: its own robot (own_robot.hpp: belief, D*, velocity layer), its view of
// the team (team_view.hpp: what it heard and what its rounds concluded), and the coordination
// protocol between them (propose, adopt). Agents share nothing but messages on the bus (and
// the memo of answers that are pure functions of those messages).

#include <cstddef>
#include <memory>
#include <vector>

#include "fleet/comms/message_bus.hpp"
#include "fleet/coordination/team_coordination.hpp"
#include "fleet/coordination/timed_path.hpp"
#include "fleet/coordination/track.hpp"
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

  /// Its own robot: id, mode, belief, planner, follower (command, settle), plan and paths.
  OwnRobot& robot() { return robot_; }
  /// Its own robot: id, mode, belief, planner, follower (command, settle), plan and paths.
  const OwnRobot& robot() const { return robot_; }
  /// Its view of the team: memos, what it heard (receive, others' paths, proposals) and what
  /// its rounds concluded (round(), adopted(), its group's tracks).
  TeamView& team() { return team_; }
  /// Its view of the team: memos, what it heard (receive, others' paths, proposals) and what
  /// its rounds concluded (round(), adopted(), its group's tracks).
  const TeamView& team() const { return team_; }

  // The protocol: what it does with both parts. A coordination round is
  // team().clearOwnMemos(), broadcastRemainingPath, team().receive, propose, sendProposal,
  // team().receive, adopt (again with `full` when team().round().wantsFullRound), rememberPlan.

  /// Plans from the start cell and broadcasts the timed path (seed steps 1-2).
  void planInitial(double time, MessageBus& bus);
  /// Senses at `position` and, if the world differs from its belief, calls MODIFY-COST on
  /// the changed cells, repairs its plan from where it is and broadcasts the new path.
  /// Returns true when it repaired.
  bool senseAndRepair(const WorldProbe& world, const Vec2& position, double time, MessageBus& bus);
  /// Coordination round 1: broadcasts its remaining path from `position` at `time`.
  void broadcastRemainingPath(const Vec2& position, double time, MessageBus& bus);
  /// Coordination round 2 (seed steps 2-5): from the paths it heard, splits the team (shared
  /// memo): its group's coordination diagram searched by D*, or, for a group waiting does not
  /// settle, a space-time team plan in its own priority order (the first `proposers` agents
  /// of the group). Touches only its own memory.
  /// `full` re-plans the whole team; otherwise, after repairs, only the robots that repaired
  /// are re-planned in space-time among the others' schedules, when that succeeds (else
  /// team().round().wantsFullRound after adopt(): run the round again with `full`).
  void propose(const Vec2& position, double time, const CoordinationSpec& weights,
               bool full = false);
  /// Broadcasts the proposal propose() made.
  void sendProposal(MessageBus& bus);
  /// Coordination round 3 (seed step 6): adopts the minimum-J proposal for its group (ties:
  /// lowest proposer id) and turns its halts into time intervals. Returns the adopted J
  /// (0 when alone).
  double adopt();
  /// After a round: remembers the plan it follows from `position` at `time` when the round
  /// re-coordinated it, to tell later whether it kept to it (a robot that fell behind its
  /// plan by more than the safety margin is re-coordinated with its group at the next round).
  void rememberPlan(const Vec2& position, double time) {
    if (team_.inScope()) robot_.rememberPlan(position, time);
  }
  /// A drop blocked the cell it stands in: it halts for good in mode Trapped (its body is
  /// inside an obstacle and cannot leave; the others plan around it).
  void trap();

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

  OwnRobot robot_;
  TeamView team_;
  CoordinationSpec coordination_;  // the world's coordination settings
  double pad_ = 0.0;               // seconds of slack around others' schedules (execution)
};

}  // namespace fleet
