#include "fleet/sim/coordination_round.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "fleet/coordination/timed_path.hpp"
#include "fleet/core/tolerances.hpp"
#include "fleet/sim/simulation.hpp"

// The record of each coordination round and what the summary derives from the rounds:
// the groups in force, waits_for and detours.

namespace fleet {
namespace {

constexpr double kMinHalt = 1e-6;  // s: shorter standstills are not halts

bool inList(const std::vector<int>& ids, int id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

bool stoppedForGood(RobotMode m) {
  return m == RobotMode::Unreachable || m == RobotMode::Deadlocked;
}

// the halts of a schedule: standstills of at least kMinHalt before its end
std::vector<RoundHalt> haltsOf(const TimedPath& plan) {
  std::vector<RoundHalt> out;
  for (std::size_t k = 1; k < plan.points.size(); ++k) {
    const TimedPoint& a = plan.points[k - 1];
    const TimedPoint& b = plan.points[k];
    if ((b.position - a.position).norm() > kLengthEpsilon || b.time - a.time < kMinHalt) continue;
    if (!out.empty() && std::abs(out.back().to - a.time) < kTimeEpsilon &&
        (out.back().place - a.position).norm() < kLengthEpsilon)
      out.back().to = b.time;
    else
      out.push_back({a.time, b.time, a.position, {}});
  }
  return out;
}

// `plan` with the halt [from, to] left out: from `from` on it goes on at once, the rest of
// its schedule brought forward by the halt's length
TimedPath withoutHalt(const TimedPath& plan, const RoundHalt& halt) {
  TimedPath out;
  out.robot = plan.robot;
  out.size = plan.size;
  const double d = halt.to - halt.from;
  for (const TimedPoint& p : plan.points) {
    if (p.time < halt.from - 1e-12) {
      out.points.push_back(p);
    } else if (p.time >= halt.to - 1e-12) {
      out.points.push_back({p.position, p.time - d});
    }
  }
  if (out.points.empty() || out.points.back().time < halt.from - 1e-12)
    out.points.push_back({halt.place, halt.from});
  std::stable_sort(out.points.begin(), out.points.end(),
                   [](const TimedPoint& a, const TimedPoint& b) { return a.time < b.time; });
  return out;
}

// the cells of a path's waypoints at cell centres, consecutive repeats merged
std::vector<Cell> centreCells(const std::vector<Vec2>& points) {
  std::vector<Cell> out;
  for (const Vec2& p : points) {
    const Cell c = cellContaining(p);
    if ((centreOf(c) - p).norm() > 1e-6) continue;
    if (out.empty() || !(out.back() == c)) out.push_back(c);
  }
  return out;
}

// length of a cell sequence (centre to centre)
double lengthOf(std::vector<Cell>::const_iterator from, std::vector<Cell>::const_iterator to) {
  double total = 0.0;
  for (auto c = from; c != to && std::next(c) != to; ++c)
    total += (centreOf(*std::next(c)) - centreOf(*c)).norm();
  return total;
}

// a plan leaves the D* path `dstar` (its cells, start to goal) when its centre cells start off
// the path, or, from the path cell they start at, go another and longer way than the path's
// (another way of the same length is one of the D* path's equals, not a detour)
bool leavesPath(const std::vector<Cell>& plan, const std::vector<Cell>& dstar) {
  if (plan.empty()) return false;
  std::vector<Cell> path;
  for (Cell c : dstar)
    if (path.empty() || !(path.back() == c)) path.push_back(c);
  const auto at = std::find(path.begin(), path.end(), plan.front());
  if (at == path.end()) return true;
  if (std::equal(plan.begin(), plan.end(), at, path.end())) return false;
  return lengthOf(plan.begin(), plan.end()) > lengthOf(at, path.end()) + 1e-6;
}

// every pair with at least one of `robots` whose tracks collide if nobody waits
std::vector<CollisionFinding> collisionsWith(const std::vector<RobotTrack>& tracks,
                                             const std::vector<int>& robots, double margin) {
  std::vector<CollisionFinding> out;
  for (std::size_t i = 0; i < tracks.size(); ++i)
    for (std::size_t j = i + 1; j < tracks.size(); ++j) {
      if (!inList(robots, tracks[i].robot) && !inList(robots, tracks[j].robot)) continue;
      const auto pair = findPairCollisions(tracks[i], tracks[j], margin);
      out.insert(out.end(), pair.begin(), pair.end());
    }
  std::stable_sort(out.begin(), out.end(),
                   [](const CollisionFinding& x, const CollisionFinding& y) {
                     if (x.robotA != y.robotA) return x.robotA < y.robotA;
                     if (x.robotB != y.robotB) return x.robotB < y.robotB;
                     return x.start < y.start;
                   });
  return out;
}

// the group `team` adopted in its last round, as the outputs record it
RoundGroup groupOf(const TeamView& team) {
  const ProposalMessage& p = team.adopted();
  RoundGroup g;
  g.robots = p.group;
  g.method = p.method;
  g.search = p.method == PlanMethod::Diagram ? p.search : CoordinationMethod::None;
  g.found = p.found;
  g.performanceIndex = p.performanceIndex;
  g.reason = p.reason;
  g.reasonRobots = p.reasonRobots;
  g.ordersTried = p.ordersTried;
  g.proposals = team.heardProposals();
  g.startTime = p.startTime;
  g.stepSeconds = p.method == PlanMethod::Diagram && !p.haltedSteps.empty() ? p.stepSeconds : 0.0;
  if (g.stepSeconds > 0.0) {
    g.haltedSteps = p.haltedSteps;
    g.tracks = team.groupTracks();
  }
  return g;
}

}  // namespace

const char* toString(RoundTrigger trigger) {
  switch (trigger) {
    case RoundTrigger::Start:
      return "start";
    case RoundTrigger::Repair:
      return "repair";
    case RoundTrigger::Trapped:
      return "trapped";
  }
  return "start";
}

double supersededAt(const std::vector<CoordinationRound>& rounds, std::size_t k, int robot) {
  for (std::size_t later = k + 1; later < rounds.size(); ++later)
    if (rounds[later].robots[static_cast<std::size_t>(robot)].replanned) return rounds[later].time;
  return std::numeric_limits<double>::infinity();
}

void Simulation::recordRound(const std::vector<Vec2>& positions, double now) {
  const double margin = world_.coordination.safetyMargin;
  const RobotAgent& first = *agents_.front();
  // the robots it re-coordinated when not the whole team
  const std::vector<int>* const scope = first.team().replannedRobots();
  CoordinationRound round;
  round.index = static_cast<int>(rounds_.size());
  round.time = now;
  round.trigger = rounds_.empty()        ? RoundTrigger::Start
                  : repairedNow_.empty() ? RoundTrigger::Trapped
                                         : RoundTrigger::Repair;
  if (round.trigger == RoundTrigger::Repair) round.repaired = repairedNow_;
  for (std::size_t i = 0; i < agents_.size(); ++i)
    if (agents_[i]->robot().mode() == RobotMode::Trapped)
      round.trapped.push_back(static_cast<int>(i));
  for (int r : round.repaired)
    if (agents_[r]->robot().mode() == RobotMode::Unreachable) round.unreachable.push_back(r);
  const bool onlyRepaired = first.team().round().onlyRepaired;
  round.scope = onlyRepaired ? "repaired" : scope != nullptr ? "groups" : "team";
  round.collisions = scope != nullptr ? collisionsWith(first.team().roundTracks(), *scope, margin)
                                      : first.team().predictedCollisions();
  round.performanceIndex = summary_.performanceIndex;
  const auto replanned = [&](int id) { return scope == nullptr || inList(*scope, id); };

  // the groups it planned: each as its lowest-id member adopted it; groups left without a
  // plan (deadlocked) as their lowest member saw them
  for (const auto& agent : agents_) {
    const int id = agent->robot().id();
    if (!replanned(id)) continue;
    const ProposalMessage& p = agent->team().adopted();
    const RoundConclusion& concluded = agent->team().round();
    if (concluded.deadlocked && !concluded.blockedGroup.empty() &&
        concluded.blockedGroup.front() == id && (p.group.size() < 2 || p.group.front() != id)) {
      RoundGroup g = groupOf(agent->team());
      g.robots = concluded.blockedGroup;
      g.found = false;
      g.performanceIndex = 0.0;
      g.stepSeconds = 0.0;
      g.haltedSteps.clear();
      g.tracks.clear();
      g.proposals.clear();
      round.groups.push_back(std::move(g));
      continue;
    }
    if (p.group.empty() || p.group.front() != id) continue;
    if (p.method == PlanMethod::Alone) continue;  // nothing coordinated
    round.groups.push_back(groupOf(agent->team()));
  }
  std::stable_sort(round.groups.begin(), round.groups.end(),
                   [](const RoundGroup& a, const RoundGroup& b) { return a.robots < b.robots; });

  // every robot's adopted plan from now on, its halts, whom each halt yields to, detours
  std::vector<TimedPath> plans;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    if (stoppedForGood(agents_[i]->robot().mode())) {
      TimedPath still;
      still.robot = static_cast<int>(i);
      still.size = world_.robots[i].size;
      still.points.push_back({positions[i], now});
      plans.push_back(std::move(still));
    } else {
      plans.push_back(agents_[i]->robot().scheduleFrom(positions[i], now));
    }
  }
  std::vector<PathBox> boxes;  // where each plan goes (footprint included)
  for (const TimedPath& p : plans) boxes.push_back(boxOf(p, now, 0.5 * p.size));
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const RobotAgent& agent = *agents_[i];
    RoundRobot robot;
    robot.robot = agent.robot().id();
    robot.replanned = replanned(agent.robot().id());
    robot.deadlocked = agent.robot().mode() == RobotMode::Deadlocked;
    if (robot.replanned) {
      robot.halts = haltsOf(plans[i]);
      for (RoundHalt& h : robot.halts) {
        const TimedPath without = withoutHalt(plans[i], h);
        const PathBox reach = boxOf(without, h.from, without.size + margin);
        for (std::size_t j = 0; j < plans.size(); ++j)
          if (j != i && reach.meets(boxes[j]) &&
              firstOverlap(without, plans[j], margin, h.from) >= 0.0)
            h.yieldsTo.push_back(static_cast<int>(j));
      }
      const ProposalMessage& p = agent.team().adopted();
      const bool rerouted =
          (p.method == PlanMethod::SpaceTime || p.method == PlanMethod::Fallback) && p.found &&
          inList(p.group, agent.robot().id());
      if (rerouted) {
        const PathRecord* dstar = nullptr;
        for (const PathRecord& r : agent.robot().paths())
          if (r.reason == "initial" || r.reason == "sensed") dstar = &r;
        std::vector<Vec2> points;
        for (const TimedPoint& q : plans[i].points) points.push_back(q.position);
        robot.detour = dstar != nullptr && leavesPath(centreCells(points), dstar->cells);
      }
      if (robot.detour) ++summary_.robots[i].detours;
    }
    round.robots.push_back(std::move(robot));
  }

