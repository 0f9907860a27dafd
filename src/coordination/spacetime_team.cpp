#include "fleet/coordination/spacetime_team.hpp"

#include <algorithm>
#include <cstdio>
#include <random>
#include <set>

#include "fleet/coordination/group_coordination.hpp"
#include "fleet/coordination/reservation_table.hpp"
#include "fleet/coordination/schedule_cost.hpp"

namespace fleet {

std::vector<int> priorityOrder(const std::vector<SpaceTimeRobot>& robots) {
  return shuffledOrder(robots, 0);
}

std::vector<int> shuffledOrder(const std::vector<SpaceTimeRobot>& robots, unsigned seed) {
  // shortest remaining cost first (they leave the floor early and block least); with a seed,
  // each key is stretched by a random factor in [1, 1.5) drawn from a generator seeded with it
  // (its raw bits, so the order is the same on every standard library)
  std::vector<double> key(robots.size());
  std::mt19937 random(seed);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const SpaceTimeRobot& r = robots[i];
    key[i] = r.model->at(r.model->graph.stateOf(r.anchor, r.heading));
    if (seed != 0) key[i] *= 1.0 + 0.5 * static_cast<double>(random()) / 4294967296.0;
  }
  std::vector<int> order(robots.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const SpaceTimeRobot& ra = robots[static_cast<std::size_t>(a)];
    const SpaceTimeRobot& rb = robots[static_cast<std::size_t>(b)];
    if (ra.priority != rb.priority) return ra.priority > rb.priority;
    const double ka = key[static_cast<std::size_t>(a)];
    const double kb = key[static_cast<std::size_t>(b)];
    if (ka != kb) return ka < kb;
    return ra.robot < rb.robot;
  });
  return order;
}

