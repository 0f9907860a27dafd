#include "fleet/core/vec2.hpp"

#include <cmath>

namespace fleet {

Cell cellContaining(const Vec2& p) {
  return {static_cast<int>(std::floor(p.x() + 0.5)), static_cast<int>(std::floor(p.y() + 0.5))};
}

}  // namespace fleet