  // the groups in force: this round's, and, when it re-planned only some robots, the
  // earlier groups some robot still follows (not all of them re-planned)
  std::vector<RoundGroup> inForce;
  if (scope != nullptr)
    for (const RoundGroup& g : groupsInForce_)
      if (!std::all_of(g.robots.begin(), g.robots.end(), [&](int r) { return inList(*scope, r); }))
        inForce.push_back(g);
  for (const RoundGroup& g : round.groups) inForce.push_back(g);
  std::stable_sort(inForce.begin(), inForce.end(),
                   [](const RoundGroup& a, const RoundGroup& b) { return a.robots < b.robots; });
  groupsInForce_ = std::move(inForce);
  summary_.groups.clear();
  for (const RoundGroup& rg : groupsInForce_) {
    GroupSummary g;
    for (int r : rg.robots) g.robots.push_back(world_.robots[r].name);
    g.method = toString(rg.method);
    if (rg.method == PlanMethod::Diagram) g.search = toString(rg.search);
    g.ordersTried = rg.ordersTried;
    for (const HeardProposal& h : rg.proposals)
      g.proposals.push_back({world_.robots[h.proposer].name, h.found, h.performanceIndex,
                             toString(h.method), h.ordersTried});
    g.reason = withNames(rg.reason, rg.reasonRobots);
    g.found = rg.found;
    g.performanceIndex = rg.performanceIndex;
    summary_.groups.push_back(std::move(g));
  }
  summary_.deadlocked.clear();
  summary_.deadlockReason.clear();
  for (const auto& agent : agents_)
    if (agent->team().round().deadlocked) {
      summary_.deadlocked.push_back(world_.robots[agent->robot().id()].name);
      if (summary_.deadlockReason.empty())
        summary_.deadlockReason =
            withNames(agent->team().adopted().reason, agent->team().adopted().reasonRobots);
    }
  rounds_.push_back(std::move(round));
  updateWaitsFor();
}

void Simulation::updateWaitsFor() {
  // a halt counts when it began before the next round that re-planned its robot (a later
  // round's plan replaced what was left of it); yields in order of first appearance
  const std::size_t n = agents_.size();
  std::vector<std::vector<int>> yields(n);
  for (std::size_t k = 0; k < rounds_.size(); ++k)
    for (const RoundRobot& robot : rounds_[k].robots) {
      if (!robot.replanned) continue;
      const double until = supersededAt(rounds_, k, robot.robot);
      for (const RoundHalt& h : robot.halts) {
        if (h.from >= until - kTimeEpsilon) continue;
        for (int other : h.yieldsTo)
          if (!inList(yields[robot.robot], other)) yields[robot.robot].push_back(other);
      }
    }
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::string>& names = summary_.robots[i].waitsFor;
    names.clear();
    for (int other : yields[i]) names.push_back(world_.robots[other].name);
  }
}

}  // namespace fleet
