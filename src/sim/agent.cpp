#include "fleet/sim/agent.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "fleet/coordination/collision_check.hpp"
#include "fleet/coordination/detour.hpp"
#include "fleet/coordination/team_coordination.hpp"

namespace fleet {

const char* toString(RobotMode mode) {
  switch (mode) {
    case RobotMode::Moving:
      return "moving";
    case RobotMode::Halted:
      return "halted";
    case RobotMode::Arrived:
      return "arrived";
    case RobotMode::Unreachable:
      return "unreachable";
    case RobotMode::Deadlocked:
      return "deadlocked";
  }
  return "unknown";
}

RobotAgent::RobotAgent(int id, const WorldSpec& world)
    : id_(id),
      spec_(world.robots.at(id)),
      sensor_{spec_.sensorRange, spec_.lineOfSight},
      belief_(world.blocked),
      planner_(std::make_unique<GridPlanner>(
          GridGraph(world.blocked, world.elevation, world.cellSize, world.weights), spec_.goal)),
      follower_(spec_.speed) {}

void RobotAgent::planInitial(double time, MessageBus& bus) {
  const GridPlan plan = planner_->plan(spec_.start);
  if (plan.status != PlanStatus::Found) {
    mode_ = RobotMode::Unreachable;
    return;
  }
  followPath(plan, centreOf(spec_.start), time, "initial", bus);
}

bool RobotAgent::senseAndRepair(const WorldProbe& world, const Vec2& position, double time,
                                MessageBus& bus) {
  if (mode_ == RobotMode::Arrived || mode_ == RobotMode::Unreachable) return false;
  const Discrepancies found = senseAndUpdate(sensor_, position, world, belief_);
  if (found.empty()) return false;
  planner_->setBlocked(found.nowBlocked, true);
  planner_->setBlocked(found.nowFree, false);
  ++replans_;
  const auto [anchor, heading] = this->anchor(position);
  if (belief_[anchor]) {
    mode_ = RobotMode::Unreachable;  // standing in what it now believes is an obstacle
    return true;
  }
  const GridPlan plan = planner_->plan(anchor, heading);
  if (plan.status != PlanStatus::Found) {
    mode_ = RobotMode::Unreachable;
    follower_.setPath({});
    return true;
  }
  followPath(plan, position, time, "sensed", bus);
  return true;
}

std::pair<Cell, int> RobotAgent::anchor(const Vec2& position) const {
  // plan from the cell it is heading for, or back from the one it left when that cell (or a
  // corner the diagonal squeezes past) is now blocked
  Cell anchor = cellContaining(position);
  int heading = GridGraph::kNoHeading;
  const auto& wps = follower_.waypoints();
  const std::size_t next = follower_.nextWaypoint();
  if (next > 0 && next < wps.size()) {
    const Cell ahead = cellContaining(wps[next]);
    const Cell behind = cellContaining(wps[next - 1]);
    const int dx = ahead.x - behind.x;
    const int dy = ahead.y - behind.y;
    const bool clear =
        !belief_[ahead] &&
        (dx == 0 || dy == 0 ||
         (!belief_[Cell{behind.x + dx, behind.y}] && !belief_[Cell{behind.x, behind.y + dy}]));
    if (clear) {
      anchor = ahead;
      if (const int d = headingOf(dx, dy); d >= 0) heading = d;
    } else {
      anchor = behind;
    }
  }
  return {anchor, heading};
}

void RobotAgent::followPath(const GridPlan& plan, const Vec2& position, double time,
                            const char* reason, MessageBus& bus) {
  std::vector<Vec2> waypoints{position};
  for (Cell c : plan.path) waypoints.push_back(centreOf(c));
  follower_.setPath(waypoints);
  paths_.push_back({time, reason, plan.path, plan.cost, plan.expansions});
  if (mode_ != RobotMode::Arrived)
    mode_ = follower_.done() ? RobotMode::Arrived : RobotMode::Moving;
  // the timed path: cumulative distance / speed from now (seed step 2)
  PathMessage message;
  message.speed = spec_.speed;
  message.size = spec_.size;
  message.replanned = paths_.size() > 1;
  double distance = 0.0;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    if (i > 0) distance += (waypoints[i] - waypoints[i - 1]).norm();
    message.path.push_back({waypoints[i], time + distance / spec_.speed});
  }
  bus.broadcast(id_, time, std::move(message));
}

