#pragma once

// Independent answers about a coordination diagram for the tests: the number of its states,
// the exact optimum by dynamic programming over every state, cell-by-cell straight paths and
// simple waiting baselines.

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <vector>

#include "fleet/coordination/coordination_diagram.hpp"
#include "fleet/core/vec2.hpp"

namespace fleet::testing {

/// Waypoints on every cell of the straight (or diagonal) segment (ax, ay) -> (bx, by).
inline std::vector<Vec2> cellLine(int ax, int ay, int bx, int by) {
  std::vector<Vec2> pts;
  const int n = std::max(std::abs(bx - ax), std::abs(by - ay));
  const int sx = (bx > ax) - (bx < ax);
  const int sy = (by > ay) - (by < ay);
  for (int k = 0; k <= n; ++k) pts.emplace_back(ax + k * sx, ay + k * sy);
  return pts;
}

/// Number of states of a diagram (the product of its axis sizes).
inline std::size_t stateCount(const CoordinationDiagram& d) {
  std::size_t n = 1;
  for (int i = 0; i < d.dimensions(); ++i) n *= static_cast<std::size_t>(d.axisEnd(i) + 1);
  return n;
}

/// Cost to the goal corner of every state, by dynamic programming over all of them (every
/// successor has a larger state id); +infinity where the goal cannot be reached.
inline std::vector<double> bruteForceCosts(const CoordinationDiagram& d) {
  using State = CoordinationDiagram::State;
  const std::size_t n = stateCount(d);
  std::vector<double> best(n, CoordinationDiagram::kInfinity);
  best[d.goal()] = 0.0;
  for (std::size_t s = n; s-- > 0;) {
    d.forEachSuccessor(static_cast<State>(s),
                       [&](State y, double c) { best[s] = std::min(best[s], best[y] + c); });
  }
  return best;
}

/// The exact optimum from `from` to the goal corner.
inline double bruteForceOptimum(const CoordinationDiagram& d, CoordinationDiagram::State from) {
  return bruteForceCosts(d)[from];
}

/// Robot `waiter` waits `k` steps at its start, everyone else goes at once (k = 0: all go).
inline std::vector<CoordinationDiagram::State> waitProfile(const CoordinationDiagram& d, int waiter,
                                                           int k) {
  std::vector<CoordinationDiagram::State> states;
  for (int m = 0;; ++m) {
    std::vector<int> idx(static_cast<std::size_t>(d.dimensions()));
    bool done = true;
    for (int i = 0; i < d.dimensions(); ++i) {
      const int walked = i == waiter ? std::max(0, m - k) : m;
      idx[i] = std::min(walked, d.axisEnd(i));
      done = done && idx[i] == d.axisEnd(i);
    }
    const CoordinationDiagram::State s = d.encode(idx);
    if (states.empty() || states.back() != s) states.push_back(s);
    if (done) return states;
  }
}

/// True when no state of the path is a collision state.
inline bool collisionFree(const CoordinationDiagram& d,
                          const std::vector<CoordinationDiagram::State>& states) {
  return std::none_of(states.begin(), states.end(),
                      [&](CoordinationDiagram::State s) { return d.isCollision(s); });
}

}  // namespace fleet::testing
