#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "fleet/core/cell.hpp"
#include "fleet/core/grid.hpp"
#include "fleet/planning/shared_array.hpp"
#include "fleet/world/grid_cost_spec.hpp"

namespace fleet {

/// The 8-connected grid as a graph for D*, with the report's weighted arc cost
/// (docs/design.md "Grid and cost function"). A diagonal move needs both orthogonal cells free.
/// With a non-zero turning weight a state is (cell, heading of the move that entered it), so
/// the turning penalty is an exact arc cost; otherwise a state is a cell.
/// Copies share their arrays until one of them changes (copy on write): robots whose graphs
/// are copies of one prior graph hold only what they changed.
class GridGraph {
 public:
  /// Dense state id.
  using State = std::uint32_t;
  /// Heading value of a state nobody has entered yet (the robot's start): turning is free.
  static constexpr int kNoHeading = 8;
  /// States per cell when headings are on: the eight compass headings plus kNoHeading.
  static constexpr State kHeadingsPerCell = kNoHeading + 1;
  /// Cost of an arc that cannot be taken.
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  /// A graph over `blocked` (1 = obstacle) with `elevation` in metres (empty grid = flat);
  /// arcs steeper than weights.maxSlope (rise over run) cost infinity.
  GridGraph(const Grid<std::uint8_t>& blocked, const Grid<double>& elevation, double cellSize,
            const GridWeights& weights);

  /// Grid width in cells.
  int width() const { return width_; }
  /// Grid height in cells.
  int height() const { return height_; }
  /// True when states carry a heading (turning weight > 0).
  bool hasHeadings() const { return hasHeadings_; }
  /// Size of the dense state id range (ids of border padding included, never used).
  std::size_t stateCount() const { return flags_.size() * statesPerCell(); }
  /// The weights the costs use.
  const GridWeights& weights() const { return weights_; }

  /// True when c is inside the grid.
  bool contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  /// True when c (inside the grid) is an obstacle.
  bool isBlocked(Cell c) const { return flags_[paddedIndex(c)] == kBlockedCell; }
  /// Clearance penalty of c in [0, 1): 1 - d/obstacle_radius for an obstacle at distance d.
  double clearancePenalty(Cell c) const;

  /// The state of a cell (inside the grid) entered with `heading` (ignored without headings).
  State stateOf(Cell c, int heading = kNoHeading) const;
  /// The cell of a state.
  Cell cellOf(State s) const;
  /// The heading of a state (kNoHeading without headings).
  int headingOf(State s) const {
    return hasHeadings_ ? static_cast<int>(s % kHeadingsPerCell) : kNoHeading;
  }
  /// Every state of the goal cell (D*'s sources, h = 0).
  std::vector<State> goalStates(Cell goal) const;

  /// Calls f(y, cost of x -> y) for every arc out of x.
  template <class F>
  void forEachSuccessor(State x, F&& f) const;
  /// Calls f(y, cost of y -> x) for every arc into x.
  template <class F>
  void forEachPredecessor(State x, F&& f) const;
  /// Cost of the arc x -> y; infinity if there is no such arc or it is blocked.
  double cost(State x, State y) const;

  /// Sets cells blocked or free; returns every state an arc cost of which changed as a head
  /// (sorted, unique): call D*'s MODIFY-COST on each.
  std::vector<State> setBlocked(std::span<const Cell> cells, bool blocked);

  /// Sets an extra cost for entering each of `cells` (on top of the cost function; 0 removes
  /// it), e.g. a detour's penalty on another robot's path; returns the states whose incoming
  /// arc costs changed (sorted, unique): call D*'s MODIFY-COST on each.
  std::vector<State> setExtraCost(std::span<const Cell> cells, double cost);
  /// The extra cost of entering c (0 unless setExtraCost set one).
  double extraCost(Cell c) const { return extra_.empty() ? 0.0 : extra_[paddedIndex(c)]; }

 private:
  static constexpr std::uint8_t kFreeCell = 0;
  static constexpr std::uint8_t kBlockedCell = 1;
  static constexpr std::uint8_t kOutside = 2;