void RobotAgent::receive(MessageBus& bus) {
  for (Envelope& e : bus.receive(id_)) {
    if (auto* path = std::get_if<PathMessage>(&e.body)) {
      if (path->detourCandidate)
        candidate_ = {e.sender, std::move(*path)};
      else
        othersPaths_[e.sender] = std::move(*path);
    } else if (auto* proposal = std::get_if<ProposalMessage>(&e.body)) {
      proposals_[e.sender] = std::move(*proposal);
    }
  }
}

std::vector<Vec2> RobotAgent::remaining(const Vec2& position) const {
  const bool underway = mode_ == RobotMode::Moving || mode_ == RobotMode::Halted;
  return underway ? follower_.remainingFrom(position) : std::vector<Vec2>{position};
}

void RobotAgent::broadcastRemainingPath(const Vec2& position, double time, MessageBus& bus) {
  PathMessage message;
  message.speed = spec_.speed;
  message.size = spec_.size;
  message.priority = spec_.priority;
  message.replanned = paths_.size() > 1;
  const std::vector<Vec2> points = remaining(position);
  double distance = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) distance += (points[i] - points[i - 1]).norm();
    message.path.push_back({points[i], time + distance / spec_.speed});
  }
  bus.broadcast(id_, time, std::move(message));
}

std::vector<RobotTrack> RobotAgent::tracks(const Vec2& position, bool withCandidate) const {
  // every robot's remaining path as a track: its own from memory, the others' from messages
  std::vector<RobotTrack> out;
  const int robots = static_cast<int>(othersPaths_.size()) + 1;
  for (int r = 0; r < robots; ++r) {
    const PathMessage* message = nullptr;
    if (withCandidate && candidate_ && candidate_->first == r) {
      message = &candidate_->second;
    } else if (r == id_) {
      out.push_back(makeTrack(id_, remaining(position), spec_.speed, spec_.size, spec_.priority));
      continue;
    } else if (const auto it = othersPaths_.find(r); it != othersPaths_.end()) {
      message = &it->second;
    }
    if (message == nullptr) continue;
    std::vector<Vec2> points;
    for (const TimedWaypoint& w : message->path) points.push_back(w.position);
    out.push_back(makeTrack(r, points, message->speed, message->size, message->priority));
  }
  return out;
}

TeamPlan RobotAgent::teamPlan(const Vec2& position, const CoordinationSpec& weights,
                              bool withCandidate) const {
  return coordinateTeam(tracks(position, withCandidate), weights, &groupCache_);
}

std::optional<DetourChoice> RobotAgent::nextDetour(const Vec2& position,
                                                   const CoordinationSpec& weights) {
  currentPlan_ = teamPlan(position, weights);
  return chooseDetour(*currentPlan_, tracks(position, false), weights, detoursTried_);
}

