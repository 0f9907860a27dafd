#include "fleet/sim/team_view.hpp"

#include <string>
#include <utility>
#include <variant>

namespace fleet {

void TeamView::receive(MessageBus& bus) {
  for (Envelope& e : bus.receive(self_)) {
    if (const auto* path = std::get_if<PathMessage>(e.body.get())) {
      othersPaths_[e.sender] = std::shared_ptr<const PathMessage>(e.body, path);  // shared
    } else if (const auto* proposal = std::get_if<ProposalMessage>(e.body.get())) {
      proposals_[e.sender] = std::shared_ptr<const ProposalMessage>(e.body, proposal);
    }
  }
}

void TeamView::keepOwnPath(const std::shared_ptr<const MessageBody>& sent) {
  ownPath_ = std::shared_ptr<const PathMessage>(sent, &std::get<PathMessage>(*sent));
}

std::shared_ptr<const std::vector<RobotTrack>> TeamView::tracks() {
  // every robot's remaining path as a track: its own as it broadcast it this round (its
  // remaining path from where it stands), the others' from their messages; the key is the
  // identity of those immutable payloads, the same for every agent that heard them
  std::vector<std::pair<int, const PathMessage*>> paths;
  const int robots = static_cast<int>(othersPaths_.size()) + 1;
  for (int r = 0; r < robots; ++r) {
    if (r == self_) {
      paths.emplace_back(r, ownPath_.get());
      continue;
    }
    const auto it = othersPaths_.find(r);
    if (it != othersPaths_.end()) paths.emplace_back(r, it->second.get());
  }
  std::string key;
  for (const auto& [r, m] : paths) {
    key.append(reinterpret_cast<const char*>(&r), sizeof r);
    key.append(reinterpret_cast<const char*>(&m), sizeof m);
  }
  return memos().tracks.get(key, [&] {
    std::vector<RobotTrack> out;
    for (const auto& [r, m] : paths) {
      std::vector<Vec2> points;
      for (const TimedWaypoint& w : m->path) points.push_back(w.position);
      out.push_back(makeTrack(r, points, m->speed, m->size, m->priority));
    }
    return out;
  });
}

void TeamView::keepOwnProposal(const ProposalMessage& proposal) {
  ownProposal_ = proposal;
  proposals_[self_] = std::make_shared<const ProposalMessage>(proposal);
}

std::shared_ptr<const ProposalMessage> TeamView::bestProposal(const std::vector<int>& group) const {
  // minimum J; ties: the lowest proposer id (map order); an abstention is never found
  std::shared_ptr<const ProposalMessage> best;
  for (const auto& [sender, shared] : proposals_) {
    const ProposalMessage& p = *shared;
    if (p.group != group || !p.found || p.abstained) continue;
    if (best == nullptr || p.performanceIndex < best->performanceIndex) best = shared;
  }
  return best;
}

void TeamView::noteHeardProposals() {
  heard_.clear();
  for (const auto& [sender, shared] : proposals_) {
    const ProposalMessage& p = *shared;
    if (p.group == ownProposal_.group && !p.abstained && p.group.size() > 1)
      heard_.push_back({sender, p.found, p.performanceIndex, p.method, p.ordersTried});
  }
}

void TeamView::takeGroupTracks(const std::shared_ptr<const std::vector<RobotTrack>>& all,
                               const std::vector<int>& group) {
  groupSource_ = all;
  groupIndex_.clear();
  // tracks are in ascending robot order (tracks()): found by bisection
  const auto byRobot = [](const RobotTrack& t, int r) { return t.robot < r; };
  for (int r : group) {
    const auto it = std::lower_bound(all->begin(), all->end(), r, byRobot);
    if (it != all->end() && it->robot == r)
      groupIndex_.push_back(static_cast<std::size_t>(it - all->begin()));
    else  // not in order: the first track of that robot, as a scan finds it
      for (std::size_t k = 0; k < all->size(); ++k)
        if ((*all)[k].robot == r) {
          groupIndex_.push_back(k);
          break;
        }
  }
}

std::vector<RobotTrack> TeamView::groupTracks() const {
  std::vector<RobotTrack> out;
  for (std::size_t k = 0; k < groupIndex_.size(); ++k) out.push_back(groupTrack(k));
  return out;
}

}  // namespace fleet
