#pragma once

// An independent reference planner for the tests: a textbook forward Dijkstra over
// (cell, heading) with the cost function of docs/design.md written out again from the spec, sharing
// no code with src/planning.

#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <tuple>
#include <vector>

#include "fleet/core/grid.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet::testing {

/// Euclidean distance from (x, y) to the nearest blocked cell, by brute force.
inline double nearestObstacle(const Grid<std::uint8_t>& blocked, int x, int y) {
  double best = std::numeric_limits<double>::infinity();
  for (int by = 0; by < blocked.height(); ++by)
    for (int bx = 0; bx < blocked.width(); ++bx)
      if (blocked.at(bx, by)) best = std::min(best, std::hypot(bx - x, by - y));
  return best;
}

/// Optimal cost from start to goal (any final heading), infinity when unreachable.
inline double referenceCost(const Grid<std::uint8_t>& blocked, const Grid<double>& elevation,
                            double cellSize, const GridWeights& w, Cell start, Cell goal) {
  const int width = blocked.width();
  const int height = blocked.height();
  const double inf = std::numeric_limits<double>::infinity();
  auto isFree = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < width && y < height && blocked.at(x, y) == 0;
  };
  if (!isFree(start.x, start.y) || !isFree(goal.x, goal.y)) return inf;
  // heading 8 = none; headings as angle / 45 degrees, counter-clockwise from east
  const int dxs[8] = {1, 1, 0, -1, -1, -1, 0, 1};
  const int dys[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  std::vector<double> dist(static_cast<std::size_t>(width) * height * 9, inf);
  auto id = [&](int x, int y, int h) { return (static_cast<std::size_t>(y) * width + x) * 9 + h; };
  using Item = std::tuple<double, int, int, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[id(start.x, start.y, 8)] = 0;
  queue.emplace(0.0, start.x, start.y, 8);
  while (!queue.empty()) {
    const auto [d, x, y, h] = queue.top();
    queue.pop();
    if (d > dist[id(x, y, h)]) continue;
    if (x == goal.x && y == goal.y) return d;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + dxs[k];
      const int ny = y + dys[k];
      if (!isFree(nx, ny)) continue;
      const bool diagonal = dxs[k] != 0 && dys[k] != 0;
      if (diagonal && (!isFree(x + dxs[k], y) || !isFree(x, y + dys[k]))) continue;
      const double length = diagonal ? std::sqrt(2.0) : 1.0;
      double slope = 0;
      if (elevation.size() > 0)
        slope = std::abs(elevation.at(nx, ny) - elevation.at(x, y)) / (length * cellSize);
      double penalty = 0;
      if (w.obstacleRadius > 0) {
        const double near = nearestObstacle(blocked, nx, ny);
        if (near < w.obstacleRadius) penalty = 1.0 - near / w.obstacleRadius;
      }
      double turn = 0;
      if (h != 8) {
        const int change = std::abs(h - k) > 4 ? 8 - std::abs(h - k) : std::abs(h - k);
        turn = change;
      }
      const double c =
          length * (w.distance + w.slope * slope) + w.obstacle * penalty + w.turn * turn;
      const int nh = w.turn > 0 ? k : 8;
      if (d + c < dist[id(nx, ny, nh)]) {
        dist[id(nx, ny, nh)] = d + c;
        queue.emplace(d + c, nx, ny, nh);
      }
    }
  }
  return inf;
}

/// A random map: each cell blocked with probability `density` (seeded, deterministic).
Grid<std::uint8_t> randomMap(int width, int height, double density, std::uint32_t seed);

}  // namespace fleet::testing
