#include "fleet/coordination/team_coordination.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

#include "fleet/coordination/collision_check.hpp"
#include "fleet/coordination/schedule_cost.hpp"

namespace fleet {
namespace {

constexpr double kMinStepSegment = 0.5;  // cells
const std::vector<int> kNoHalts;

// Where each robot is after every step of its group's schedule (parked after arrival).
struct Timeline {
  const RobotTrack* track = nullptr;
  TrackSamples samples;
  std::vector<int> index;
  const Vec2& at(std::size_t step) const {
    return samples.places[index[std::min(step, index.size() - 1)]];
  }
};

// Whether two robots of different groups meet when each follows its own schedule.
bool meet(const Timeline& a, const Timeline& b, double margin) {
  const std::size_t steps = std::max(a.index.size(), b.index.size());
  for (std::size_t m = 0; m + 1 < steps; ++m) {
    if (footprintsOverlap(a.at(m + 1), a.track->size, b.at(m + 1), b.track->size, margin) ||
        sweptFootprintsOverlap(a.at(m), a.at(m + 1), a.track->size, b.at(m), b.at(m + 1),
                               b.track->size, margin))
      return true;
  }
  return false;
}

// The pairs of timelines (i < j, ascending) that can meet(): those whose footprints, grown
// by half the margin, share a bucket of space and steps at some step (with the parked end of
// the shorter timeline up to the longer one's last step). All pairs for small teams.
std::vector<std::pair<std::size_t, std::size_t>> meetingCandidates(
    const std::vector<Timeline>& timelines, double margin) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t longest = 0;
  bool finite = timelines.size() >= kPairHashingFrom && std::isfinite(margin);
  for (const Timeline& line : timelines) {
    longest = std::max(longest, line.index.size());
    finite = finite && line.track != nullptr && std::isfinite(line.track->size);
  }
  if (!finite) {
    for (std::size_t a = 0; a < timelines.size(); ++a)
      for (std::size_t b = a + 1; b < timelines.size(); ++b) out.emplace_back(a, b);
    return out;
  }
  constexpr double kCell = 4.0;   // cells
  constexpr double kSlot = 16.0;  // steps
  std::vector<std::vector<SweptBox>> boxes(timelines.size());
  for (std::size_t i = 0; i < timelines.size(); ++i) {
    const Timeline& line = timelines[i];
    const double grow = 0.5 * line.track->size + 0.5 * margin + 1e-6;
    const Vec2 g(grow, grow);
    const std::size_t steps = line.index.size();
    // meet() at step m looks at at(m) and at(m + 1) for m + 1 < longest
    for (std::size_t m = 0; m + 1 < steps; ++m) {
      const Vec2& p = line.at(m);
      const Vec2& q = line.at(m + 1);
      const auto t = static_cast<double>(m);
      if (!boxes[i].empty() && boxes[i].back().lo == p.cwiseMin(q) - g &&
          boxes[i].back().hi == p.cwiseMax(q) + g) {
        boxes[i].back().t1 = t;  // halted: the same box one step longer
        continue;
      }
      boxes[i].push_back({p.cwiseMin(q) - g, p.cwiseMax(q) + g, t, t});
    }
    const Vec2& last = line.at(steps > 0 ? steps - 1 : 0);
    boxes[i].push_back({last - g, last + g, static_cast<double>(steps > 0 ? steps - 1 : 0),
                        static_cast<double>(longest)});
  }
  return nearPairs(boxes, kCell, kSlot);
}

}  // namespace

const TeamGroup* TeamPlan::groupOf(int id) const {
  for (const TeamGroup& g : groups)
    if (std::find(g.robots.begin(), g.robots.end(), id) != g.robots.end()) return &g;
  return nullptr;
}

int TeamPlan::blockedRobots() const {
  int n = 0;
  for (const TeamGroup& g : groups)
    if (!g.profile.profile.found) n += static_cast<int>(g.robots.size());
  return n;
}

int TeamPlan::conflictedRobots() const {
  int n = 0;
  for (const TeamGroup& g : groups)
    if (g.robots.size() > 1) n += static_cast<int>(g.robots.size());
  return n;
}

double TeamPlan::cost() const {
  double total = 0.0;
  for (const TeamGroup& g : groups)
    if (g.profile.profile.found) total += g.profile.profile.performanceIndex;
  return total;
}

bool betterPlan(const TeamPlan& a, const TeamPlan& b) {
  if (a.blockedRobots() != b.blockedRobots()) return a.blockedRobots() < b.blockedRobots();
  return a.cost() < b.cost() - 1e-9 * std::max(1.0, std::abs(b.cost()));
}

double teamStep(const std::vector<RobotTrack>& tracks) {
  double step = 0.0;
  for (const RobotTrack& t : tracks)
    for (std::size_t i = 1; i < t.cumulative.size(); ++i) {
      const double length = t.cumulative[i] - t.cumulative[i - 1];
      if (length < kMinStepSegment || !(t.speed > 0.0)) continue;
      const double seconds = length / t.speed;
      if (step == 0.0 || seconds < step) step = seconds;
    }
  return step > 0.0 ? step : 1.0;
}

namespace {

// the bytes of everything a group's profile depends on
std::string groupKey(const std::vector<RobotTrack>& members, double dt) {
  std::string key(reinterpret_cast<const char*>(&dt), sizeof dt);
  for (const RobotTrack& t : members) appendTrackKey(t, key);
  return key;
}

}  // namespace

