#include "fleet/coordination/group_coordination.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "fleet/coordination/collision_check.hpp"
#include "fleet/coordination/prioritised.hpp"

namespace fleet {

namespace {

// {0} and {1} are robot ids (GroupProfile::reasonRobots), named only when outputs are written
const char* const kCannotPass =
    "{0} and {1} cannot pass each other by waiting (no monotone path in their diagram)";

// A group can only have a profile if every colliding pair has one on its own (a robot that
// cannot get past another by waiting blocks the whole group): two-dimensional diagrams are
// cheap, and they spare the exact search a hopeless case. Returns the reason, or "".
std::string blockingPair(const std::vector<RobotTrack>& tracks, const CoordinationSpec& weights,
                         double dt, std::vector<int>& who) {
  if (tracks.size() <= 2) return "";
  const CollisionFinding* previous = nullptr;
  const std::vector<CollisionFinding> findings = findCollisions(tracks, weights.safetyMargin);
  for (const CollisionFinding& f : findings) {
    // a pair that meets more than once has one finding per meeting (sorted by pair): its
    // diagram answers for all of them, so it is built and searched once
    const bool samePair =
        previous != nullptr && previous->robotA == f.robotA && previous->robotB == f.robotB;
    previous = &f;
    if (samePair) continue;
    const auto member = [&](int id) {
      for (const RobotTrack& t : tracks)
        if (t.robot == id) return t;
      return RobotTrack{};
    };
    const CoordinationDiagram pair({member(f.robotA), member(f.robotB)}, weights, dt);
    if (planVelocityProfile(pair).found) continue;
    who = {f.robotA, f.robotB};
    return kCannotPass;
  }
  return "";
}

}  // namespace

const char* toString(CoordinationMethod method) {
  switch (method) {
    case CoordinationMethod::None:
      return "none";
    case CoordinationMethod::Exact:
      return "exact";
    case CoordinationMethod::Prioritised:
      return "prioritised";
  }
  return "unknown";
}

GroupProfile coordinateGroup(const std::vector<RobotTrack>& tracks, const CoordinationSpec& weights,
                             double dt) {
  GroupProfile group;
  if (tracks.size() < 2) {
    group.profile.haltedSteps.assign(tracks.size(), {});
    group.profile.found = true;
    return group;
  }
  const auto robots = static_cast<int>(tracks.size());
  if (robots > weights.maxExactRobots) {
    group.reason = std::to_string(robots) + " robots > max_exact_robots " +
                   std::to_string(weights.maxExactRobots);
  } else {
    try {
      if (std::string blocked = blockingPair(tracks, weights, dt, group.reasonRobots);
          !blocked.empty()) {
        group.method = CoordinationMethod::Exact;
        group.reason = std::move(blocked);
        group.profile.haltedSteps.assign(tracks.size(), {});
        return group;
      }
      const CoordinationDiagram diagram(tracks, weights, dt);
      group.profile =
          planVelocityProfile(diagram, 0, static_cast<std::uint64_t>(weights.maxExpansions));
      if (!group.profile.limitReached) {
        group.method = CoordinationMethod::Exact;
        if (!group.profile.found) {
          if (tracks.size() == 2) {
            group.reason = kCannotPass;
            group.reasonRobots = {tracks[0].robot, tracks[1].robot};
          } else {
            group.reason = "no schedule by waiting (no monotone path in the diagram)";
          }
        }
        return group;
      }
      group.reason =
          "exact search stopped at max_expansions " + std::to_string(weights.maxExpansions);
    } catch (const std::invalid_argument& e) {
      group.reason = std::string("exact diagram not built: ") + e.what();
    }
  }
  group.method = CoordinationMethod::Prioritised;
  group.profile = planPrioritisedProfile(tracks, weights, dt);
  if (!group.profile.found) group.reason += "; no robot order gave every robot a schedule";
  return group;
}

}  // namespace fleet
