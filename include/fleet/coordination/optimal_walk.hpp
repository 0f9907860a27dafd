#pragma once

// Reading a schedule off a D* search of a coordination diagram (the exact N-dimensional one and
// the prioritised fallback's one-robot ones). The focussed search stops as soon as the start's
// cost is optimal, but equally cheap schedules are common (halting at the start or just before
// the conflict costs the same): first the states on every optimal path are closed too, then
// the walk from the start takes, at each state, the optimal move the caller's tie-break ranks
// highest. Only CLOSED successors are trusted (their h is final).

#include <algorithm>
#include <cmath>

#include "fleet/planning/dstar.hpp"

namespace fleet {

/// The slack within which a diagram cost counts as equal to `cost` (sums of the same move
/// costs in another order differ by rounding).
inline double optimalTolerance(double cost) {
  return 1e-9 * std::max(1.0, std::abs(cost));
}

/// After dstar.computePath(start) found a path: expands every OPEN state whose key is within
/// optimalTolerance of h(start), so every state on an optimal path from `start` is CLOSED.
template <class Search, class State>
void closeOptimalPlateau(Search& dstar, State start) {
  const double best = dstar.h(start);
  const double plateau = best + optimalTolerance(best);
  for (double f = dstar.minKey(); f >= 0 && f <= plateau; f = dstar.minKey()) dstar.processState();
}

/// The next state after x on an optimal path: among x's CLOSED successors y with
/// h(y) + c(x, y) <= h(x) (within optimalTolerance of h(x)), the first one (in the graph's
/// successor order) whose rank(y) is highest; dstar.back(x) when there is none.
template <class Graph, class Search, class State, class Rank>
State optimalSuccessor(const Graph& graph, const Search& dstar, State x, Rank&& rank) {
  const double hx = dstar.h(x);
  const double tolerance = optimalTolerance(hx);
  State next = dstar.back(x);
  bool taken = false;
  decltype(rank(x)) best{};
  graph.forEachSuccessor(x, [&](State y, double c) {
    if (dstar.tag(y) != DStarTag::Closed || !(dstar.h(y) + c <= hx + tolerance)) return;
    const auto r = rank(y);
    if (!taken || best < r) {
      taken = true;
      best = r;
      next = y;
    }
  });
  return next;
}

}  // namespace fleet
