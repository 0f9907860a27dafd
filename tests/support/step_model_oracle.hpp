#pragma once

// The grid fallback's synchronised step model for the tests of its internals
// (src/coordination/grid_fallback_search.hpp): a model built from a drawn grid, the rules of a
// valid step written out again on cell coordinates, and a brute-force search over joint
// configurations.

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "coordination/grid_fallback_search.hpp"

namespace fleet::testing {

/// A step model on `rows` (drawn top row first, '#' blocked, anything else free), cells
/// numbered y * width + x with y = 0 at the bottom, for agents of the given speeds and sizes.
inline fallback::StepModel stepModelOf(const std::vector<std::string>& rows,
                                       const std::vector<double>& speed,
                                       const std::vector<double>& size, double margin = 0.1) {
  fallback::StepModel model;
  model.height = static_cast<int>(rows.size());
  model.width = static_cast<int>(rows.front().size());
  const auto isFree = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < model.width && y < model.height &&
           rows[static_cast<std::size_t>(model.height - 1 - y)][static_cast<std::size_t>(x)] != '#';
  };
  const int dx[fallback::kMoves] = {1, 0, -1, 0};
  const int dy[fallback::kMoves] = {0, 1, 0, -1};
  model.neighbours.assign(static_cast<std::size_t>(model.cells() * fallback::kMoves), -1);
  for (int y = 0; y < model.height; ++y)
    for (int x = 0; x < model.width; ++x)
      for (int d = 0; d < fallback::kMoves; ++d)
        if (isFree(x, y) && isFree(x + dx[d], y + dy[d]))
          model.neighbours[static_cast<std::size_t>((y * model.width + x) * fallback::kMoves + d)] =
              (y + dy[d]) * model.width + x + dx[d];
  model.speed = speed;
  model.size = size;
  model.margin = margin;
  return model;
}

/// True when `cell` of the drawn grid is free.
inline bool stepCellFree(const std::vector<std::string>& rows, int width, int cell) {
  const int x = cell % width;
  const int y = cell / width;
  return rows[rows.size() - 1 - static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] != '#';
}

/// The rules of one synchronised step, from the model's description: each agent stays or
/// moves one cell along x or y onto a free cell; no two end on one cell; an agent entering the
/// cell another leaves moves in that one's direction, and a faster follower may do so only
/// when the leader's speed over its own is at least their clearance. Pairwise, on coordinates.
inline bool specValidStep(const std::vector<std::string>& rows, const fallback::StepModel& model,
                          const std::vector<int>& from, const std::vector<int>& to) {
  const int w = model.width;
  const std::size_t n = from.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (from[i] < 0 || from[i] >= model.cells() || to[i] < 0 || to[i] >= model.cells())
      return false;
    if (to[i] == from[i]) continue;
    const int ddx = to[i] % w - from[i] % w;
    const int ddy = to[i] / w - from[i] / w;
    if (std::abs(ddx) + std::abs(ddy) != 1 || !stepCellFree(rows, w, to[i])) return false;
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      if (to[i] == to[j]) return false;
      if (to[i] == from[i] || to[i] != from[j]) continue;
      // i enters the cell j leaves (or stays on)
      if (to[j] - from[j] != to[i] - from[i]) return false;
      const double leader = model.speed[j];
      const double follower = model.speed[i];
      const double h = 0.5 * (model.size[i] + model.size[j]) + model.margin;
      if (leader < follower && leader / follower < h + 1e-9) return false;
    }
  return true;
}

/// 4-connected BFS distances of every cell to each agent's goal (agent * cells + cell), as
/// searchLacam takes them.
inline std::vector<int> stepDistances(const fallback::StepModel& model,
                                      const std::vector<int>& goals) {
  const auto cells = static_cast<std::size_t>(model.cells());
  std::vector<int> dist(goals.size() * cells, fallback::kUnreachable);
  for (std::size_t a = 0; a < goals.size(); ++a) {
    int* d = &dist[a * cells];
    std::deque<int> queue{goals[a]};
    d[goals[a]] = 0;
    while (!queue.empty()) {
      const int c = queue.front();
      queue.pop_front();
      for (int k = 0; k < fallback::kMoves; ++k) {
        const int nb = model.neighbour(c, k);
        if (nb >= 0 && d[nb] == fallback::kUnreachable) {
          d[nb] = d[c] + 1;
          queue.push_back(nb);
        }
      }
    }
  }
  return dist;
}

/// Every joint configuration reachable from `starts` by valid steps (specValidStep over all
/// 5^n combinations of stays and moves), by breadth-first search.
inline std::map<std::vector<int>, int> reachableConfigs(const std::vector<std::string>& rows,
                                                        const fallback::StepModel& model,
                                                        const std::vector<int>& starts) {
  std::map<std::vector<int>, int> depth{{starts, 0}};
  std::deque<std::vector<int>> queue{starts};
  const std::size_t n = starts.size();
  while (!queue.empty()) {
    const std::vector<int> q = queue.front();
    queue.pop_front();
    std::size_t combos = 1;
    for (std::size_t i = 0; i < n; ++i) combos *= 5;
    for (std::size_t code = 0; code < combos; ++code) {
      std::vector<int> next = q;
      std::size_t c = code;
      bool possible = true;
      for (std::size_t i = 0; i < n && possible; ++i, c /= 5) {
        const int move = static_cast<int>(c % 5);  // 4: stay
        if (move < fallback::kMoves) next[i] = model.neighbour(q[i], move);
        possible = next[i] >= 0;
      }
      if (!possible || depth.count(next) != 0 || !specValidStep(rows, model, q, next)) continue;
      depth[next] = depth[q] + 1;
      queue.push_back(next);
    }
  }
  return depth;
}

}  // namespace fleet::testing
