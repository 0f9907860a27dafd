#pragma once

#include <Eigen/Core>

#include "fleet/core/cell.hpp"

namespace fleet {

/// A continuous position or velocity in cell units: cell (x, y) is the unit square centred
/// on (x, y), so a robot standing on cell (3, 4) is at (3.0, 4.0).
using Vec2 = Eigen::Vector2d;

/// The centre of a cell.
inline Vec2 centreOf(Cell c) {
  return {static_cast<double>(c.x), static_cast<double>(c.y)};
}

/// The cell containing a position (ties at cell borders go up/right).
Cell cellContaining(const Vec2& p);

}  // namespace fleet
