#include "fleet/planning/grid_graph.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace fleet {

GridGraph::GridGraph(const Grid<std::uint8_t>& blocked, const Grid<double>& elevation,
                     double cellSize, const GridWeights& weights)
    : width_(blocked.width()),
      height_(blocked.height()),
      stride_(blocked.width() + 2),
      hasHeadings_(weights.turn > 0),
      cellSize_(cellSize),
      weights_(weights),
      flags_(static_cast<std::size_t>(blocked.width() + 2) * (blocked.height() + 2), kOutside) {
  assert(cellSize > 0);
  for (int d = 0; d < 8; ++d) {
    offset_[d] = kDirX[d] + kDirY[d] * stride_;
    stepLength_[d] = (d & 1) ? std::numbers::sqrt2 : 1.0;
  }
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x)
      flags_.mutableAt(paddedIndex({x, y})) = blocked.at(x, y) ? kBlockedCell : kFreeCell;

  // elevations matter when slope costs something or a max_slope forbids steep arcs
  const bool slopeLimited = weights_.maxSlope < kInfinity;
  if ((weights_.slope > 0 || slopeLimited) && elevation.size() > 0) {
    assert(elevation.width() == width_ && elevation.height() == height_);
    elevation_ = SharedArray<double>(flags_.size(), 0.0);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x)
        elevation_.mutableAt(paddedIndex({x, y})) = elevation.at(x, y);
  }
  if (weights_.obstacle > 0 && weights_.obstacleRadius > 0) {
    const int reach = static_cast<int>(std::ceil(weights_.obstacleRadius));
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        const double distance = std::hypot(dx, dy);
        if ((dx != 0 || dy != 0) && distance < weights_.obstacleRadius)
          clearanceOffsets_.push_back({dx, dy, distance});
      }
    std::stable_sort(clearanceOffsets_.begin(), clearanceOffsets_.end(),
                     [](const Offset& a, const Offset& b) { return a.distance < b.distance; });
    penalty_ = SharedArray<double>(flags_.size(), 0.0);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x)
        penalty_.mutableAt(paddedIndex({x, y})) = computePenalty({x, y});
  }
}

double GridGraph::computePenalty(Cell c) const {
  if (isBlocked(c)) return 0.0;
  for (const Offset& o : clearanceOffsets_) {
    const Cell n{c.x + o.dx, c.y + o.dy};
    if (contains(n) && isBlocked(n)) return 1.0 - o.distance / weights_.obstacleRadius;
  }
  return 0.0;
}

double GridGraph::clearancePenalty(Cell c) const {
  return penalty_.empty() ? 0.0 : penalty_[paddedIndex(c)];
}

GridGraph::State GridGraph::stateOf(Cell c, int heading) const {
  assert(contains(c));
  const std::uint32_t p = paddedIndex(c);
  if (!hasHeadings_) return p;
  assert(heading >= 0 && heading <= kNoHeading);
  return p * kHeadingsPerCell + static_cast<std::uint32_t>(heading);
}

Cell GridGraph::cellOf(State s) const {
  return cellOfPadded(hasHeadings_ ? s / kHeadingsPerCell : s);
}

std::vector<GridGraph::State> GridGraph::goalStates(Cell goal) const {
  std::vector<State> goals;
  if (!hasHeadings_) {
    goals.push_back(stateOf(goal));
  } else {
    for (int h = 0; h <= kNoHeading; ++h) goals.push_back(stateOf(goal, h));
  }
  return goals;
}

double GridGraph::cost(State x, State y) const {
  double c = kInfinity;
  forEachSuccessor(x, [&](State s, double arc) {
    if (s == y) c = arc;
  });
  return c;
}

std::vector<GridGraph::State> GridGraph::setBlocked(std::span<const Cell> cells, bool blocked) {
  std::vector<Cell> changed;
  for (Cell c : cells) {
    assert(contains(c));
    const std::uint8_t flag = blocked ? kBlockedCell : kFreeCell;
    if (flags_[paddedIndex(c)] == flag) continue;
    flags_.mutableAt(paddedIndex(c)) = flag;
    changed.push_back(c);
  }
  // heads of changed arcs: the cell (arcs into it) and its neighbours (arcs out of it, and
  // diagonals that squeeze past it)
  std::vector<Cell> affected;
  for (Cell c : changed) {
    affected.push_back(c);
    for (int d = 0; d < 8; ++d) {
      const Cell n{c.x + kDirX[d], c.y + kDirY[d]};
      if (contains(n)) affected.push_back(n);
    }
  }
  // cells whose clearance penalty changed (arcs into them changed)
  if (!penalty_.empty()) {
    std::vector<Cell> window;
    for (Cell c : changed) {
      window.push_back(c);
      for (const Offset& o : clearanceOffsets_) window.push_back({c.x + o.dx, c.y + o.dy});
    }
    std::sort(window.begin(), window.end());
    window.erase(std::unique(window.begin(), window.end()), window.end());
    for (Cell c : window) {
      if (!contains(c)) continue;
      const double updated = computePenalty(c);
      if (updated != penalty_[paddedIndex(c)]) {
        penalty_.mutableAt(paddedIndex(c)) = updated;
        affected.push_back(c);
      }
    }
  }
  return statesOfCells(affected);
}

std::vector<GridGraph::State> GridGraph::setExtraCost(std::span<const Cell> cells, double cost) {
  assert(cost >= 0.0);
  if (extra_.empty()) {
    if (cost == 0.0) return {};
    extra_ = SharedArray<double>(flags_.size(), 0.0);
  }
  std::vector<Cell> changed;
  for (Cell c : cells) {
    assert(contains(c));
    if (extra_[paddedIndex(c)] == cost) continue;
    extra_.mutableAt(paddedIndex(c)) = cost;
    changed.push_back(c);
  }
  return statesOfCells(changed);
}

std::vector<GridGraph::State> GridGraph::statesOfCells(const std::vector<Cell>& cells) const {
  std::vector<State> states;
  for (Cell c : cells) {
    if (!hasHeadings_) {
      states.push_back(stateOf(c));
    } else {
      for (int h = 0; h <= kNoHeading; ++h) states.push_back(stateOf(c, h));
    }
  }
  std::sort(states.begin(), states.end());
  states.erase(std::unique(states.begin(), states.end()), states.end());
  return states;
}

}  // namespace fleet
