#pragma once

// What an agent knows of the rest of its team: the paths and proposals it heard on the bus,
// the answers it shares with the other agents (team_memos.hpp), and what its coordination
// rounds concluded (its group, the split of the team, the proposal it follows). Nothing here
// knows its own robot's belief, planner or follower (own_robot.hpp).

#include <algorithm>
#include <cstddef>
#include <map>
#include <memory>
#include <vector>

#include "fleet/comms/message_bus.hpp"
#include "fleet/coordination/collision_check.hpp"
#include "fleet/coordination/local_round.hpp"
#include "fleet/coordination/plan_method.hpp"
#include "fleet/coordination/spacetime_team.hpp"
#include "fleet/coordination/track.hpp"
#include "fleet/sim/team_memos.hpp"

namespace fleet {

/// A proposal an agent heard for its group in the last round.
struct HeardProposal {
  int proposer = -1;                      ///< robot id of the proposer
  bool found = false;                     ///< it has a plan
  double performanceIndex = 0.0;          ///< its J
  PlanMethod method = PlanMethod::Alone;  ///< how it was made
  int ordersTried = 0;                    ///< priority orders its space-time search tried
};

/// What an agent's coordination rounds concluded: the last round's answers (forgotten when a
/// round begins) and its standing in the team (kept until a round changes it).
struct RoundConclusion {
  /// Every robot's track in the last round (its own remaining path and what it heard).
  std::shared_ptr<const std::vector<RobotTrack>> tracks;
  /// The last round's split of the team (waits-only plan and space-time group).
  std::shared_ptr<const TeamSplit> split;
  /// The robots the last round planned in space-time (ascending; empty if none).
  std::vector<int> spaceTimeGroup;
  /// The last round re-planned only the robots that repaired.
  bool onlyRepaired = false;
  /// The robots that repaired found no plan among the others' schedules: the round must be
  /// run again for the whole team.
  bool wantsFullRound = false;
  /// The last round's scope when only the groups that changed re-planned (else null).
  std::shared_ptr<const LocalRound> local;
  /// Collisions the last round predicted if nobody waited (a memo's answer; may be null).
  std::shared_ptr<const std::vector<CollisionFinding>> predicted;
  /// The proposal it follows (null before its first round; often a payload the bus shares).
  std::shared_ptr<const ProposalMessage> adopted;
  /// In a group without a profile, parked.
  bool deadlocked = false;
  /// That group (for the outputs).
  std::vector<int> blockedGroup;

  /// Forgets the last round's answers but its tracks, which the next round replaces (its
  /// standing: adopted, deadlocked, blockedGroup stays).
  void forgetRound() {
    split.reset();
    spaceTimeGroup.clear();
    onlyRepaired = false;
    wantsFullRound = false;
    local.reset();
    predicted.reset();
  }
};

/// One agent's view of its team: the messages it heard and what its rounds concluded.
class TeamView {
 public:
  /// The view of robot `self` (nothing heard yet).
  explicit TeamView(int self) : self_(self) {}

  /// Shares `memos` with the other agents of the run (they must outlive it).
  void setMemos(TeamMemos* memos) { memos_ = memos; }
  /// The answers it shares with the other agents, or its own when nobody shares.
  TeamMemos& memos() { return memos_ != nullptr ? *memos_ : ownMemos_; }
  /// Forgets the answers it kept itself (a shared memo is cleared by its owner).
  void clearOwnMemos() { ownMemos_.clear(); }

  /// Takes the messages delivered to it: the latest path of each other robot and the
  /// proposals of the current round, by sender.
  void receive(MessageBus& bus);
  /// Keeps its own remaining path as the bus shares it (`sent` holds a PathMessage).
  void keepOwnPath(const std::shared_ptr<const MessageBody>& sent);
  /// The latest path each other robot broadcast, by sender id (the bus's shared payloads).
  const std::map<int, std::shared_ptr<const PathMessage>>& othersPaths() const {
    return othersPaths_;
  }
  /// The path `robot` broadcast this round: its own (keepOwnPath) or another's.
  const PathMessage& pathOf(int robot) const {
    return robot == self_ ? *ownPath_ : *othersPaths_.at(robot);
  }
  /// Every robot's remaining path as a track, in robot order, from this round's paths (its
  /// own as it broadcast it): a memo keyed by the identity of those payloads.
  std::shared_ptr<const std::vector<RobotTrack>> tracks();