  std::size_t statesPerCell() const { return hasHeadings_ ? kHeadingsPerCell : 1; }
  std::uint32_t paddedIndex(Cell c) const {
    return static_cast<std::uint32_t>((c.y + 1) * stride_ + c.x + 1);
  }
  Cell cellOfPadded(std::uint32_t p) const {
    return {static_cast<int>(p % stride_) - 1, static_cast<int>(p / stride_) - 1};
  }
  // every state of the cells (all headings), sorted and unique
  std::vector<State> statesOfCells(const std::vector<Cell>& cells) const;
  // cost of moving from padded cell a in direction d, without the turning term
  double moveCost(std::uint32_t a, int d) const;
  double turnCost(int from, int to) const {
    return from == kNoHeading ? 0.0 : weights_.turn * headingChange(from, to);
  }
  double computePenalty(Cell c) const;

  int width_;
  int height_;
  int stride_;  // padded row length
  bool hasHeadings_;
  double cellSize_;
  GridWeights weights_;
  std::int32_t offset_[8];           // padded index step per direction
  double stepLength_[8];             // 1 or sqrt(2)
  SharedArray<std::uint8_t> flags_;  // free / blocked / outside, padded by one cell
  SharedArray<double> elevation_;    // padded; empty when neither slope weight nor max_slope
  SharedArray<double> penalty_;      // padded; empty when the obstacle weight is 0
  SharedArray<double> extra_;        // padded; empty until setExtraCost is first called
  struct Offset {
    int dx, dy;
    double distance;
  };
  std::vector<Offset> clearanceOffsets_;  // within obstacle_radius, nearest first
};

inline double GridGraph::moveCost(std::uint32_t a, int d) const {
  const std::uint32_t b = a + offset_[d];
  if ((flags_[a] | flags_[b]) != kFreeCell) return kInfinity;
  if (d & 1) {
    // diagonal: both orthogonal cells must be free (no corner cutting)
    if ((flags_[a + offset_[(d + 7) & 7]] | flags_[a + offset_[(d + 1) & 7]]) != kFreeCell)
      return kInfinity;
  }
  const double length = stepLength_[d];
  double slope = 0.0;
  if (!elevation_.empty()) {
    const double rise = elevation_[b] - elevation_[a];
    slope = (rise < 0 ? -rise : rise) / (length * cellSize_);
    if (slope > weights_.maxSlope) return kInfinity;  // too steep (terrain.max_slope)
  }
  double c = length * (weights_.distance + weights_.slope * slope);
  if (!penalty_.empty()) c += weights_.obstacle * penalty_[b];
  if (!extra_.empty()) c += extra_[b];
  return c;
}

template <class F>
void GridGraph::forEachSuccessor(State x, F&& f) const {
  if (!hasHeadings_) {
    for (int d = 0; d < 8; ++d) {
      const std::uint32_t y = x + offset_[d];
      if (flags_[y] != kOutside) f(State{y}, moveCost(x, d));
    }
    return;
  }
  const std::uint32_t a = x / kHeadingsPerCell;
  const int heading = static_cast<int>(x % kHeadingsPerCell);
  for (int d = 0; d < 8; ++d) {
    const std::uint32_t b = a + offset_[d];
    if (flags_[b] != kOutside)
      f(State{b * kHeadingsPerCell + d}, moveCost(a, d) + turnCost(heading, d));
  }
}

template <class F>
void GridGraph::forEachPredecessor(State x, F&& f) const {
  if (!hasHeadings_) {
    for (int d = 0; d < 8; ++d) {
      const std::uint32_t y = x - offset_[d];
      if (flags_[y] != kOutside) f(State{y}, moveCost(y, d));
    }
    return;
  }
  const int heading = static_cast<int>(x % kHeadingsPerCell);
  if (heading == kNoHeading) return;  // nothing enters a state without a heading
  const std::uint32_t a = x / kHeadingsPerCell - offset_[heading];
  if (flags_[a] == kOutside) return;
  const double move = moveCost(a, heading);
  for (int from = 0; from <= kNoHeading; ++from)
    f(State{a * kHeadingsPerCell + from}, move + turnCost(from, heading));
}

}  // namespace fleet
