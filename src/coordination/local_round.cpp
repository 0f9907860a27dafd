#include "fleet/coordination/local_round.hpp"

#include <algorithm>
#include <cstddef>
#include <map>

namespace fleet {
namespace {

TimedPath standing(const RobotTrack& track, double now) {
  TimedPath out;
  out.robot = track.robot;
  out.size = track.size;
  out.points.push_back({track.points.front(), now});
  return out;
}

bool contains(const std::vector<int>& ids, int id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

// the schedules the scope's plan gives the robots not planned in space-time among the kept
// ones (and, conservatively, the waits-only alternative of those that are)
std::vector<TimedPath> plannedSchedules(const std::vector<RobotTrack>& tracks,
                                        const LocalRound& round, double now) {
  std::map<int, const RobotTrack*> trackOf;
  for (const RobotTrack& t : tracks) trackOf[t.robot] = &t;
  std::vector<TimedPath> out;
  const TeamPlan& plan = round.split.diagram;
  for (const TeamGroup& g : plan.groups)
    for (std::size_t k = 0; k < g.robots.size(); ++k) {
      const int r = g.robots[k];
      const RobotTrack& track = *trackOf.at(r);
      const bool parked = std::any_of(round.blocked.begin(), round.blocked.end(),
                                      [&](const TeamGroup& b) { return contains(b.robots, r); });
      if (parked || track.points.size() < 2) {
        out.push_back(standing(track, now));
      } else if (g.profile.profile.found) {
        const auto& halted = g.profile.profile.haltedSteps;
        out.push_back(timedPathOf(track, k < halted.size() ? halted[k] : std::vector<int>{}, now,
                                  plan.stepSeconds));
      } else if (!contains(round.split.spacetime, r)) {
        out.push_back(standing(track, now));
      }
    }
  return out;
}

}  // namespace

LocalRound planLocalRound(const std::vector<RobotTrack>& tracks,
                          const std::vector<KeptRobot>& robots, const CoordinationSpec& weights,
                          double now) {
  LocalRound round;
  const std::size_t n = tracks.size();
  std::map<int, std::size_t> indexOf;
  for (std::size_t i = 0; i < n; ++i) indexOf[tracks[i].robot] = i;
  std::vector<char> in(n, 0);
  const auto take = [&](std::size_t i) {
    in[i] = 1;
    for (int r : robots[i].group)
      if (const auto it = indexOf.find(r); it != indexOf.end()) in[it->second] = 1;
  };
  for (std::size_t i = 0; i < n; ++i)
    if (robots[i].touched) take(i);
  if (std::find(in.begin(), in.end(), 1) == in.end()) return round;  // nothing changed
  // where every kept schedule goes (footprint and half the margin around it)
  std::vector<PathBox> keptBoxes(n);
  for (std::size_t i = 0; i < n; ++i)
    keptBoxes[i] =
        boxOf(robots[i].schedule, now, 0.5 * robots[i].schedule.size + 0.5 * weights.safetyMargin);
  GroupCache cache;  // groups unchanged between growths are not coordinated again
  for (;;) {
    auto scope = std::make_shared<std::vector<RobotTrack>>();
    std::vector<int> immovable;
    round.robots.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (in[i] != 0) {
        scope->push_back(tracks[i]);
        round.robots.push_back(tracks[i].robot);
        if (!robots[i].movable) immovable.push_back(tracks[i].robot);
      }
    round.everyone = scope->size() == n;
    round.tracks = scope;
    round.blocked.clear();
    if (weights.strategy == CoordinationSpec::Strategy::VelocityOnly) {
      round.split = TeamSplit{};
      round.split.diagram = planWithDeadlocksParked(*scope, weights, round.blocked, &cache);
      round.split.diagramFound = true;
      round.predicted = findCollisions(*scope, weights.safetyMargin);
    } else {
      round.split = splitTeam(*scope, weights, immovable, &cache);
      round.predicted = round.split.diagram.predicted;
    }
    if (round.everyone) break;
    // every kept robot the plan now meets joins with its group
    bool grew = false;
    for (const TimedPath& planned : plannedSchedules(*scope, round, now)) {
      const PathBox reach = boxOf(planned, now, 0.5 * planned.size + 0.5 * weights.safetyMargin);
      for (std::size_t j = 0; j < n; ++j) {
        if (in[j] != 0 || !reach.meets(keptBoxes[j])) continue;
        if (firstOverlap(planned, robots[j].schedule, weights.safetyMargin, now) < 0.0) continue;
        take(j);
        grew = true;
      }
    }
    if (!grew) break;
    ++round.grown;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (in[i] == 0) round.kept.push_back(robots[i].schedule);
  return round;
}

}  // namespace fleet
