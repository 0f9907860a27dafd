#pragma once

// A robot's square footprint (side `size` cells, centred on a cell centre) against the grid:
// which cells it overlaps, and the grid a robot of that size can stand on.

#include <cstdint>

#include "fleet/core/grid.hpp"

namespace fleet {

/// Clearance, in cells, a footprint wider than a cell keeps from blocked cells and the grid's
/// edge: Box2D reports touching bodies as in contact, and a robot tracks its path's centre line
/// only to within a few hundredths of a cell.
inline constexpr double kFootprintClearance = 0.05;

/// How many cells the footprint of side `size` (plus kFootprintClearance on each side) reaches
/// beyond its own cell on each side: 0 for size <= 1 (a robot of a cell or less passes any free
/// cell), else the smallest k with k + 0.5 >= size / 2 + kFootprintClearance (1 up to size 2.9,
/// 2 up to 4.9, ...).
int footprintReach(double size);

/// The cells a robot whose footprint reaches `reach` cells cannot stand on: 1 where a blocked
/// cell of `blocked`, or the outside of the grid, lies within `reach` cells (Chebyshev) of it.
Grid<std::uint8_t> inflateBlocked(const Grid<std::uint8_t>& blocked, int reach);

/// The connected component of every free cell of `blocked` (8-connected, a diagonal step
/// needs both orthogonal cells free, as in GridGraph), numbered from 0; -1 on blocked cells.
Grid<int> freeComponents(const Grid<std::uint8_t>& blocked);

}  // namespace fleet
