#include "fleet/sim/agent.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <set>

#include "fleet/coordination/collision_check.hpp"
#include "fleet/coordination/team_coordination.hpp"
#include "fleet/core/tolerances.hpp"
#include "fleet/world/footprint.hpp"

namespace fleet {
namespace {

// In a space-time proposal, a robot not planned yet is taken to stand where it is for this
// long, so those planned before it do not run it over at once (measured on the MAPF
// instances: at N = 150-200 it turns fallback plans into space-time plans).
constexpr double kStartHoldSeconds = 1.0;

}  // namespace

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
    case RobotMode::Trapped:
      return "trapped";
  }
  return "unknown";
}

RobotAgent::RobotAgent(int id, const WorldSpec& world, std::shared_ptr<const PriorMaps> priors)
    : id_(id),
      spec_(world.robots.at(id)),
      sensor_{spec_.sensorRange, spec_.lineOfSight},
      reach_(footprintReach(spec_.size)),
      follower_(spec_.speed),
      coordination_(world.coordination),
      pad_(1.5 * world.sim.dt) {
  atGoal_ = spec_.start == spec_.goal;
  // the prior map and graph are shared with the other agents; only changes are its own
  if (priors == nullptr) priors = std::make_shared<const PriorMaps>(world);
  belief_ = priors->belief();
  planner_ = std::make_unique<GridPlanner>(priors->graph(reach_), spec_.goal);
}

void RobotAgent::updateFootprintCells(const std::vector<Cell>& changed) {
  // a cell is blocked for this robot when a believed obstacle, or the grid's outside, lies
  // within reach_ cells (Chebyshev) of it: only cells near a changed one can change
  const GridGraph& graph = planner_->graph();
  std::vector<Cell> nowBlocked, nowFree;
  std::set<std::pair<int, int>> seen;
  for (const Cell& c : changed)
    for (int y = c.y - reach_; y <= c.y + reach_; ++y)
      for (int x = c.x - reach_; x <= c.x + reach_; ++x) {
        const Cell q{x, y};
        if (!graph.contains(q) || !seen.insert({x, y}).second) continue;
        bool blocked = false;
        for (int v = y - reach_; v <= y + reach_ && !blocked; ++v)
          for (int u = x - reach_; u <= x + reach_ && !blocked; ++u)
            blocked = !belief_.contains(Cell{u, v}) || belief_[Cell{u, v}] != 0;
        if (blocked != graph.isBlocked(q)) (blocked ? nowBlocked : nowFree).push_back(q);
      }
  planner_->setBlocked(nowBlocked, true);
  planner_->setBlocked(nowFree, false);
}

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
  if (mode_ == RobotMode::Arrived || stuckForGood()) return false;
  const Discrepancies found = senseAndUpdate(sensor_, position, world, belief_);
  if (found.empty()) return false;
  if (reach_ == 0) {
    planner_->setBlocked(found.nowBlocked, true);
    planner_->setBlocked(found.nowFree, false);
  } else {
    std::vector<Cell> changed = found.nowBlocked;
    changed.insert(changed.end(), found.nowFree.begin(), found.nowFree.end());
    updateFootprintCells(changed);
  }
  ++replans_;
  repairedSinceRound_ = true;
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
    Cell ahead = cellContaining(wps[next]);
    Cell behind = cellContaining(wps[next - 1]);
    int dx = ahead.x - behind.x;
    int dy = ahead.y - behind.y;
    const int run = std::max(std::abs(dx), std::abs(dy));
    if (run > 1 && (dx == 0 || dy == 0 || std::abs(dx) == std::abs(dy))) {
      // a straight run of several cells (a fallback schedule keeps only its turns): the cells
      // along it, the one it left and the one it is heading for
      const int sx = (dx > 0) - (dx < 0);
      const int sy = (dy > 0) - (dy < 0);
      const Vec2 along = position - centreOf(behind);
      const double steps = (along.x() * sx + along.y() * sy) / (sx * sx + sy * sy);
      const int k = std::clamp(static_cast<int>(std::floor(steps)), 0, run - 1);
      behind = Cell{behind.x + k * sx, behind.y + k * sy};
      ahead = Cell{behind.x + sx, behind.y + sy};
      dx = sx;
      dy = sy;
    }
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
  if (mode_ != RobotMode::Arrived) mode_ = follower_.done() ? doneMode() : RobotMode::Moving;
  if (coordination_.strategy == CoordinationSpec::Strategy::None) return;  // nobody listens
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
    if (const auto* path = std::get_if<PathMessage>(e.body.get())) {
      othersPaths_[e.sender] = std::shared_ptr<const PathMessage>(e.body, path);  // shared
    } else if (const auto* proposal = std::get_if<ProposalMessage>(e.body.get())) {
      proposals_[e.sender] = std::shared_ptr<const ProposalMessage>(e.body, proposal);
    }
  }
}

