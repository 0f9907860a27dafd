#include "fleet/sensing/sensor.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace fleet {
namespace {

// Tolerance of the visibility tests: rounding (1e-6) plus Box2D's polygon skin (2 x 0.01).
constexpr double kHitEps = 1e-6 + 0.02;
// Slack on the inclusive range test, so a centre exactly at `range` survives rounding.
constexpr double kRangeSlack = 1e-9;

// True when p lies in the unit square of c, expanded by kHitEps on every side.
bool insideCell(const Vec2& p, Cell c) {
  const double half = 0.5 + kHitEps;
  return std::abs(p.x() - c.x) <= half && std::abs(p.y() - c.y) <= half;
}

// Line-of-sight test for one cell whose true state is `blocked` (see the header).
bool visible(const Vec2& from, Cell c, bool blocked, const WorldProbe& world) {
  const Vec2 centre = centreOf(c);
  const std::optional<Vec2> hit = world.firstObstacleHit(from, centre);
  if (blocked) return hit.has_value() && insideCell(*hit, c);
  return !hit.has_value() || (*hit - from).norm() >= (centre - from).norm() - kHitEps;
}

void believe(Grid<std::uint8_t>& belief, Cell c, bool blocked) {
  belief[c] = blocked ? 1 : 0;
}
void believe(BeliefMap& belief, Cell c, bool blocked) {
  belief.set(c, blocked ? 1 : 0);
}

// senseAndUpdate on either kind of belief (see the header)
template <class Belief>
Discrepancies senseInto(const SensorSpec& sensor, const Vec2& position, const WorldProbe& world,
                        Belief& belief) {
  Discrepancies out;
  const double range = std::max(sensor.range, 0.0);
  const Vec2 reach(range, range);
  const std::vector<Cell> truth = world.obstacleCellsInBox(position - reach, position + reach);
  assert(std::is_sorted(truth.begin(), truth.end()));
  const Cell own = cellContaining(position);

  // Rows and columns whose centres can be in range, clipped to the belief grid; the robot's
  // own cell is always included (it may lie outside a range below ~0.71 cells).
  const int y0 = std::max(0, std::min(own.y, static_cast<int>(std::ceil(position.y() - range))));
  const int y1 = std::min(belief.height() - 1,
                          std::max(own.y, static_cast<int>(std::floor(position.y() + range))));
  const int x0 = std::max(0, std::min(own.x, static_cast<int>(std::ceil(position.x() - range))));
  const int x1 = std::min(belief.width() - 1,
                          std::max(own.x, static_cast<int>(std::floor(position.x() + range))));
  const double range2 = range * range + kRangeSlack;

  for (int y = y0; y <= y1; ++y) {  // row-major, so both outputs come out sorted
    for (int x = x0; x <= x1; ++x) {
      const Cell c{x, y};
      const bool isOwn = c == own;
      if (!isOwn && (centreOf(c) - position).squaredNorm() > range2) continue;
      const bool blocked = std::binary_search(truth.begin(), truth.end(), c);
      const std::uint8_t believed = belief[c];
      // Where belief already matches the truth, seeing the cell or not changes nothing, so
      // the (expensive) ray cast is only made for cells that differ.
      if ((believed != 0) == blocked) continue;
      if (sensor.lineOfSight && !isOwn && !visible(position, c, blocked, world)) continue;
      believe(belief, c, blocked);
      (blocked ? out.nowBlocked : out.nowFree).push_back(c);
    }
  }
  return out;
}

}  // namespace

Discrepancies senseAndUpdate(const SensorSpec& sensor, const Vec2& position,
                             const WorldProbe& world, Grid<std::uint8_t>& belief) {
  return senseInto(sensor, position, world, belief);
}

Discrepancies senseAndUpdate(const SensorSpec& sensor, const Vec2& position,
                             const WorldProbe& world, BeliefMap& belief) {
  return senseInto(sensor, position, world, belief);
}

}  // namespace fleet