void appendTrackKey(const RobotTrack& t, std::string& key) {
  const auto put = [&key](const auto& value) {
    key.append(reinterpret_cast<const char*>(&value), sizeof value);
  };
  put(t.robot);
  put(t.speed);
  put(t.size);
  put(t.priority);
  put(t.points.size());
  for (const Vec2& p : t.points) {
    put(p.x());
    put(p.y());
  }
}

TeamPlan coordinateTeam(const std::vector<RobotTrack>& tracks, const CoordinationSpec& weights,
                        GroupCache* cache) {
  TeamPlan plan;
  plan.stepSeconds = teamStep(tracks);
  plan.predicted = findCollisions(tracks, weights.safetyMargin);
  std::map<int, std::size_t> trackOf;  // robot id -> index in tracks
  int idEnd = 0;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    trackOf[tracks[i].robot] = i;
    idEnd = std::max(idEnd, tracks[i].robot + 1);
  }
  std::vector<CollisionFinding> links = plan.predicted;  // pairs that must share a group
  GroupCache local;                                      // groups already coordinated
  GroupCache& solved = cache != nullptr ? *cache : local;
  for (;;) {
    plan.groups.clear();
    for (std::vector<int>& ids : conflictGroups(idEnd, links)) {
      ids.erase(
          std::remove_if(ids.begin(), ids.end(), [&](int id) { return trackOf.count(id) == 0; }),
          ids.end());
      if (ids.empty()) continue;
      std::vector<RobotTrack> members;
      for (int id : ids) members.push_back(tracks[trackOf[id]]);
      const std::string key = groupKey(members, plan.stepSeconds);
      auto it = solved.find(key);
      if (it == solved.end()) {
        GroupProfile profile = coordinateGroup(members, weights, plan.stepSeconds);
        if (members.size() == 1) {
          // alone: J is its path's cost with nobody to wait for
          profile.profile.performanceIndex =
              scheduleCost(members, weights, plan.stepSeconds, profile.profile.haltedSteps);
        }
        it = solved.emplace(key, std::move(profile)).first;
      }
      TeamGroup group{ids, it->second};
      for (std::size_t k = 0; k < ids.size(); ++k) {
        const int end = stepsToArrive(tracks[trackOf[ids[k]]], plan.stepSeconds);
        const auto& halted = group.profile.profile.haltedSteps;
        group.freeSteps = std::max(group.freeSteps, end);
        group.steps = std::max(
            group.steps,
            static_cast<int>(scheduleOf(end, k < halted.size() ? halted[k] : kNoHalts).size()) - 1);
      }
      plan.groups.push_back(std::move(group));
    }
    // every robot on the common time grid, following its group's schedule
    std::vector<Timeline> timelines(tracks.size());
    std::vector<std::size_t> groupIndex(tracks.size());
    for (std::size_t g = 0; g < plan.groups.size(); ++g) {
      const TeamGroup& group = plan.groups[g];
      for (std::size_t k = 0; k < group.robots.size(); ++k) {
        const std::size_t t = trackOf[group.robots[k]];
        Timeline& line = timelines[t];
        line.track = &tracks[t];
        line.samples = sampleTrack(tracks[t], plan.stepSeconds);
        const auto& halted = group.profile.profile.haltedSteps;
        line.index = scheduleOf(line.samples.end(), k < halted.size() ? halted[k] : kNoHalts);
        groupIndex[t] = g;
      }
    }
    // groups whose schedules meet are merged (unless one of them found no schedule at all:
    // then merging cannot help and the meeting is left to the caller); only robots near each
    // other at the same step can meet (spatial hashing), the others are not paired at all
    bool merged = false;
    for (const auto& [a, b] : meetingCandidates(timelines, weights.safetyMargin)) {
      if (groupIndex[a] == groupIndex[b]) continue;
      if (!plan.groups[groupIndex[a]].profile.profile.found ||
          !plan.groups[groupIndex[b]].profile.profile.found)
        continue;
      if (!meet(timelines[a], timelines[b], weights.safetyMargin)) continue;
      CollisionFinding link;
      link.robotA = std::min(tracks[a].robot, tracks[b].robot);
      link.robotB = std::max(tracks[a].robot, tracks[b].robot);
      links.push_back(link);
      merged = true;
    }
    if (!merged) return plan;
    ++plan.merges;
  }
}

TeamPlan planWithDeadlocksParked(std::vector<RobotTrack> tracks, const CoordinationSpec& weights,
                                 std::vector<TeamGroup>& blocked, GroupCache* cache) {
  blocked.clear();
  for (;;) {
    TeamPlan plan = coordinateTeam(tracks, weights, cache);
    bool parked = false;
    for (const TeamGroup& g : plan.groups) {
      if (g.profile.profile.found) continue;
      bool newlyParked = false;
      for (int id : g.robots)
        for (RobotTrack& t : tracks)
          if (t.robot == id && t.points.size() > 1) {
            t = makeTrack(t.robot, {t.points.front()}, t.speed, t.size, t.priority);
            newlyParked = true;
          }
      if (newlyParked) blocked.push_back(g);
      parked = parked || newlyParked;  // progress, so the loop ends
    }
    if (!parked) return plan;
  }
}

}  // namespace fleet