std::vector<Vec2> RobotAgent::remaining(const Vec2& position) const {
  // a deadlocked robot still wants its goal: space-time planning may find it a way
  const bool underway = mode_ == RobotMode::Moving || mode_ == RobotMode::Halted ||
                        (mode_ == RobotMode::Deadlocked &&
                         coordination_.strategy != CoordinationSpec::Strategy::VelocityOnly);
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
  if (coordination_.strategy != CoordinationSpec::Strategy::VelocityOnly) {
    const auto [cell, heading] = spaceTimeAnchor(position);
    message.anchor = cell;
    message.heading = heading;
    message.movable = !stuckForGood() && !belief_[cell];
    if (message.movable) message.model = planner_->costToGo();
    message.repaired = repairedSinceRound_;
    message.onSchedule = onSchedule_;
  }
  // what a round that re-coordinates only what changed needs: what it will do, with whom it
  // was coordinated, and whether that changed
  message.schedule = scheduleFrom(position, time);
  // off its plan (held back by a contact, late round a corner): its group's timing is void
  const bool offPlan = !lastPlan_.points.empty() &&
                       (lastPlan_.at(time) - position).norm() > coordination_.safetyMargin;
  message.touched =
      repairedSinceRound_ || trappedSinceRound_ || offPlan || mode_ == RobotMode::Deadlocked;
  if (adopted_ != nullptr) message.group = adopted_->group;
  if (message.group.empty()) message.group = {id_};
  repairedNow_ = repairedSinceRound_;
  repairedSinceRound_ = false;
  trappedSinceRound_ = false;
  const std::shared_ptr<const MessageBody> sent = bus.broadcast(id_, time, std::move(message));
  ownPath_ = std::shared_ptr<const PathMessage>(sent, &std::get<PathMessage>(*sent));
}

TimedPath RobotAgent::scheduleFrom(const Vec2& position, double time) const {
  TimedPath out;
  out.robot = id_;
  out.size = spec_.size;
  out.points.push_back({position, time});
  const std::vector<Vec2> points = remaining(position);
  // halts ahead: where (distance from `position`) and until when, or when and how long
  struct Halt {
    double s;      // for schedule holds: distance along the remaining path
    double from;   // for halt intervals: start time
    double until;  // end time
  };
  std::vector<Halt> halts;
  const double at = follower_.progress();
  if (onSchedule_) {
    for (std::size_t k = nextHold_; k < holds_.size(); ++k)
      if (holds_[k].until > time) halts.push_back({holds_[k].s - at, -1.0, holds_[k].until});
  } else {
    for (const auto& [from, to] : plannedHalts_)
      if (to > time) halts.push_back({-1.0, std::max(from, time), to});
  }
  double t = time;
  double s = 0.0;
  std::size_t h = 0;
  const auto halt = [&](double until) {
    if (until <= t) return;
    out.points.push_back({out.points.back().position, until});
    t = until;
  };
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Vec2 a = points[i - 1];
    const double length = (points[i] - a).norm();
    double done = 0.0;  // along this segment
    while (h < halts.size()) {
      // the next halt on this segment, by place (holds) or by time (intervals)
      double offset = halts[h].s >= 0.0 ? halts[h].s - s : (halts[h].from - t) * spec_.speed + done;
      if (offset > length + kLengthEpsilon) break;
      offset = std::max(offset, done);
      t += (offset - done) / spec_.speed;
      done = offset;
      out.points.push_back({a + (points[i] - a) * (length > 0 ? done / length : 0.0), t});
      halt(halts[h].until);
      ++h;
    }
    t += (length - done) / spec_.speed;
    s += length;
    out.points.push_back({points[i], t});
  }
  compress(out);
  return out;
}

std::pair<Cell, int> RobotAgent::spaceTimeAnchor(const Vec2& position) const {
  const Cell here = cellContaining(position);
  if ((centreOf(here) - position).norm() < 1e-6 || follower_.done() || mode_ == RobotMode::Arrived)
    return {here, GridGraph::kNoHeading};
  return anchor(position);
}