void RobotAgent::offerDetour(const DetourChoice& choice, const Vec2& position, double time,
                             const CoordinationSpec& weights, MessageBus& bus) {
  candidate_.reset();
  ownCandidate_.reset();
  if (choice.robot != id_ || (mode_ != RobotMode::Moving && mode_ != RobotMode::Halted)) return;
  // the avoided robots' path cells and their neighbours (where its footprint would touch
  // theirs) cost more in its own D*, by MODIFY-COST; then it repairs and restores them
  const auto [from, heading] = anchor(position);
  std::vector<Cell> cells;
  for (int other : choice.avoid) {
    const auto it = othersPaths_.find(other);
    if (it == othersPaths_.end()) continue;
    for (const TimedWaypoint& w : it->second.path) {
      const Cell c = cellContaining(w.position);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell n{c.x + dx, c.y + dy};
          if (belief_.contains(n) && n != from && n != spec_.goal) cells.push_back(n);
        }
    }
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  planner_->setExtraCost(cells, weights.detourPenalty);
  GridPlan plan = planner_->plan(from, heading);
  planner_->setExtraCost(cells, 0.0);
  if (plan.status != PlanStatus::Found) return;
  std::vector<Vec2> waypoints{position};
  for (Cell c : plan.path) waypoints.push_back(centreOf(c));
  const RobotTrack before = makeTrack(id_, remaining(position), spec_.speed, spec_.size);
  const RobotTrack after = makeTrack(id_, waypoints, spec_.speed, spec_.size);
  if (before.points == after.points) return;  // nothing different to offer
  PathMessage message;
  message.speed = spec_.speed;
  message.size = spec_.size;
  message.priority = spec_.priority;
  message.replanned = true;
  message.detourCandidate = true;
  double distance = 0.0;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    if (i > 0) distance += (waypoints[i] - waypoints[i - 1]).norm();
    message.path.push_back({waypoints[i], time + distance / spec_.speed});
  }
  ownCandidate_ = std::move(plan);
  candidate_ = {id_, message};
  bus.broadcast(id_, time, std::move(message));
}

DetourRecord RobotAgent::judgeDetour(const DetourChoice& choice, const Vec2& position, double time,
                                     const CoordinationSpec& weights) {
  DetourRecord record;
  record.time = time;
  record.robot = choice.robot;
  record.avoid = choice.avoid;
  record.reason = choice.reason;
  detoursTried_.insert(choice.robot);
  const TeamPlan before = currentPlan_ ? *currentPlan_ : teamPlan(position, weights);
  record.costBefore = before.cost();
  record.blockedBefore = before.blockedRobots();
  if (!candidate_ || candidate_->first != choice.robot) {
    candidate_.reset();
    return record;
  }
  record.offered = true;
  const TeamPlan after = teamPlan(position, weights, true);
  record.costAfter = after.cost();
  record.blockedAfter = after.blockedRobots();
  const auto lengthOf = [](const std::vector<RobotTrack>& ts, int robot) {
    for (const RobotTrack& t : ts)
      if (t.robot == robot) return t.length();
    return 0.0;
  };
  record.addedLength = lengthOf(tracks(position, true), choice.robot) -
                       lengthOf(tracks(position, false), choice.robot);
  record.accepted = acceptDetour(after, before, weights);
  if (record.accepted) {
    currentPlan_ = after;
    if (choice.robot == id_) {
      acceptedDetour_ = std::move(ownCandidate_);  // followed in settleDetour (it broadcasts)
    } else {
      candidate_->second.detourCandidate = false;
      othersPaths_[choice.robot] = candidate_->second;
    }
  }
  candidate_.reset();
  ownCandidate_.reset();
  return record;
}

void RobotAgent::settleDetour(const Vec2& position, double time, MessageBus& bus) {
  if (!acceptedDetour_) return;
  followPath(*acceptedDetour_, position, time, "detour", bus);
  acceptedDetour_.reset();
}