  /// Forgets the proposals of the last round.
  void clearProposals() { proposals_.clear(); }
  /// Keeps its own proposal (for adopt and the outputs) among those of the round.
  void keepOwnProposal(const ProposalMessage& proposal);
  /// Its own last proposal.
  const ProposalMessage& ownProposal() const { return ownProposal_; }
  /// The found proposal of minimum J for `group` this round (ties: the lowest proposer id),
  /// or null when there is none.
  std::shared_ptr<const ProposalMessage> bestProposal(const std::vector<int>& group) const;
  /// Notes the proposals heard for its own group (of two or more) this round, in proposer
  /// order (heardProposals()).
  void noteHeardProposals();
  /// The proposals it heard for its group in the last round (proposer order).
  const std::vector<HeardProposal>& heardProposals() const { return heard_; }

  /// Points its group's tracks at those of `group` among `all` (kept shared, not copied).
  void takeGroupTracks(const std::shared_ptr<const std::vector<RobotTrack>>& all,
                       const std::vector<int>& group);
  /// Forgets its group's tracks (it is alone).
  void clearGroupTracks() { groupIndex_.clear(); }
  /// The k-th track of its group (takeGroupTracks order).
  const RobotTrack& groupTrack(std::size_t k) const { return (*groupSource_)[groupIndex_[k]]; }
  /// The tracks of its group in the last round, in group order.
  std::vector<RobotTrack> groupTracks() const;

  /// What its rounds concluded.
  RoundConclusion& round() { return round_; }
  /// What its rounds concluded.
  const RoundConclusion& round() const { return round_; }
  /// Whether the last round re-coordinates it (every round does but one limited to the
  /// groups that changed).
  bool inScope() const {
    return round_.local == nullptr ||
           std::binary_search(round_.local->robots.begin(), round_.local->robots.end(), self_);
  }
  /// True when it is in the last round's space-time group.
  bool inSpaceTimeGroup() const {
    return std::find(round_.spaceTimeGroup.begin(), round_.spaceTimeGroup.end(), self_) !=
           round_.spaceTimeGroup.end();
  }
  /// The proposal it adopted last (empty group when it had nobody to coordinate with).
  const ProposalMessage& adopted() const { return round_.adopted ? *round_.adopted : kNoProposal; }
  /// Collisions its last round predicted if nobody waited (times from that round's start).
  const std::vector<CollisionFinding>& predictedCollisions() const {
    return round_.predicted ? *round_.predicted : kNoFindings;
  }
  /// Every robot's track in its last round (its own remaining path and what it heard).
  const std::vector<RobotTrack>& roundTracks() const {
    return round_.tracks ? *round_.tracks : kNoTracks;
  }
  /// The robots its last round re-coordinated when that was not the whole team (those that
  /// repaired, or the groups that changed and those they met); nullptr for the whole team.
  const std::vector<int>* replannedRobots() const {
    if (round_.onlyRepaired) return &round_.spaceTimeGroup;
    if (round_.local) return &round_.local->robots;
    return nullptr;
  }

 private:
  static inline const ProposalMessage kNoProposal{};
  static inline const std::vector<CollisionFinding> kNoFindings{};
  static inline const std::vector<RobotTrack> kNoTracks{};
  int self_;
  TeamMemos* memos_ = nullptr;  // shared with the other agents of the run
  TeamMemos ownMemos_;          // used when nobody shares
  std::map<int, std::shared_ptr<const PathMessage>> othersPaths_;
  std::shared_ptr<const PathMessage> ownPath_;  // its remaining path as broadcast this round
  // by proposer, from the current round (the bus's shared payloads)
  std::map<int, std::shared_ptr<const ProposalMessage>> proposals_;
  ProposalMessage ownProposal_;
  std::vector<HeardProposal> heard_;  // for the summary
  // its group's tracks of the last round: indices into the tracks they were taken from (the
  // round's, shared with every agent, or the round's with a group parked)
  std::shared_ptr<const std::vector<RobotTrack>> groupSource_;
  std::vector<std::size_t> groupIndex_;
  RoundConclusion round_;
};

}  // namespace fleet