std::shared_ptr<const std::vector<RobotTrack>> RobotAgent::tracks() {
  // every robot's remaining path as a track: its own as it broadcast it this round (its
  // remaining path from where it stands), the others' from their messages; the key is the
  // identity of those immutable payloads, the same for every agent that heard them
  std::vector<std::pair<int, const PathMessage*>> paths;
  const int robots = static_cast<int>(othersPaths_.size()) + 1;
  for (int r = 0; r < robots; ++r) {
    if (r == id_) {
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

void RobotAgent::propose(const Vec2& /*position: its broadcast path starts there*/, double time,
                         const CoordinationSpec& weights, bool full) {
  proposals_.clear();
  spacetimeGroup_.clear();
  split_.reset();
  incremental_ = false;
  wantsFullRound_ = false;
  local_.reset();
  predicted_.reset();
  roundTracks_ = tracks();
  const std::vector<RobotTrack>& all = *roundTracks_;
  // the tracks' memo answer stands for their bytes in the keys below (one answer per content)
  const std::vector<RobotTrack>* const tracksKey = roundTracks_.get();
  const bool waitsOnly = weights.strategy == CoordinationSpec::Strategy::VelocityOnly;
  if (!full && !waitsOnly && proposeRepaired(all, time, weights)) return;
  if (!full && proposeLocal(roundTracks_, time, weights)) return;
  if (waitsOnly) {
    // the report's method: waits only; robots of groups without a profile parked; every
    // agent asks it of the same tracks: computed once
    const std::string key(reinterpret_cast<const char*>(&tracksKey), sizeof tracksKey);
    const std::shared_ptr<const VelocityPlan> velocity = memos().velocity.get(key, [&] {
      VelocityPlan v;
      v.predicted = findCollisions(all, weights.safetyMargin);
      GroupCache cache;
      v.plan = planWithDeadlocksParked(all, weights, v.blocked, &cache);
      return v;
    });
    predicted_ =
        std::shared_ptr<const std::vector<CollisionFinding>>(velocity, &velocity->predicted);
    proposeWaitsOnly(velocity->plan, velocity->blocked, roundTracks_, time);
    return;
  }
  // every agent splits the same team from the same messages: computed once
  std::vector<int> immovable;
  std::string key(reinterpret_cast<const char*>(&tracksKey), sizeof tracksKey);
  for (const RobotTrack& t : all) {
    const bool movable = t.robot == id_ ? !stuckForGood() : othersPaths_.at(t.robot)->movable;
    if (!movable) immovable.push_back(t.robot);
    key.push_back(movable ? 'm' : 'i');
  }
  split_ = memos().splits.get(key, [&] { return splitTeam(all, weights, immovable); });
  predicted_ =
      std::shared_ptr<const std::vector<CollisionFinding>>(split_, &split_->diagram.predicted);
  spacetimeGroup_ = split_->spacetime;
  const bool mine =
      std::find(spacetimeGroup_.begin(), spacetimeGroup_.end(), id_) != spacetimeGroup_.end();
  if (!mine) {
    proposeWaitsOnly(split_->diagram, {}, roundTracks_, time);
    return;
  }
  proposeSpaceTime(all, time, weights);
}

void RobotAgent::takeGroupTracks(const std::shared_ptr<const std::vector<RobotTrack>>& all,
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

std::vector<RobotTrack> RobotAgent::groupTracks() const {
  std::vector<RobotTrack> out;
  for (std::size_t k = 0; k < groupIndex_.size(); ++k) out.push_back(groupTrack(k));
  return out;
}

void RobotAgent::proposeWaitsOnly(const TeamPlan& plan, const std::vector<TeamGroup>& blocked,
                                  const std::shared_ptr<const std::vector<RobotTrack>>& all,
                                  double time) {
  ProposalMessage proposal;
  deadlocked_ = false;
  blockedGroup_.clear();
  for (const TeamGroup& g : blocked)
    if (std::find(g.robots.begin(), g.robots.end(), id_) != g.robots.end()) {
      deadlocked_ = true;
      blockedGroup_ = g.robots;
      proposal.reason = g.profile.reason;
      proposal.reasonRobots = g.profile.reasonRobots;
    }
  proposal.deadlocked = deadlocked_;
  const TeamGroup* mine = plan.groupOf(id_);
  proposal.startTime = time;
  proposal.stepSeconds = plan.stepSeconds;
  groupIndex_.clear();
  if (mine != nullptr && mine->robots.size() > 1) {
    proposal.group = mine->robots;
    takeGroupTracks(all, mine->robots);
    proposal.found = mine->profile.profile.found;
    proposal.performanceIndex = mine->profile.profile.performanceIndex;
    proposal.haltedSteps = mine->profile.profile.haltedSteps;
    proposal.method = PlanMethod::Diagram;
    proposal.search = mine->profile.method;
    if (!deadlocked_) {
      proposal.reason = mine->profile.reason;
      proposal.reasonRobots = mine->profile.reasonRobots;
    }
  } else {
    proposal.group = {id_};
    proposal.found = true;
    proposal.method = PlanMethod::Alone;
    if (mine != nullptr) proposal.performanceIndex = mine->profile.profile.performanceIndex;
  }
  ownProposal_ = proposal;
  proposals_[id_] = std::make_shared<const ProposalMessage>(proposal);
}

bool RobotAgent::proposeRepaired(const std::vector<RobotTrack>& all, double time,
                                 const CoordinationSpec& weights) {
  // the robots that repaired, if some did and some did not, and each of them was planned in
  // space-time; the others keep their schedules (a waits-only group re-coordinates from
  // where everyone stands, as the report has it)
  std::vector<int> repaired;
  std::vector<TimedPath> kept;
  for (const RobotTrack& t : all) {
    const bool mine = t.robot == id_;
    const bool did = mine ? repairedNow_ : othersPaths_.at(t.robot)->repaired;
    const bool planned = mine ? onSchedule_ : othersPaths_.at(t.robot)->onSchedule;
    if (did && !planned) return false;
    const bool movable = mine ? !stuckForGood() : othersPaths_.at(t.robot)->movable;
    if (did && movable)
      repaired.push_back(t.robot);
    else
      kept.push_back(mine ? scheduleFrom(t.points.front(), time)
                          : othersPaths_.at(t.robot)->schedule);
  }
  if (repaired.empty() || kept.empty()) return false;
  incremental_ = true;
  spacetimeGroup_ = repaired;
  predicted_.reset();
  proposeSpaceTime(all, time, weights, &kept);
  return true;
}

bool RobotAgent::proposeLocal(const std::shared_ptr<const std::vector<RobotTrack>>& allShared,
                              double time, const CoordinationSpec& weights) {
  if (adopted_ == nullptr) return false;  // the first round plans the whole team
  // every agent asks the same of the same messages (the tracks' payloads): computed once
  const std::vector<RobotTrack>* const tracksKey = allShared.get();
  const std::string key(reinterpret_cast<const char*>(&tracksKey), sizeof tracksKey);
  const auto local = memos().locals.get(key, [&] {
    std::vector<KeptRobot> kept;
    for (const RobotTrack& t : *allShared) {
      const PathMessage& m = t.robot == id_ ? *ownPath_ : *othersPaths_.at(t.robot);
      kept.push_back({m.schedule, m.group, m.touched, m.movable});
    }
    return planLocalRound(*allShared, kept, weights, time);
  });
  if (local->robots.empty() || local->everyone) return false;
  local_ = local;
  split_ = std::shared_ptr<const TeamSplit>(local, &local->split);
  predicted_ = std::shared_ptr<const std::vector<CollisionFinding>>(local, &local->predicted);
  spacetimeGroup_ = local->split.spacetime;
  if (!inScope()) return true;  // it keeps its schedule
  if (weights.strategy == CoordinationSpec::Strategy::VelocityOnly) {
    proposeWaitsOnly(local->split.diagram, local->blocked, local->tracks, time);
  } else if (!std::binary_search(spacetimeGroup_.begin(), spacetimeGroup_.end(), id_)) {
    proposeWaitsOnly(local->split.diagram, {}, local->tracks, time);
  } else {
    proposeSpaceTime(*local->tracks, time, weights, &local->kept);
  }
  return true;
}

void RobotAgent::proposeSpaceTime(const std::vector<RobotTrack>& all, double time,
                                  const CoordinationSpec& weights,
                                  const std::vector<TimedPath>* keptSchedules) {
  const std::vector<int>& group = spacetimeGroup_;
  ProposalMessage proposal;
  proposal.group = group;
  proposal.startTime = time;
  proposal.method = PlanMethod::SpaceTime;
  deadlocked_ = false;
  takeGroupTracks(roundTracks_, group);
  const auto rank = static_cast<int>(std::find(group.begin(), group.end(), id_) - group.begin());
  // the group's first `proposers` members propose; the rest, and robots outside the group
  // (after repairs everyone takes part in the round), abstain
  if (rank >= weights.proposers || rank == static_cast<int>(group.size())) {
    proposal.abstained = true;
    ownProposal_ = proposal;
    proposals_[id_] = std::make_shared<const ProposalMessage>(proposal);
    return;
  }
  // the robots to plan, as their messages (and its own memory) describe them
  std::vector<SpaceTimeRobot> robots;
  std::vector<double> priorities;
  for (int r : group) {
    SpaceTimeRobot robot;
    robot.robot = r;
    const RobotTrack& track = groupTrack(robots.size());
    robot.position = track.points.front();
    robot.speed = track.speed;
    robot.size = track.size;
    robot.priority = track.priority;
    if (r == id_) {
      const auto [cell, heading] = spaceTimeAnchor(track.points.front());
      robot.anchor = cell;
      robot.heading = heading;
      robot.model = planner_->costToGo();
    } else {
      const PathMessage& m = *othersPaths_.at(r);
      robot.anchor = m.anchor;
      robot.heading = m.heading;
      robot.model = m.model;
    }
    priorities.push_back(robot.priority);
    robots.push_back(std::move(robot));
  }
  // everyone else keeps the schedule the waits-only plan gives it (or, re-planning after
  // repairs, the schedule it follows)
  std::vector<TimedPath> fixed;
  if (keptSchedules != nullptr) fixed = *keptSchedules;
  static const TeamPlan kNoPlan;
  const TeamPlan& diagram = split_ ? split_->diagram : kNoPlan;
  for (const TeamGroup& g : diagram.groups)
    for (std::size_t k = 0; k < g.robots.size(); ++k) {
      if (std::find(group.begin(), group.end(), g.robots[k]) != group.end()) continue;
      for (const RobotTrack& t : all)
        if (t.robot == g.robots[k]) {
          const auto& halted = g.profile.profile.haltedSteps;
          fixed.push_back(timedPathOf(t, k < halted.size() ? halted[k] : std::vector<int>{}, time,
                                      diagram.stepSeconds));
        }
    }
  SpaceTimeTeamOptions options;
  options.startTime = time;
  options.margin = weights.safetyMargin;
  options.pad = pad_;
  options.maxOrders = weights.maxOrders;
  options.startHold = kStartHoldSeconds;
  // proposer 0 plans in priority order (ties by id), the others in orders of their own
  const std::vector<int> order =
      shuffledOrder(robots, rank == 0 ? 0u : static_cast<unsigned>(id_) + 1u);
  const SpaceTimeTeamPlan plan =
      planTeamSpaceTime(robots, fixed, order, belief_.width(), belief_.height(), options);
  proposal.ordersTried = plan.ordersTried;
  double best = std::numeric_limits<double>::infinity();
  if (plan.found) {
    best = scheduleCostOf(plan.paths, priorities, weights);
    proposal.schedules = plan.paths;
    proposal.found = true;
  } else {
    proposal.reason = plan.reason;
  }
  if (split_ && split_->diagramFound) {
    // the waits-only plan of these groups, if it is cheaper (the better J wins)
    std::vector<TimedPath> waits;
    for (int r : group)
      for (const TeamGroup& g : diagram.groups)
        for (std::size_t k = 0; k < g.robots.size(); ++k)
          if (g.robots[k] == r)
            waits.push_back(timedPathOf(groupTrack(waits.size()), g.profile.profile.haltedSteps[k],
                                        time, diagram.stepSeconds));
    const double j = scheduleCostOf(waits, priorities, weights);
    if (j < best) {
      best = j;
      proposal.schedules = std::move(waits);
      proposal.found = true;
      proposal.method = PlanMethod::Diagram;
      for (const TeamGroup& g : diagram.groups)
        if (g.robots.size() > 1 &&
            std::find(group.begin(), group.end(), g.robots.front()) != group.end())
          proposal.search = std::max(proposal.search, g.profile.method);
    }
  }
  proposal.performanceIndex = proposal.found ? best : 0.0;
  ownProposal_ = proposal;
  proposals_[id_] = std::make_shared<const ProposalMessage>(proposal);
}

void RobotAgent::sendProposal(MessageBus& bus) {
  if (!inScope()) return;  // a round that does not re-coordinate it: nothing to propose
  bus.broadcast(id_, ownProposal_.startTime, ownProposal_);
}

double RobotAgent::adopt() {
  heard_.clear();
  for (const auto& [sender, shared] : proposals_) {
    const ProposalMessage& p = *shared;
    if (p.group == ownProposal_.group && !p.abstained && p.group.size() > 1)
      heard_.push_back({sender, p.found, p.performanceIndex, p.method, p.ordersTried});
  }
  const bool inSpaceTime =
      std::find(spacetimeGroup_.begin(), spacetimeGroup_.end(), id_) != spacetimeGroup_.end();
  // the space-time group's proposals (every agent heard them): minimum J, ties lowest proposer
  std::shared_ptr<const ProposalMessage> bestSpaceTime;
  if (!spacetimeGroup_.empty())
    for (const auto& [sender, shared] : proposals_) {
      const ProposalMessage& p = *shared;
      if (p.group != spacetimeGroup_ || !p.found || p.abstained) continue;
      if (bestSpaceTime == nullptr || p.performanceIndex < bestSpaceTime->performanceIndex)
        bestSpaceTime = shared;
    }
  if (local_ != nullptr) {
    // only the groups that changed (and those they met) were planned; when their space-time
    // group found no plan among the others' schedules, the round is run for the whole team
    if (!spacetimeGroup_.empty() && bestSpaceTime == nullptr) {
      wantsFullRound_ = true;
      return 0.0;
    }
    if (!inScope()) return 0.0;  // it keeps what it does
  }
  if (incremental_) {
    // only the robots that repaired were planned; the others keep what they do
    if (bestSpaceTime == nullptr) {
      wantsFullRound_ = true;  // the round is run again for the whole team
      return 0.0;
    }
    if (inSpaceTime) {
      adopted_ = bestSpaceTime;
      const auto k = static_cast<std::size_t>(
          std::find(adopted_->group.begin(), adopted_->group.end(), id_) - adopted_->group.begin());
      followSchedule(adopted_->schedules[k], "spacetime");
      if (mode_ == RobotMode::Deadlocked) mode_ = follower_.done() ? doneMode() : RobotMode::Moving;
      deadlocked_ = false;
      return adopted_->group.front() == id_ ? adopted_->performanceIndex : 0.0;
    }
    return 0.0;
  }
  if (!spacetimeGroup_.empty() && bestSpaceTime == nullptr) {
    adoptFallback(coordination_);
  } else if (inSpaceTime) {
    adopted_ = bestSpaceTime;
    const auto k = static_cast<std::size_t>(
        std::find(adopted_->group.begin(), adopted_->group.end(), id_) - adopted_->group.begin());
    followSchedule(adopted_->schedules[k],
                   adopted_->method == PlanMethod::Diagram ? "waits" : "spacetime");
    if (mode_ == RobotMode::Deadlocked) mode_ = follower_.done() ? doneMode() : RobotMode::Moving;
    deadlocked_ = false;
  } else {
    // minimum J over the proposals for its own group; ties: the lowest proposer id (map order)
    std::shared_ptr<const ProposalMessage> best;
    for (const auto& [sender, shared] : proposals_) {
      const ProposalMessage& p = *shared;
      if (p.group != ownProposal_.group || !p.found) continue;
      if (best == nullptr || p.performanceIndex < best->performanceIndex) best = shared;
    }
    adoptWaitsOnly(best);
  }
  // the team's J counts each group once (by its lowest id); a robot alone adds its path's cost
  return !adopted_->group.empty() && adopted_->group.front() == id_ && adopted_->found
             ? adopted_->performanceIndex
             : 0.0;
}

void RobotAgent::adoptWaitsOnly(std::shared_ptr<const ProposalMessage> best) {
  plannedHalts_.clear();
  onSchedule_ = false;
  holds_.clear();
  adopted_ = best != nullptr ? best : std::make_shared<const ProposalMessage>(ownProposal_);
  if (deadlocked_ && (mode_ == RobotMode::Moving || mode_ == RobotMode::Halted)) {
    mode_ = RobotMode::Deadlocked;  // halted until a later round finds it a way
  } else if (!deadlocked_ && mode_ == RobotMode::Deadlocked) {
    mode_ = follower_.done() ? doneMode() : RobotMode::Moving;
  }
  const auto me = std::find(adopted_->group.begin(), adopted_->group.end(), id_);
  if (best != nullptr && adopted_->group.size() > 1 && me != adopted_->group.end()) {
    const auto& steps =
        adopted_->haltedSteps[static_cast<std::size_t>(me - adopted_->group.begin())];
    for (int m : steps) {
      const double from = adopted_->startTime + m * adopted_->stepSeconds;
      const double to = from + adopted_->stepSeconds;
      if (!plannedHalts_.empty() && std::abs(plannedHalts_.back().second - from) < kTimeEpsilon)
        plannedHalts_.back().second = to;  // consecutive halted moves form one halt
      else
        plannedHalts_.push_back({from, to});
    }
  }
}

std::shared_ptr<const FallbackInputs> RobotAgent::fallbackInputs() {
  // every agent asks it of the same messages: computed once per round
  const std::vector<RobotTrack>* const tracksKey = roundTracks_.get();
  const std::string key(reinterpret_cast<const char*>(&tracksKey), sizeof tracksKey);
  return memos().fallbackInputs.get(key, [&] {
    FallbackInputs in;
    const Grid<std::uint8_t>& prior = belief_.prior();
    in.others = Grid<std::uint8_t>(prior.width(), prior.height(), 0);
    const auto put = [&in](const auto& value) {
      in.key.append(reinterpret_cast<const char*>(&value), sizeof value);
    };
    for (const RobotTrack& t : *roundTracks_) {
      const PathMessage& m = t.robot == id_ ? *ownPath_ : *othersPaths_.at(t.robot);
      if (!m.movable || m.model == nullptr) {
        in.others[cellContaining(t.points.front())] = 1;  // halted for good: an obstacle
        put(t.robot);
        continue;
      }
      for (int y = 0; y < prior.height(); ++y)
        for (int x = 0; x < prior.width(); ++x)
          if (m.model->graph.isBlocked({x, y})) in.others.at(x, y) = 1;
      FallbackRobot r;
      r.robot = t.robot;
      r.position = t.points.front();
      r.start = m.anchor;
      r.goal = m.model->goal;
      r.speed = t.speed;
      r.size = t.size;
      put(r.robot);
      put(r.position.x());
      put(r.position.y());
      put(r.start);
      put(r.goal);
      put(r.speed);
      put(r.size);
      in.robots.push_back(r);
    }
    in.blocked = prior;
    for (std::size_t i = 0; i < in.blocked.data().size(); ++i)
      in.blocked[i] = static_cast<std::uint8_t>(in.blocked[i] | in.others[i]);
    return in;
  });
}

void RobotAgent::adoptFallback(const CoordinationSpec& weights) {
  // every agent asks the same question of the same messages: the whole team on the grid, on
  // the robots' maps and its own belief (the shared prior and what it sensed)
  const std::shared_ptr<const FallbackInputs> inputs = fallbackInputs();
  const std::vector<FallbackRobot>& robots = inputs->robots;
  Grid<std::uint8_t> blocked = inputs->blocked;
  std::string key(reinterpret_cast<const char*>(&inputs), sizeof inputs);
  const auto put = [&key](const auto& value) {
    key.append(reinterpret_cast<const char*>(&value), sizeof value);
  };
  for (const Cell& c : belief_.differingCells()) {
    const auto i = static_cast<std::size_t>(blocked.index(c));
    const auto value = static_cast<std::uint8_t>(belief_[c] | inputs->others[i]);
    if (value == blocked[i]) continue;
    blocked[i] = value;
    put(c);
    put(value);
  }
  const double start = ownProposal_.startTime;
  put(start);
  const auto plan = memos().fallbacks.get(key, [&] {
    FallbackLimits limits;
    limits.maxMemoryBytes = std::size_t{256} << 20;  // a hard instance gives up in seconds
    return planGridFallback(blocked, robots, weights.safetyMargin, start, limits);
  });
  ProposalMessage adopted;
  adopted.startTime = start;
  adopted.method = PlanMethod::Fallback;
  adopted.found = plan->found;
  adopted.reason = plan->reason;
  for (const FallbackRobot& r : robots) adopted.group.push_back(r.robot);
  if (plan->found) {
    std::vector<double> priorities;
    for (const RobotTrack& t : *roundTracks_)
      for (const FallbackRobot& r : robots)
        if (r.robot == t.robot) priorities.push_back(t.priority);
    adopted.performanceIndex = scheduleCostOf(plan->paths, priorities, weights);
    adopted.schedules = plan->paths;
    for (std::size_t k = 0; k < robots.size(); ++k)
      if (robots[k].robot == id_) {
        adopted_ = std::make_shared<const ProposalMessage>(adopted);
        followSchedule(plan->paths[k], "fallback");
        if (mode_ == RobotMode::Deadlocked)
          mode_ = follower_.done() ? doneMode() : RobotMode::Moving;
        deadlocked_ = false;
        return;
      }
    adopted_ = std::make_shared<const ProposalMessage>(
        adopted);  // it stands still for good; nothing to follow
    return;
  }
  // no plan exists for the group: it halts where it stands; the others wait around it
  const bool inGroup =
      std::find(spacetimeGroup_.begin(), spacetimeGroup_.end(), id_) != spacetimeGroup_.end();
  if (inGroup) {
    deadlocked_ = true;
    blockedGroup_ = spacetimeGroup_;
    adopted = ownProposal_;
    adopted.found = false;
    adopted.method = PlanMethod::Fallback;
    adopted.reason = plan->reason;
    adopted.deadlocked = true;
    adopted_ = std::make_shared<const ProposalMessage>(adopted);
    plannedHalts_.clear();
    holds_.clear();
    onSchedule_ = false;
    if (mode_ == RobotMode::Moving || mode_ == RobotMode::Halted) mode_ = RobotMode::Deadlocked;
    return;
  }
  auto parkedShared = std::make_shared<std::vector<RobotTrack>>(*roundTracks_);
  std::vector<RobotTrack>& parkedTracks = *parkedShared;
  for (RobotTrack& t : parkedTracks)
    if (std::find(spacetimeGroup_.begin(), spacetimeGroup_.end(), t.robot) != spacetimeGroup_.end())
      t = makeTrack(t.robot, {t.points.front()}, t.speed, t.size, t.priority);
  const auto parked = memos().parked.get(key, [&] {
    std::vector<TeamGroup> blockedGroups;
    return planWithDeadlocksParked(parkedTracks, weights, blockedGroups, nullptr);
  });
  proposeWaitsOnly(*parked, {}, parkedShared, start);
  adoptWaitsOnly(std::make_shared<const ProposalMessage>(ownProposal_));
}

void RobotAgent::followSchedule(const TimedPath& schedule, const char* reason) {
  if (mode_ == RobotMode::Trapped) return;  // it stands inside an obstacle for good
  plannedHalts_.clear();
  holds_.clear();
  nextHold_ = 0;
  onSchedule_ = true;
  std::vector<Vec2> waypoints;
  double s = 0.0;
  for (std::size_t i = 0; i < schedule.points.size(); ++i) {
    const TimedPoint& p = schedule.points[i];
    if (waypoints.empty()) {
      waypoints.push_back(p.position);
    } else if ((p.position - waypoints.back()).norm() > 1e-12) {
      s += (p.position - waypoints.back()).norm();
      waypoints.push_back(p.position);
    } else if (i > 0) {
      // a halt here until p.time
      holds_.push_back({s, p.time});
      const double from = schedule.points[i - 1].time;
      if (!plannedHalts_.empty() && std::abs(plannedHalts_.back().second - from) < kTimeEpsilon)
        plannedHalts_.back().second = p.time;
      else
        plannedHalts_.push_back({from, p.time});
    }
  }
  const std::vector<Vec2> before = follower_.remainingFrom(waypoints.front());
  const bool changed = before != waypoints;
  follower_.setPath(waypoints);
  if (changed && waypoints.size() > 1) {
    PathRecord record;
    record.time = schedule.points.front().time;
    record.reason = reason;
    for (std::size_t i = 1; i < waypoints.size(); ++i)
      record.cells.push_back(cellContaining(waypoints[i]));
    record.cost = s;
    paths_.push_back(std::move(record));
  }
  if (mode_ == RobotMode::Arrived && !follower_.done()) mode_ = RobotMode::Moving;
}

Vec2 RobotAgent::command(const Vec2& position, double time, double dt) {
  if (mode_ != RobotMode::Moving && mode_ != RobotMode::Halted) return Vec2::Zero();
  if (onSchedule_) {
    // halts of a schedule are tied to where they happen: it walks to the halt point, waits
    // there until the halt ends (a late robot does not wait)
    while (nextHold_ < holds_.size() && time + kTimeEpsilon >= holds_[nextHold_].until) ++nextHold_;
    const double stopAt =
        nextHold_ < holds_.size() ? holds_[nextHold_].s : std::numeric_limits<double>::infinity();
    if (follower_.progress() >= stopAt - kLengthEpsilon) {
      mode_ = RobotMode::Halted;
      return Vec2::Zero();
    }
    mode_ = RobotMode::Moving;
    return follower_.command(position, dt, false, stopAt);
  }
  for (const auto& [from, to] : plannedHalts_)
    if (time + kTimeEpsilon >= from && time + kTimeEpsilon < to) {
      mode_ = RobotMode::Halted;
      return Vec2::Zero();
    }
  mode_ = RobotMode::Moving;
  return follower_.command(position, dt, false);  // arrival: settle() after the physics step
}

void RobotAgent::settle(const Vec2& position) {
  atGoal_ = (position - centreOf(spec_.goal)).norm() <= kArrivalTolerance;
  if (mode_ == RobotMode::Moving && follower_.done() && atGoal_) mode_ = RobotMode::Arrived;
}

void RobotAgent::trap() {
  mode_ = RobotMode::Trapped;
  trappedSinceRound_ = true;
  follower_.setPath({});
  plannedHalts_.clear();
  holds_.clear();
  nextHold_ = 0;
  onSchedule_ = false;
  deadlocked_ = false;
}

}  // namespace fleet
