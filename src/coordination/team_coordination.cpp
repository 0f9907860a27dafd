#include "fleet/coordination/team_coordination.hpp"

#include <algorithm>
#include <cstddef>
#include <map>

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

}  // namespace

const TeamGroup* TeamPlan::groupOf(int id) const {
  for (const TeamGroup& g : groups)
    if (std::find(g.robots.begin(), g.robots.end(), id) != g.robots.end()) return &g;
  return nullptr;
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

TeamPlan coordinateTeam(const std::vector<RobotTrack>& tracks, const CoordinationSpec& weights) {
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
  std::map<std::vector<int>, GroupProfile> solved;       // groups already coordinated
  for (;;) {
    plan.groups.clear();
    for (std::vector<int>& ids : conflictGroups(idEnd, links)) {
      ids.erase(
          std::remove_if(ids.begin(), ids.end(), [&](int id) { return trackOf.count(id) == 0; }),
          ids.end());
      if (ids.empty()) continue;
      auto it = solved.find(ids);
      if (it == solved.end()) {
        std::vector<RobotTrack> members;
        for (int id : ids) members.push_back(tracks[trackOf[id]]);
        it = solved.emplace(ids, coordinateGroup(members, weights, plan.stepSeconds)).first;
      }
      plan.groups.push_back({ids, it->second});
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
    // then merging cannot help and the meeting is left to the caller)
    bool merged = false;
    for (std::size_t a = 0; a < tracks.size(); ++a)
      for (std::size_t b = a + 1; b < tracks.size(); ++b) {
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

}  // namespace fleet
