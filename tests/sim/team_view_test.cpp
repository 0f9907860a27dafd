// One agent's view of its team alone (team_view.hpp): what it keeps of the messages it
// hears, the tracks it builds of them, and how it picks a proposal.

#include "fleet/sim/team_view.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

namespace fleet {
namespace {

PathMessage straight(double x0, double x1, double y, double time) {
  PathMessage m;
  m.speed = 1.0;
  m.size = 0.8;
  m.path = {{{x0, y}, time}, {{x1, y}, time + std::abs(x1 - x0)}};
  return m;
}

ProposalMessage proposal(std::vector<int> group, bool found, double j) {
  ProposalMessage p;
  p.group = std::move(group);
  p.found = found;
  p.performanceIndex = j;
  return p;
}

TEST(TeamView, KeepsTheLatestPathOfEachOtherRobotAndTheRoundsProposals) {
  MessageBus bus(3);
  TeamView view(0);
  bus.broadcast(1, 0.0, straight(0, 4, 1, 0.0));
  bus.broadcast(2, 0.0, straight(4, 0, 2, 0.0));
  bus.broadcast(2, 1.0, straight(3, 0, 2, 1.0));  // a later path replaces the first
  bus.broadcast(1, 1.0, proposal({0, 1}, true, 2.0));
  bus.flush();
  view.receive(bus);
  ASSERT_EQ(view.othersPaths().size(), 2u);
  EXPECT_EQ(view.othersPaths().at(2)->path.front().position, Vec2(3, 2));
  EXPECT_EQ(view.pathOf(1).path.back().position, Vec2(4, 1));
  EXPECT_EQ(view.othersPaths().count(0), 0u);  // it does not hear itself
  const auto best = view.bestProposal({0, 1});
  ASSERT_NE(best, nullptr);
  EXPECT_DOUBLE_EQ(best->performanceIndex, 2.0);
  view.clearProposals();
  EXPECT_EQ(view.bestProposal({0, 1}), nullptr);
  // the paths stay: a robot's latest path is what it does until it says otherwise
  EXPECT_EQ(view.othersPaths().size(), 2u);
}

TEST(TeamView, TracksAreEveryRobotsPathInRobotOrderComputedOnce) {
  MessageBus bus(3);
  TeamView view(1);
  bus.broadcast(0, 0.0, straight(0, 4, 1, 0.0));
  bus.broadcast(2, 0.0, straight(4, 0, 2, 0.0));
  view.keepOwnPath(bus.broadcast(1, 0.0, straight(2, 2, 0, 0.0)));
  bus.flush();
  view.receive(bus);
  const auto tracks = view.tracks();
  ASSERT_EQ(tracks->size(), 3u);
  for (int r = 0; r < 3; ++r) EXPECT_EQ((*tracks)[static_cast<std::size_t>(r)].robot, r);
  EXPECT_EQ((*tracks)[0].points.back(), Vec2(4, 1));
  EXPECT_EQ((*tracks)[1].points.front(), Vec2(2, 0));  // its own, as it broadcast it
  EXPECT_DOUBLE_EQ((*tracks)[2].length(), 4.0);
  EXPECT_EQ(view.tracks(), tracks);  // the same payloads: the memo's answer
  // a shared memo answers the other agents that heard the same payloads
  TeamMemos shared;
  view.setMemos(&shared);
  const auto again = view.tracks();
  EXPECT_NE(again, tracks);  // a new memo computes anew...
  EXPECT_EQ(view.tracks(), again);
  ASSERT_EQ(again->size(), 3u);
  EXPECT_EQ((*again)[0].points, (*tracks)[0].points);  // ...the same answer
  // its group's tracks in group order, by robot
  view.takeGroupTracks(tracks, {2, 0});
  const std::vector<RobotTrack> group = view.groupTracks();
  ASSERT_EQ(group.size(), 2u);
  EXPECT_EQ(group[0].robot, 2);
  EXPECT_EQ(group[1].robot, 0);
  view.clearGroupTracks();
  EXPECT_TRUE(view.groupTracks().empty());
}

TEST(TeamView, TheBestProposalIsTheLeastFoundJTiesToTheLowestProposer) {
  MessageBus bus(4);
  TeamView view(2);
  bus.broadcast(0, 0.0, proposal({0, 1, 2}, true, 5.0));
  bus.broadcast(1, 0.0, proposal({0, 1, 2}, false, 1.0));  // no plan: never adopted
  ProposalMessage third = proposal({0, 1, 2}, true, 3.0);
  third.stepSeconds = 9.0;  // tells robot 3's proposal from its own below
  bus.broadcast(3, 0.0, third);
  ProposalMessage abstained = proposal({0, 1, 2}, false, 0.0);
  abstained.abstained = true;
  bus.broadcast(1, 0.0, abstained);                 // replaces robot 1's proposal
  bus.broadcast(0, 0.0, proposal({3}, true, 0.5));  // another group's (replaces robot 0's)
  bus.flush();
  view.receive(bus);
  ProposalMessage own = proposal({0, 1, 2}, true, 3.0);
  own.stepSeconds = 7.0;
  view.keepOwnProposal(own);
  // robot 2 (itself) and robot 3 both offer J = 3: the lowest proposer's is taken
  const auto best = view.bestProposal({0, 1, 2});
  ASSERT_NE(best, nullptr);
  EXPECT_DOUBLE_EQ(best->performanceIndex, 3.0);
  EXPECT_DOUBLE_EQ(best->stepSeconds, 7.0);
  EXPECT_DOUBLE_EQ(view.ownProposal().stepSeconds, 7.0);
  view.noteHeardProposals();
  const std::vector<HeardProposal>& heard = view.heardProposals();
  ASSERT_EQ(heard.size(), 2u);  // not the abstention, not another group's
  EXPECT_EQ(heard[0].proposer, 2);
  EXPECT_EQ(heard[1].proposer, 3);
  EXPECT_EQ(best.get(), view.bestProposal({0, 1, 2}).get());
  ASSERT_NE(view.bestProposal({3}), nullptr);
  EXPECT_EQ(view.bestProposal({4}), nullptr);
}

TEST(TeamView, ARoundLimitedToTheGroupsThatChangedScopesIt) {
  TeamView view(2);
  EXPECT_TRUE(view.inScope());  // a whole-team round re-coordinates everyone
  auto local = std::make_shared<LocalRound>();
  local->robots = {0, 1};
  view.round().local = local;
  EXPECT_FALSE(view.inScope());
  local->robots = {1, 2};
  EXPECT_TRUE(view.inScope());
  view.round().spaceTimeGroup = {0, 2};
  view.round().adopted = std::make_shared<const ProposalMessage>(proposal({0, 2}, true, 1.0));
  view.round().deadlocked = true;
  EXPECT_TRUE(view.inSpaceTimeGroup());
  view.round().forgetRound();
  EXPECT_FALSE(view.inSpaceTimeGroup());
  EXPECT_TRUE(view.inScope());
  // its standing outlives the round
  ASSERT_NE(view.round().adopted, nullptr);
  EXPECT_TRUE(view.round().deadlocked);
}

}  // namespace
}  // namespace fleet
