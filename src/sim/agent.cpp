#include "fleet/sim/agent.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>

#include "fleet/coordination/collision_check.hpp"
#include "fleet/coordination/grid_fallback.hpp"
#include "fleet/coordination/local_round.hpp"
#include "fleet/coordination/spacetime_team.hpp"
#include "fleet/coordination/team_coordination.hpp"
#include "fleet/core/tolerances.hpp"

namespace fleet {
namespace {

// In a space-time proposal, a robot not planned yet is taken to stand where it is for this
// long, so those planned before it do not run it over at once (measured on the MAPF
// instances: at N = 150-200 it turns fallback plans into space-time plans).
constexpr double kStartHoldSeconds = 1.0;

}  // namespace

RobotAgent::RobotAgent(int id, const WorldSpec& world, std::shared_ptr<const PriorMaps> priors)
    : robot_(id, world, std::move(priors)),
      team_(id),
      coordination_(world.coordination),
      pad_(1.5 * world.sim.dt) {}

void RobotAgent::planInitial(double time, MessageBus& bus) {
  const std::vector<Vec2> waypoints = robot_.planInitial(time);
  if (!waypoints.empty()) broadcastAdopted(waypoints, time, bus);
}

bool RobotAgent::senseAndRepair(const WorldProbe& world, const Vec2& position, double time,
                                MessageBus& bus) {
  const OwnRobot::Repair repair = robot_.senseAndRepair(world, position, time);
  if (!repair.path.empty()) broadcastAdopted(repair.path, time, bus);
  return repair.repaired;
}

void RobotAgent::broadcastAdopted(const std::vector<Vec2>& waypoints, double time,
                                  MessageBus& bus) {
  if (coordination_.strategy == CoordinationSpec::Strategy::None) return;  // nobody listens
  PathMessage message;
  message.speed = robot_.spec().speed;
  message.size = robot_.spec().size;
  message.replanned = robot_.paths().size() > 1;
  message.path = timedWaypoints(waypoints, time, robot_.spec().speed);
  bus.broadcast(robot_.id(), time, std::move(message));
}

void RobotAgent::broadcastRemainingPath(const Vec2& position, double time, MessageBus& bus) {
  PathMessage message = robot_.beginRound(position, time);
  // with whom it was coordinated (a round that re-coordinates only what changed needs it)
  if (team_.round().adopted != nullptr) message.group = team_.round().adopted->group;
  if (message.group.empty()) message.group = {robot_.id()};
  team_.keepOwnPath(bus.broadcast(robot_.id(), time, std::move(message)));
}

void RobotAgent::propose(const Vec2& /*position: its broadcast path starts there*/, double time,
                         const CoordinationSpec& weights, bool full) {
  RoundConclusion& round = team_.round();
  const int id = robot_.id();
  team_.clearProposals();
  round.forgetRound();
  round.tracks = team_.tracks();
  const std::vector<RobotTrack>& all = *round.tracks;
  // the tracks' memo answer stands for their bytes in the keys below (one answer per content)
  const std::vector<RobotTrack>* const tracksKey = round.tracks.get();
  const bool waitsOnly = weights.strategy == CoordinationSpec::Strategy::VelocityOnly;
  if (!full && !waitsOnly && proposeRepaired(all, time, weights)) return;
  if (!full && proposeLocal(round.tracks, time, weights)) return;
  if (waitsOnly) {
    // the report's method: waits only; robots of groups without a profile parked; every
    // agent asks it of the same tracks: computed once
    const std::string key(reinterpret_cast<const char*>(&tracksKey), sizeof tracksKey);
    const std::shared_ptr<const VelocityPlan> velocity = team_.memos().velocity.get(key, [&] {
      VelocityPlan v;
      v.predicted = findCollisions(all, weights.safetyMargin);
      GroupCache cache;
      v.plan = planWithDeadlocksParked(all, weights, v.blocked, &cache);
      return v;
    });
    round.predicted =
        std::shared_ptr<const std::vector<CollisionFinding>>(velocity, &velocity->predicted);
    proposeWaitsOnly(velocity->plan, velocity->blocked, round.tracks, time);
    return;
  }
  // every agent splits the same team from the same messages: computed once
  std::vector<int> immovable;
  std::string key(reinterpret_cast<const char*>(&tracksKey), sizeof tracksKey);
  for (const RobotTrack& t : all) {
    const bool movable = t.robot == id ? !robot_.stuckForGood() : team_.pathOf(t.robot).movable;
    if (!movable) immovable.push_back(t.robot);
    key.push_back(movable ? 'm' : 'i');
  }
  round.split = team_.memos().splits.get(key, [&] { return splitTeam(all, weights, immovable); });
  round.predicted = std::shared_ptr<const std::vector<CollisionFinding>>(
      round.split, &round.split->diagram.predicted);
  round.spaceTimeGroup = round.split->spacetime;
  if (!team_.inSpaceTimeGroup()) {
    proposeWaitsOnly(round.split->diagram, {}, round.tracks, time);
    return;
  }
  proposeSpaceTime(all, time, weights);
}

void RobotAgent::proposeWaitsOnly(const TeamPlan& plan, const std::vector<TeamGroup>& blocked,
                                  const std::shared_ptr<const std::vector<RobotTrack>>& all,
                                  double time) {
  RoundConclusion& round = team_.round();
  const int id = robot_.id();
  ProposalMessage proposal;
  round.deadlocked = false;
  round.blockedGroup.clear();
  for (const TeamGroup& g : blocked)
    if (std::find(g.robots.begin(), g.robots.end(), id) != g.robots.end()) {
      round.deadlocked = true;
      round.blockedGroup = g.robots;
      proposal.reason = g.profile.reason;
      proposal.reasonRobots = g.profile.reasonRobots;
    }
  proposal.deadlocked = round.deadlocked;
  const TeamGroup* mine = plan.groupOf(id);
  proposal.startTime = time;
  proposal.stepSeconds = plan.stepSeconds;
  team_.clearGroupTracks();
  if (mine != nullptr && mine->robots.size() > 1) {
    proposal.group = mine->robots;
    team_.takeGroupTracks(all, mine->robots);
    proposal.found = mine->profile.profile.found;
    proposal.performanceIndex = mine->profile.profile.performanceIndex;
    proposal.haltedSteps = mine->profile.profile.haltedSteps;
    proposal.method = PlanMethod::Diagram;
    proposal.search = mine->profile.method;
    if (!round.deadlocked) {
      proposal.reason = mine->profile.reason;
      proposal.reasonRobots = mine->profile.reasonRobots;
    }
  } else {
    proposal.group = {id};
    proposal.found = true;
    proposal.method = PlanMethod::Alone;
    if (mine != nullptr) proposal.performanceIndex = mine->profile.profile.performanceIndex;
  }
  team_.keepOwnProposal(proposal);
}

bool RobotAgent::proposeRepaired(const std::vector<RobotTrack>& all, double time,
                                 const CoordinationSpec& weights) {
  // the robots that repaired, if some did and some did not, and each of them was planned in
  // space-time; the others keep their schedules (a waits-only group re-coordinates from
  // where everyone stands, as the report has it)
  std::vector<int> repaired;
  std::vector<TimedPath> kept;
  for (const RobotTrack& t : all) {
    const bool mine = t.robot == robot_.id();
    const bool did = mine ? robot_.repairedThisRound() : team_.pathOf(t.robot).repaired;
    const bool planned = mine ? robot_.onSchedule() : team_.pathOf(t.robot).onSchedule;
    if (did && !planned) return false;
    const bool movable = mine ? !robot_.stuckForGood() : team_.pathOf(t.robot).movable;
    if (did && movable)
      repaired.push_back(t.robot);
    else
      kept.push_back(mine ? robot_.scheduleFrom(t.points.front(), time)
                          : team_.pathOf(t.robot).schedule);
  }
  if (repaired.empty() || kept.empty()) return false;
  RoundConclusion& round = team_.round();
  round.onlyRepaired = true;
  round.spaceTimeGroup = repaired;
  round.predicted.reset();
  proposeSpaceTime(all, time, weights, &kept);
  return true;
}

bool RobotAgent::proposeLocal(const std::shared_ptr<const std::vector<RobotTrack>>& allShared,
                              double time, const CoordinationSpec& weights) {
  RoundConclusion& round = team_.round();
  if (round.adopted == nullptr) return false;  // the first round plans the whole team
  // every agent asks the same of the same messages (the tracks' payloads): computed once
  const std::vector<RobotTrack>* const tracksKey = allShared.get();
  const std::string key(reinterpret_cast<const char*>(&tracksKey), sizeof tracksKey);
  const auto local = team_.memos().locals.get(key, [&] {
    std::vector<KeptRobot> kept;
    for (const RobotTrack& t : *allShared) {
      const PathMessage& m = team_.pathOf(t.robot);
      kept.push_back({m.schedule, m.group, m.touched, m.movable});
    }
    return planLocalRound(*allShared, kept, weights, time);
  });
  if (local->robots.empty() || local->everyone) return false;
  round.local = local;
  round.split = std::shared_ptr<const TeamSplit>(local, &local->split);
  round.predicted = std::shared_ptr<const std::vector<CollisionFinding>>(local, &local->predicted);
  round.spaceTimeGroup = local->split.spacetime;
  if (!team_.inScope()) return true;  // it keeps its schedule
  if (weights.strategy == CoordinationSpec::Strategy::VelocityOnly) {
    proposeWaitsOnly(local->split.diagram, local->blocked, local->tracks, time);
  } else if (!team_.inSpaceTimeGroup()) {
    proposeWaitsOnly(local->split.diagram, {}, local->tracks, time);
  } else {
    proposeSpaceTime(*local->tracks, time, weights, &local->kept);
  }
  return true;
}

void RobotAgent::proposeSpaceTime(const std::vector<RobotTrack>& all, double time,
                                  const CoordinationSpec& weights,
                                  const std::vector<TimedPath>* keptSchedules) {
  RoundConclusion& round = team_.round();
  const int id = robot_.id();
  const std::vector<int>& group = round.spaceTimeGroup;
  ProposalMessage proposal;
  proposal.group = group;
  proposal.startTime = time;
  proposal.method = PlanMethod::SpaceTime;
  round.deadlocked = false;
  team_.takeGroupTracks(round.tracks, group);
  const auto rank = static_cast<int>(std::find(group.begin(), group.end(), id) - group.begin());
  // the group's first `proposers` members propose; the rest, and robots outside the group
  // (after repairs everyone takes part in the round), abstain
  if (rank >= weights.proposers || rank == static_cast<int>(group.size())) {
    proposal.abstained = true;
    team_.keepOwnProposal(proposal);
    return;
  }
  // the robots to plan, as their messages (and its own memory) describe them
  std::vector<SpaceTimeRobot> robots;
  std::vector<double> priorities;
  for (int r : group) {
    SpaceTimeRobot robot;
    robot.robot = r;
    const RobotTrack& track = team_.groupTrack(robots.size());
    robot.position = track.points.front();
    robot.speed = track.speed;
    robot.size = track.size;
    robot.priority = track.priority;
    if (r == id) {
      const auto [cell, heading] = robot_.spaceTimeAnchor(track.points.front());
      robot.anchor = cell;
      robot.heading = heading;
      robot.model = robot_.costToGo();
    } else {
      const PathMessage& m = team_.pathOf(r);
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
  const TeamPlan& diagram = round.split ? round.split->diagram : kNoPlan;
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
      shuffledOrder(robots, rank == 0 ? 0u : static_cast<unsigned>(id) + 1u);
  const BeliefMap& belief = robot_.belief();
  const SpaceTimeTeamPlan plan =
      planTeamSpaceTime(robots, fixed, order, belief.width(), belief.height(), options);
  proposal.ordersTried = plan.ordersTried;
  double best = std::numeric_limits<double>::infinity();
  if (plan.found) {
    best = scheduleCostOf(plan.paths, priorities, weights);
    proposal.schedules = plan.paths;
    proposal.found = true;
  } else {
    proposal.reason = plan.reason;
  }
  if (round.split && round.split->diagramFound) {
    // the waits-only plan of these groups, if it is cheaper (the better J wins)
    std::vector<TimedPath> waits;
    for (int r : group)
      for (const TeamGroup& g : diagram.groups)
        for (std::size_t k = 0; k < g.robots.size(); ++k)
          if (g.robots[k] == r)
            waits.push_back(timedPathOf(team_.groupTrack(waits.size()),
                                        g.profile.profile.haltedSteps[k], time,
                                        diagram.stepSeconds));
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
  team_.keepOwnProposal(proposal);
}

void RobotAgent::sendProposal(MessageBus& bus) {
  if (!team_.inScope()) return;  // a round that does not re-coordinate it: nothing to propose
  bus.broadcast(robot_.id(), team_.ownProposal().startTime, team_.ownProposal());
}

void RobotAgent::followScheduleOf(std::shared_ptr<const ProposalMessage> proposal, std::size_t k,
                                  const char* reason) {
  RoundConclusion& round = team_.round();
  round.adopted = std::move(proposal);
  robot_.followSchedule(round.adopted->schedules[k], reason);
  robot_.unpark();
  round.deadlocked = false;
}

double RobotAgent::adopt() {
  RoundConclusion& round = team_.round();
  const int id = robot_.id();
  team_.noteHeardProposals();
  const bool inSpaceTime = team_.inSpaceTimeGroup();
  // the space-time group's proposals (every agent heard them): minimum J, ties lowest proposer
  std::shared_ptr<const ProposalMessage> bestSpaceTime;
  if (!round.spaceTimeGroup.empty()) bestSpaceTime = team_.bestProposal(round.spaceTimeGroup);
  const auto rankIn = [id](const ProposalMessage& p) {
    return static_cast<std::size_t>(std::find(p.group.begin(), p.group.end(), id) -
                                    p.group.begin());
  };
  if (round.local != nullptr) {
    // only the groups that changed (and those they met) were planned; when their space-time
    // group found no plan among the others' schedules, the round is run for the whole team
    if (!round.spaceTimeGroup.empty() && bestSpaceTime == nullptr) {
      round.wantsFullRound = true;
      return 0.0;
    }
    if (!team_.inScope()) return 0.0;  // it keeps what it does
  }
  if (round.onlyRepaired) {
    // only the robots that repaired were planned; the others keep what they do
    if (bestSpaceTime == nullptr) {
      round.wantsFullRound = true;  // the round is run again for the whole team
      return 0.0;
    }
    if (inSpaceTime) {
      followScheduleOf(bestSpaceTime, rankIn(*bestSpaceTime), "spacetime");
      return round.adopted->group.front() == id ? round.adopted->performanceIndex : 0.0;
    }
    return 0.0;
  }
  if (!round.spaceTimeGroup.empty() && bestSpaceTime == nullptr) {
    adoptFallback(coordination_);
  } else if (inSpaceTime) {
    followScheduleOf(bestSpaceTime, rankIn(*bestSpaceTime),
                     bestSpaceTime->method == PlanMethod::Diagram ? "waits" : "spacetime");
  } else {
    // minimum J over the proposals for its own group; ties: the lowest proposer id
    adoptWaitsOnly(team_.bestProposal(team_.ownProposal().group));
  }
  // the team's J counts each group once (by its lowest id); a robot alone adds its path's cost
  const ProposalMessage& adopted = *round.adopted;
  return !adopted.group.empty() && adopted.group.front() == id && adopted.found
             ? adopted.performanceIndex
             : 0.0;
}

void RobotAgent::adoptWaitsOnly(std::shared_ptr<const ProposalMessage> best) {
  RoundConclusion& round = team_.round();
  const int id = robot_.id();
  round.adopted =
      best != nullptr ? best : std::make_shared<const ProposalMessage>(team_.ownProposal());
  if (round.deadlocked)
    robot_.park();  // halted until a later round finds it a way
  else
    robot_.unpark();
  std::vector<std::pair<double, double>> halts;
  const ProposalMessage& adopted = *round.adopted;
  const auto me = std::find(adopted.group.begin(), adopted.group.end(), id);
  if (best != nullptr && adopted.group.size() > 1 && me != adopted.group.end()) {
    const auto& steps = adopted.haltedSteps[static_cast<std::size_t>(me - adopted.group.begin())];
    for (int m : steps) {
      const double from = adopted.startTime + m * adopted.stepSeconds;
      const double to = from + adopted.stepSeconds;
      if (!halts.empty() && std::abs(halts.back().second - from) < kTimeEpsilon)
        halts.back().second = to;  // consecutive halted moves form one halt
      else
        halts.push_back({from, to});
    }
  }
  robot_.followHalts(std::move(halts));
}

std::shared_ptr<const FallbackInputs> RobotAgent::fallbackInputs() {
  // every agent asks it of the same messages: computed once per round
  const std::shared_ptr<const std::vector<RobotTrack>>& tracks = team_.round().tracks;
  const std::vector<RobotTrack>* const tracksKey = tracks.get();
  const std::string key(reinterpret_cast<const char*>(&tracksKey), sizeof tracksKey);
  return team_.memos().fallbackInputs.get(key, [&] {
    FallbackInputs in;
    const Grid<std::uint8_t>& prior = robot_.belief().prior();
    in.others = Grid<std::uint8_t>(prior.width(), prior.height(), 0);
    const auto put = [&in](const auto& value) {
      in.key.append(reinterpret_cast<const char*>(&value), sizeof value);
    };
    for (const RobotTrack& t : *tracks) {
      const PathMessage& m = team_.pathOf(t.robot);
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
      r.start = m.anchor;  // the cell it heads for (settled below)
      r.goal = m.model->goal;
      r.speed = t.speed;
      r.size = t.size;
      in.robots.push_back(r);
    }
    settleFallbackStarts(in.robots);
    put(in.robots.size());
    for (const FallbackRobot& r : in.robots) {
      put(r.robot);
      put(r.position.x());
      put(r.position.y());
      put(r.start);
      put(r.goal);
      put(r.speed);
      put(r.size);
    }
    in.blocked = prior;
    for (std::size_t i = 0; i < in.blocked.data().size(); ++i)
      in.blocked[i] = static_cast<std::uint8_t>(in.blocked[i] | in.others[i]);
    return in;
  });
}

void RobotAgent::adoptFallback(const CoordinationSpec& weights) {
  RoundConclusion& round = team_.round();
  const int id = robot_.id();
  const BeliefMap& belief = robot_.belief();
  // every agent asks the same question of the same messages: the whole team on the grid, on
  // the robots' maps and its own belief (the shared prior and what it sensed)
  const std::shared_ptr<const FallbackInputs> inputs = fallbackInputs();
  const std::vector<FallbackRobot>& robots = inputs->robots;
  Grid<std::uint8_t> blocked = inputs->blocked;
  std::string key(reinterpret_cast<const char*>(&inputs), sizeof inputs);
  const auto put = [&key](const auto& value) {
    key.append(reinterpret_cast<const char*>(&value), sizeof value);
  };
  for (const Cell& c : belief.differingCells()) {
    const auto i = static_cast<std::size_t>(blocked.index(c));
    const auto value = static_cast<std::uint8_t>(belief[c] | inputs->others[i]);
    if (value == blocked[i]) continue;
    blocked[i] = value;
    put(c);
    put(value);
  }
  const double start = team_.ownProposal().startTime;
  put(start);
  const auto plan = team_.memos().fallbacks.get(key, [&] {
    FallbackLimits limits;
    limits.maxMemoryBytes = std::size_t{256} << 20;  // a hard instance gives up in seconds
    return planGridFallback(blocked, robots, weights.safetyMargin, start, limits);
  });
  ProposalMessage adopted;
  adopted.startTime = start;
  adopted.method = PlanMethod::Fallback;
  adopted.found = plan->found;
  adopted.reason = plan->reason;
  adopted.reasonRobots = plan->reasonRobots;
  for (const FallbackRobot& r : robots) adopted.group.push_back(r.robot);
  if (plan->found) {
    std::vector<double> priorities;
    for (const RobotTrack& t : *round.tracks)
      for (const FallbackRobot& r : robots)
        if (r.robot == t.robot) priorities.push_back(t.priority);
    adopted.performanceIndex = scheduleCostOf(plan->paths, priorities, weights);
    adopted.schedules = plan->paths;
    for (std::size_t k = 0; k < robots.size(); ++k)
      if (robots[k].robot == id) {
        followScheduleOf(std::make_shared<const ProposalMessage>(adopted), k, "fallback");
        return;
      }
    // it stands still for good; nothing to follow
    round.adopted = std::make_shared<const ProposalMessage>(adopted);
    return;
  }
  // no plan exists for the group: it halts where it stands; the others wait around it
  if (team_.inSpaceTimeGroup()) {
    round.deadlocked = true;
    round.blockedGroup = round.spaceTimeGroup;
    adopted = team_.ownProposal();
    adopted.found = false;
    adopted.method = PlanMethod::Fallback;
    adopted.reason = plan->reason;
    adopted.reasonRobots = plan->reasonRobots;
    adopted.deadlocked = true;
    round.adopted = std::make_shared<const ProposalMessage>(adopted);
    robot_.followHalts({});
    robot_.park();
    return;
  }
  auto parkedShared = std::make_shared<std::vector<RobotTrack>>(*round.tracks);
  std::vector<RobotTrack>& parkedTracks = *parkedShared;
  for (RobotTrack& t : parkedTracks)
    if (std::find(round.spaceTimeGroup.begin(), round.spaceTimeGroup.end(), t.robot) !=
        round.spaceTimeGroup.end())
      t = makeTrack(t.robot, {t.points.front()}, t.speed, t.size, t.priority);
  const auto parked = team_.memos().parked.get(key, [&] {
    std::vector<TeamGroup> blockedGroups;
    return planWithDeadlocksParked(parkedTracks, weights, blockedGroups, nullptr);
  });
  proposeWaitsOnly(*parked, {}, parkedShared, start);
  adoptWaitsOnly(std::make_shared<const ProposalMessage>(team_.ownProposal()));
}

void RobotAgent::trap() {
  robot_.trap();
  team_.round().deadlocked = false;
}

}  // namespace fleet
