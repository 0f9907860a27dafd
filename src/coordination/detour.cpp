#include "fleet/coordination/detour.hpp"

#include <algorithm>
#include <map>

namespace fleet {
namespace {

bool inGroup(const TeamGroup& g, int id) {
  return std::find(g.robots.begin(), g.robots.end(), id) != g.robots.end();
}

const RobotTrack* trackOf(const std::vector<RobotTrack>& tracks, int id) {
  for (const RobotTrack& t : tracks)
    if (t.robot == id) return &t;
  return nullptr;
}

// why the group should try a detour ("" when it should not)
std::string needOf(const TeamGroup& g, const CoordinationSpec& weights) {
  if (g.robots.size() < 2) return "";
  if (!g.profile.profile.found) return "no_profile";
  switch (weights.strategy) {
    case CoordinationSpec::Strategy::VelocityOnly:
      return "";
    case CoordinationSpec::Strategy::DetourOnly:
      return "conflict";
    case CoordinationSpec::Strategy::Combined:
      break;
  }
  const double stretched = static_cast<double>(g.steps - g.freeSteps);
  return stretched > weights.waitBound * static_cast<double>(g.freeSteps) + 1e-9 ? "long_wait" : "";
}

}  // namespace

std::optional<DetourChoice> chooseDetour(const TeamPlan& plan,
                                         const std::vector<RobotTrack>& tracks,
                                         const CoordinationSpec& weights,
                                         const std::set<int>& tried) {
  if (weights.strategy == CoordinationSpec::Strategy::VelocityOnly) return std::nullopt;
  for (const TeamGroup& g : plan.groups) {
    const std::string reason = needOf(g, weights);
    if (reason.empty()) continue;
    std::vector<const CollisionFinding*> findings;
    for (const CollisionFinding& f : plan.predicted)
      if (inGroup(g, f.robotA) && inGroup(g, f.robotB)) findings.push_back(&f);
    if (findings.empty()) continue;
    const CollisionFinding* pair = nullptr;
    if (!g.profile.profile.found) {
      for (const CollisionFinding* f : findings) {
        const RobotTrack* a = trackOf(tracks, f->robotA);
        const RobotTrack* b = trackOf(tracks, f->robotB);
        if (a == nullptr || b == nullptr) continue;
        if (!planVelocityProfile(CoordinationDiagram({*a, *b}, weights, plan.stepSeconds)).found) {
          pair = f;
          break;
        }
      }
    } else {
      // the robot that halts most (ties: the higher id), with its first collision
      int most = -1;
      std::size_t halts = 0;
      for (std::size_t k = 0; k < g.robots.size(); ++k) {
        const auto& h = g.profile.profile.haltedSteps;
        const std::size_t n = k < h.size() ? h[k].size() : 0;
        if (most < 0 || n >= halts) {
          most = g.robots[k];
          halts = n;
        }
      }
      for (const CollisionFinding* f : findings)
        if (f->robotA == most || f->robotB == most) {
          pair = f;
          break;
        }
    }
    if (pair == nullptr) pair = findings.front();
    const RobotTrack* a = trackOf(tracks, pair->robotA);
    const RobotTrack* b = trackOf(tracks, pair->robotB);
    if (a == nullptr || b == nullptr) continue;
    // the lower priority gives way; ties: the higher id (robotB > robotA)
    const bool aGivesWay = a->priority < b->priority;
    const int order[2] = {aGivesWay ? a->robot : b->robot, aGivesWay ? b->robot : a->robot};
    for (const int robot : order) {
      if (tried.count(robot) != 0) continue;
      DetourChoice choice{robot, {}, reason};
      for (const CollisionFinding* f : findings) {
        if (f->robotA == robot) choice.avoid.push_back(f->robotB);
        if (f->robotB == robot) choice.avoid.push_back(f->robotA);
      }
      std::sort(choice.avoid.begin(), choice.avoid.end());
      choice.avoid.erase(std::unique(choice.avoid.begin(), choice.avoid.end()), choice.avoid.end());
      return choice;
    }
  }
  return std::nullopt;
}

bool acceptDetour(const TeamPlan& candidate, const TeamPlan& current,
                  const CoordinationSpec& weights) {
  if (weights.strategy == CoordinationSpec::Strategy::DetourOnly &&
      candidate.blockedRobots() <= current.blockedRobots() &&
      candidate.conflictedRobots() < current.conflictedRobots())
    return true;
  return betterPlan(candidate, current);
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
