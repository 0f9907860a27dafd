#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "fleet/coordination/coordination_diagram.hpp"
#include "fleet/coordination/optimal_walk.hpp"
#include "fleet/planning/dstar.hpp"

namespace fleet {

namespace {

using State = CoordinationDiagram::State;

// the robots whose index grows from x to y
unsigned movedMask(const CoordinationDiagram& diagram, State x, State y) {
  const std::vector<int> a = diagram.decode(x);
  const std::vector<int> b = diagram.decode(y);
  unsigned mask = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (b[i] != a[i]) mask |= 1u << i;
  }
  return mask;
}

}  // namespace

VelocityProfile planVelocityProfile(const CoordinationDiagram& diagram, State from,
                                    std::uint64_t limit) {
  VelocityProfile profile;
  const int n = diagram.dimensions();
  profile.haltedSteps.assign(static_cast<std::size_t>(n), {});
  DStar<CoordinationDiagram, HashStore<State>> dstar(diagram, 0);
  const State goals[] = {diagram.goal()};
  dstar.reset(goals);
  const PlanStatus status = dstar.computePath(from, limit);
  profile.expansions = dstar.expansions();
  profile.limitReached = status == PlanStatus::LimitReached;
  if (status != PlanStatus::Found) return profile;
  // every optimal path's states closed, for the tie-break below to choose among
  closeOptimalPlateau(dstar, from);
  profile.expansions = dstar.expansions();
  std::size_t maxSteps = 1;
  for (int i = 0; i < n; ++i) maxSteps += static_cast<std::size_t>(diagram.axisEnd(i));
  if (dstar.extractPath(from, maxSteps).empty()) return profile;
  // Among equally cheap moves prefer the one that keeps the most robots moving, then the one
  // that halts the highest ids (the smaller mask of movers): robots halt as late as possible,
  // as in the report.
  State x = from;
  profile.states.push_back(x);
  while (x != diagram.goal() && profile.states.size() <= maxSteps) {
    const State next = optimalSuccessor(diagram, dstar, x, [&](State y) {
      const unsigned mask = movedMask(diagram, x, y);
      return std::pair<int, unsigned>(std::popcount(mask), ~mask);
    });
    if (next == decltype(dstar)::kNone) return profile;
    x = next;
    profile.states.push_back(x);
  }
  if (x != diagram.goal()) {
    profile.states.clear();
    return profile;
  }
  // the chosen path's own cost: equal to h(from) up to rounding when a tie was taken
  profile.performanceIndex = profileCost(diagram, profile.states);
  profile.found = true;
  for (std::size_t m = 0; m + 1 < profile.states.size(); ++m) {
    const std::vector<int> a = diagram.decode(profile.states[m]);
    const std::vector<int> b = diagram.decode(profile.states[m + 1]);
    for (int i = 0; i < n; ++i) {
      if (a[i] == b[i] && a[i] < diagram.axisEnd(i)) {
        profile.haltedSteps[i].push_back(static_cast<int>(m));
      }
    }
  }
  return profile;
}

double profileCost(const CoordinationDiagram& diagram, const std::vector<State>& states) {
  // summed from the goal end, in the order D* accumulates h, so a D* path's J matches exactly
  double total = 0.0;
  for (std::size_t m = states.size(); m-- > 1;) {
    total = total + diagram.moveCost(states[m - 1], states[m],
                                     movedMask(diagram, states[m - 1], states[m]));
  }
  return total;
}

}  // namespace fleet
