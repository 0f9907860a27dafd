#pragma once

// The weights of the grid arc cost a world gives (`weights`): all the planning graph needs of
// a world's settings.

#include <limits>

namespace fleet {

/// Weights of the grid arc cost (docs/design.md "Grid and cost function"); all non-negative.
struct GridWeights {
  double distance = 1.0;        ///< weight of the Euclidean step length (cells)
  double slope = 0.0;           ///< weight of |delta elevation| / (step length * cell_size)
  double obstacle = 0.0;        ///< weight of the clearance penalty of the cell entered
  double obstacleRadius = 2.0;  ///< cells from the nearest obstacle where the penalty reaches 0
  double turn = 0.0;            ///< weight per 45 degrees of heading change
  /// `terrain.max_slope`: arcs steeper than this (rise over run) cannot be taken
  double maxSlope = std::numeric_limits<double>::infinity();
};

}  // namespace fleet
