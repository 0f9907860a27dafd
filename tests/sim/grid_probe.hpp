#pragma once

// A fake true world for sensing tests of tests/sim: a grid of blocked cells. Its robots sense
// without line of sight (only box queries are asked; a ray never hits).

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "fleet/core/grid.hpp"
#include "fleet/sensing/sensor.hpp"

namespace fleet {

/// The true world as a grid (1 = blocked) for robots with `line_of_sight: false`.
class GridProbe : public WorldProbe {
 public:
  /// The world `truth`.
  explicit GridProbe(Grid<std::uint8_t> truth) : truth_(std::move(truth)) {}
  /// The blocked cells whose unit squares meet [lo, hi].
  std::vector<Cell> obstacleCellsInBox(const Vec2& lo, const Vec2& hi) const override {
    std::vector<Cell> out;
    for (int y = 0; y < truth_.height(); ++y)
      for (int x = 0; x < truth_.width(); ++x)
        if (truth_.at(x, y) && x + 0.5 >= lo.x() && x - 0.5 <= hi.x() && y + 0.5 >= lo.y() &&
            y - 0.5 <= hi.y())
          out.push_back({x, y});
    return out;
  }
  /// Never hits (the robots of these tests sense without line of sight).
  std::optional<Vec2> firstObstacleHit(const Vec2&, const Vec2&) const override {
    return std::nullopt;
  }

 private:
  Grid<std::uint8_t> truth_;
};

}  // namespace fleet
