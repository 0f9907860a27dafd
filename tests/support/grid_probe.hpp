#pragma once

// A fake true world for sensing tests (tests/sensing, tests/sim): a grid of unit-square
// obstacles, 1 = blocked.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "fleet/core/cell.hpp"
#include "fleet/core/grid.hpp"
#include "fleet/core/vec2.hpp"
#include "fleet/sensing/sensor.hpp"

namespace fleet::testing {

// The true world as a grid of unit-square obstacles (1 = blocked): box queries by scanning,
// ray casts by exact segment-vs-square slab intersection. Like Box2D, a square that contains
// the start of the ray is not reported.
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

  /// The first point of segment from -> to inside a blocked square, if any.
  std::optional<Vec2> firstObstacleHit(const Vec2& from, const Vec2& to) const override {
    ++rays;
    const Vec2 d = to - from;
    double best = std::numeric_limits<double>::infinity();
    for (int y = 0; y < truth_.height(); ++y) {
      for (int x = 0; x < truth_.width(); ++x) {
        if (!truth_.at(x, y)) continue;
        double tIn = -std::numeric_limits<double>::infinity();
        double tOut = std::numeric_limits<double>::infinity();
        bool miss = false;
        for (int k = 0; k < 2; ++k) {
          const double lo = (k == 0 ? x : y) - 0.5;
          const double hi = lo + 1.0;
          if (d[k] == 0.0) {
            if (from[k] < lo || from[k] > hi) miss = true;
            continue;
          }
          double t0 = (lo - from[k]) / d[k];
          double t1 = (hi - from[k]) / d[k];
          if (t0 > t1) std::swap(t0, t1);
          tIn = std::max(tIn, t0);
          tOut = std::min(tOut, t1);
        }
        if (miss || tIn > tOut || tIn < 0.0 || tIn > 1.0) continue;  // tIn < 0: starts inside
        best = std::min(best, tIn);
      }
    }
    if (best == std::numeric_limits<double>::infinity()) return std::nullopt;
    return Vec2(from + best * d);
  }

  mutable int rays = 0;  ///< ray casts made so far

 private:
  Grid<std::uint8_t> truth_;
};

}  // namespace fleet::testing