SpaceTimeTeamPlan planTeamSpaceTime(const std::vector<SpaceTimeRobot>& robots,
                                    const std::vector<TimedPath>& fixed, std::vector<int> order,
                                    int width, int height, const SpaceTimeTeamOptions& options) {
  SpaceTimeTeamPlan result;
  double maxSize = 0.0;
  for (const SpaceTimeRobot& r : robots) maxSize = std::max(maxSize, r.size);
  for (const TimedPath& p : fixed) maxSize = std::max(maxSize, p.size);
  std::set<std::vector<int>> tried;
  std::vector<TimedPath> paths(robots.size());
  std::size_t keep = 0;  // robots at the front of the order whose plans still stand
  while (result.ordersTried < options.maxOrders) {
    tried.insert(order);
    ++result.ordersTried;
    result.order.clear();
    for (int i : order) result.order.push_back(robots[static_cast<std::size_t>(i)].robot);
    // the order's prefix is unchanged since the last try: its plans still stand
    ReservationTable table(width, height, options.margin, maxSize, options.pad);
    for (const TimedPath& p : fixed) table.add(p);
    if (options.startHold > 0.0)
      for (const SpaceTimeRobot& r : robots) {
        // robots not planned yet stand where they are for a while: those before them in the
        // order do not run them over at once (each robot ignores its own)
        TimedPath stay;
        stay.robot = r.robot;
        stay.size = r.size;
        stay.points = {{r.position, options.startTime},
                       {r.position, options.startTime + options.startHold}};
        table.addUntilEnd(stay);
      }
    std::vector<int> position(robots.size(), -1);  // place in this order
    for (std::size_t k = 0; k < keep; ++k) {
      const auto i = static_cast<std::size_t>(order[k]);
      table.add(paths[i]);
      position[i] = static_cast<int>(k);
    }
    int failed = -1;
    for (std::size_t k = keep; k < order.size(); ++k) {
      const SpaceTimeRobot& r = robots[static_cast<std::size_t>(order[k])];
      SpaceTimeQuery q;
      q.robot = r.robot;
      q.model = r.model.get();
      q.position = r.position;
      q.anchor = r.anchor;
      q.heading = r.heading;
      q.startTime = options.startTime;
      q.speed = r.speed;
      q.size = r.size;
      q.waitCost = r.model->graph.weights().distance * r.speed;
      q.maxExpansions = options.maxExpansions;
      table.clearBlockers();
      table.setSelf(r.robot);
      SpaceTimePlan plan = planSpaceTime(q, table);
      result.expansions += plan.expansions;
      if (!plan.found) {
        failed = static_cast<int>(k);
        break;
      }
      position[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
      table.add(plan.path);
      paths[static_cast<std::size_t>(order[k])] = std::move(plan.path);
    }
    if (failed < 0) {
      result.found = true;
      result.paths = std::move(paths);
      return result;
    }
    // the failed robot moves ahead of the earliest robot of this order that blocked it
    const int who = order[static_cast<std::size_t>(failed)];
    result.failedRobot = robots[static_cast<std::size_t>(who)].robot;
    int target = failed;
    for (int b : table.blockers())
      for (std::size_t i = 0; i < robots.size(); ++i)
        if (robots[i].robot == b && position[i] >= 0) target = std::min(target, position[i]);
    if (target == failed) target = 0;
    std::vector<int> next = order;
    next.erase(next.begin() + failed);
    next.insert(next.begin() + target, who);
    if (tried.count(next) != 0) {
      target = 0;
      next = order;
      next.erase(next.begin() + failed);
      next.insert(next.begin(), who);
    }
    if (failed == 0 || tried.count(next) != 0) {
      result.reason = "a robot finds no space-time plan even ahead of the robots that blocked it";
      return result;
    }
    keep = static_cast<std::size_t>(target);
    order = std::move(next);
  }
  result.reason = "no priority order of the " + std::to_string(options.maxOrders) +
                  " tried (max_orders) gave every robot a space-time plan";
  return result;
}

TeamSplit splitTeam(const std::vector<RobotTrack>& tracks, const CoordinationSpec& weights,
                    const std::vector<int>& immovable, GroupCache* cache) {
  TeamSplit split;
  split.diagram = coordinateTeam(tracks, weights, cache);
  split.diagramFound = true;
  if (weights.strategy == CoordinationSpec::Strategy::VelocityOnly) return split;
  for (const TeamGroup& g : split.diagram.groups) {
    if (g.robots.size() < 2) continue;
    bool needed = true;
    if (weights.strategy == CoordinationSpec::Strategy::Combined) {
      const double stretched = static_cast<double>(g.steps - g.freeSteps);
      needed = !g.profile.profile.found || g.profile.method != CoordinationMethod::Exact ||
               stretched > weights.waitBound * static_cast<double>(g.freeSteps) + 1e-9;
    }
    if (!needed) continue;
    split.diagramFound = split.diagramFound && g.profile.profile.found;
    for (int r : g.robots)
      if (std::find(immovable.begin(), immovable.end(), r) == immovable.end())
        split.spacetime.push_back(r);
  }
  std::sort(split.spacetime.begin(), split.spacetime.end());
  return split;
}

TimedPath timedPathOf(const RobotTrack& track, const std::vector<int>& haltedSteps,
                      double startTime, double dt) {
  TimedPath path;
  path.robot = track.robot;
  path.size = track.size;
  path.points.push_back({track.at(0.0), startTime});
  if (track.points.size() < 2 || !(track.speed > 0.0)) return path;
  const std::vector<int> index = scheduleOf(stepsToArrive(track, dt), haltedSteps);
  const auto walked = [&](int k) { return std::min(k * track.speed * dt, track.length()); };
  for (std::size_t m = 0; m + 1 < index.size(); ++m) {
    const double t = startTime + static_cast<double>(m) * dt;
    if (index[m + 1] == index[m]) {
      path.points.push_back({path.points.back().position, t + dt});
      continue;
    }
    const double sa = walked(index[m]);
    const double sb = walked(index[m + 1]);
    for (double c : track.cumulative)
      if (c > sa && c < sb) path.points.push_back({track.at(c), t + (c - sa) / track.speed});
    path.points.push_back({track.at(sb), t + (sb - sa) / track.speed});
  }
  compress(path);
  return path;
}

double scheduleCostOf(const std::vector<TimedPath>& paths, const std::vector<double>& priorities,
                      const CoordinationSpec& weights) {
  double total = 0.0;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const double priority = i < priorities.size() ? priorities[i] : 1.0;
    total += weights.distance * paths[i].length() +
             (weights.idle + weights.giveway * priority) * paths[i].haltedSeconds();
  }
  return total;
}

}  // namespace fleet
