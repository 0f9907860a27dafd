#pragma once

// Coordination weights spelled out, for tests of the diagram and its cost.

#include "fleet/world/coordination_spec.hpp"

namespace fleet::testing {

/// A CoordinationSpec with the four cost weights and the safety margin set, the rest default.
inline CoordinationSpec weights(double obstacle, double distance, double idle, double giveway,
                                double margin = 0.1) {
  CoordinationSpec w;
  w.obstacle = obstacle;
  w.distance = distance;
  w.idle = idle;
  w.giveway = giveway;
  w.safetyMargin = margin;
  return w;
}

}  // namespace fleet::testing
