#pragma once

// The cost of one move of a group through its coordination diagram (docs/design.md
// "Coordination diagram"): the one place the terms of J are written. The exact diagram, the
// prioritised fallback's one-robot diagrams and the cost of a whole joint schedule all add
// their moves' costs from here, so the three searches rank the same schedule the same way.

#include <cmath>

#include "fleet/world/coordination_spec.hpp"

namespace fleet {

/// What one move of a group does, as the move cost reads it.
struct MoveTerms {
  bool nearCollision = false;  ///< some axis-neighbour of the state moved to is a collision
  double squaredWalk = 0.0;    ///< sum of the advancing robots' walked distance, squared
  double halted = 0.0;         ///< unfinished robots that wait this step
  double givewayWeight = 0.0;  ///< sum of those waiting robots' priorities
};

/// The cost of a collision-free move of `dt` seconds: obstacle (when nearCollision) +
/// distance * sqrt(squaredWalk) + idle * halted * dt + giveway * givewayWeight * dt, added in
/// that order (the searches' J and a schedule's J agree bit for bit).
inline double moveCost(const CoordinationSpec& weights, double dt, const MoveTerms& move) {
  double cost = 0.0;
  if (move.nearCollision) cost += weights.obstacle;
  cost += weights.distance * std::sqrt(move.squaredWalk);
  cost += weights.idle * move.halted * dt;
  cost += weights.giveway * move.givewayWeight * dt;
  return cost;
}

}  // namespace fleet