void RobotAgent::propose(const Vec2& position, double time, const CoordinationSpec& weights) {
  proposals_.clear();
  const std::vector<RobotTrack> all = tracks(position, false);
  predicted_ = findCollisions(all, weights.safetyMargin);
  // the whole team's coordination as this agent sees it, robots of groups that have no
  // profile even after detours parked where they stand; it proposes its own group's part
  std::vector<TeamGroup> blocked;
  const TeamPlan plan = currentPlan_ && currentPlan_->blockedRobots() == 0
                            ? *currentPlan_  // what the detour phase ended with
                            : planWithDeadlocksParked(all, weights, blocked, &groupCache_);
  currentPlan_.reset();
  ProposalMessage proposal;
  deadlocked_ = false;
  for (const TeamGroup& g : blocked)
    if (std::find(g.robots.begin(), g.robots.end(), id_) != g.robots.end()) {
      deadlocked_ = true;
      proposal.reason = g.profile.reason;
    }
  proposal.deadlocked = deadlocked_;
  const TeamGroup* mine = plan.groupOf(id_);
  proposal.startTime = time;
  proposal.stepSeconds = plan.stepSeconds;
  groupTracks_.clear();
  if (mine != nullptr && mine->robots.size() > 1) {
    proposal.group = mine->robots;
    for (int r : mine->robots)
      for (const RobotTrack& t : all)
        if (t.robot == r) groupTracks_.push_back(t);
    proposal.found = mine->profile.profile.found;
    proposal.performanceIndex = mine->profile.profile.performanceIndex;
    proposal.haltedSteps = mine->profile.profile.haltedSteps;
    proposal.method = toString(mine->profile.method);
    if (!deadlocked_) proposal.reason = mine->profile.reason;
  } else {
    proposal.group = {id_};
    proposal.found = true;
    proposal.method = toString(CoordinationMethod::None);
    if (mine != nullptr) proposal.performanceIndex = mine->profile.profile.performanceIndex;
  }
  ownProposal_ = proposal;
  proposals_[id_] = proposal;
}

void RobotAgent::sendProposal(MessageBus& bus) {
  bus.broadcast(id_, ownProposal_.startTime, ownProposal_);
}

double RobotAgent::adopt() {
  // minimum J over the proposals for its own group; ties: the lowest proposer id (map order)
  const ProposalMessage* best = nullptr;
  for (const auto& [sender, p] : proposals_) {
    if (p.group != ownProposal_.group || !p.found) continue;
    if (best == nullptr || p.performanceIndex < best->performanceIndex) best = &p;
  }
  plannedHalts_.clear();
  adopted_ = best != nullptr ? *best : ownProposal_;
  if (deadlocked_ && (mode_ == RobotMode::Moving || mode_ == RobotMode::Halted)) {
    mode_ = RobotMode::Deadlocked;  // halted until a later round finds it a way
  } else if (!deadlocked_ && mode_ == RobotMode::Deadlocked) {
    mode_ = follower_.done() ? RobotMode::Arrived : RobotMode::Moving;
  }
  const auto me = std::find(adopted_.group.begin(), adopted_.group.end(), id_);
  if (best != nullptr && adopted_.group.size() > 1 && me != adopted_.group.end()) {
    const auto& steps = adopted_.haltedSteps[static_cast<std::size_t>(me - adopted_.group.begin())];
    for (int m : steps) {
      const double from = adopted_.startTime + m * adopted_.stepSeconds;
      const double to = from + adopted_.stepSeconds;
      if (!plannedHalts_.empty() && std::abs(plannedHalts_.back().second - from) < 1e-9)
        plannedHalts_.back().second = to;  // consecutive halted moves form one halt
      else
        plannedHalts_.push_back({from, to});
    }
  }
  // the team's J counts each group once (by its lowest id); a robot alone adds its path's cost
  return !adopted_.group.empty() && adopted_.group.front() == id_ && adopted_.found
             ? adopted_.performanceIndex
             : 0.0;
}

Vec2 RobotAgent::command(const Vec2& position, double time, double dt) {
  if (mode_ != RobotMode::Moving && mode_ != RobotMode::Halted) return Vec2::Zero();
  for (const auto& [from, to] : plannedHalts_)
    if (time + 1e-9 >= from && time + 1e-9 < to) {
      mode_ = RobotMode::Halted;
      return Vec2::Zero();
    }
  mode_ = RobotMode::Moving;
  const Vec2 v = follower_.command(position, dt, false);
  if (follower_.done()) mode_ = RobotMode::Arrived;  // lands on the goal during this step
  return v;
}

}  // namespace fleet
