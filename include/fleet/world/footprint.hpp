#pragma once

// A robot's square footprint (side `size` cells, centred on a cell centre) against the grid:
// which cells it overlaps, and the grid a robot of that size can stand on.

#include <cstdint>

#include "fleet/core/grid.hpp"

namespace fleet {

/// How many cells the footprint of side `size` reaches beyond its own cell on each side: the
/// largest k with k < (size + 1) / 2 (0 for size <= 1, 1 for size <= 3, ...).
int footprintReach(double size);

/// The cells a robot whose footprint reaches `reach` cells cannot stand on: 1 where a blocked
/// cell of `blocked`, or the outside of the grid, lies within `reach` cells (Chebyshev) of it.
Grid<std::uint8_t> inflateBlocked(const Grid<std::uint8_t>& blocked, int reach);

/// The connected component of every free cell of `blocked` (8-connected, a diagonal step
/// needs both orthogonal cells free, as in GridGraph), numbered from 0; -1 on blocked cells.
Grid<int> freeComponents(const Grid<std::uint8_t>& blocked);

}  // namespace fleet
