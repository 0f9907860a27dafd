#include <stdexcept>
#include <string>

#include "fleet/coordination/prioritised.hpp"

namespace fleet {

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
      const CoordinationDiagram diagram(tracks, weights, dt);
      group.profile =
          planVelocityProfile(diagram, 0, static_cast<std::uint64_t>(weights.maxExpansions));
      if (!group.profile.limitReached) {
        group.method = CoordinationMethod::Exact;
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
  return group;
}

}  // namespace fleet
