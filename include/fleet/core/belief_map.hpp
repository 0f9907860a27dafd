#pragma once

// A robot's belief map: the prior map every robot starts from (one immutable copy shared by
// all) plus the cells this robot has seen to differ from it. Memory grows with what the robot
// learnt, not with the map.

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "fleet/core/cell.hpp"
#include "fleet/core/grid.hpp"

namespace fleet {

/// Blocked (1) or free (0) per cell: a shared prior grid and a sparse overlay of differences.
class BeliefMap {
 public:
  /// An empty 0 x 0 belief.
  BeliefMap() : prior_(std::make_shared<const Grid<std::uint8_t>>()) {}
  /// Believes `prior` (shared, never modified) until set() records a difference.
  explicit BeliefMap(std::shared_ptr<const Grid<std::uint8_t>> prior) : prior_(std::move(prior)) {
    assert(prior_ != nullptr);
  }

  /// Number of columns.
  int width() const { return prior_->width(); }
  /// Number of rows.
  int height() const { return prior_->height(); }
  /// True when the cell lies inside the map.
  bool contains(Cell c) const { return prior_->contains(c); }
  /// 1 when the cell (inside the map) is believed blocked, else 0.
  std::uint8_t operator[](Cell c) const {
    if (!overlay_.empty()) {
      const auto it = overlay_.find(index(c));
      if (it != overlay_.end()) return it->second;
    }
    return (*prior_)[c];
  }
  /// Believes the cell (inside the map) blocked (value != 0) or free; a value equal to the
  /// prior's forgets the difference.
  void set(Cell c, std::uint8_t value) {
    value = value != 0 ? 1 : 0;
    const std::uint32_t i = index(c);
    if (value == ((*prior_)[c] != 0 ? 1 : 0))
      overlay_.erase(i);
    else
      overlay_[i] = value;
  }

  /// Cells believed differently from the prior.
  std::size_t differences() const { return overlay_.size(); }
  /// Those cells, sorted.
  std::vector<Cell> differingCells() const {
    std::vector<Cell> cells;
    cells.reserve(overlay_.size());
    for (const auto& [i, value] : overlay_) cells.push_back(prior_->cellAt(i));
    std::sort(cells.begin(), cells.end());
    return cells;
  }
  /// The shared prior grid.
  const Grid<std::uint8_t>& prior() const { return *prior_; }
  /// The belief as a dense grid (a full copy: for callers that need one).
  Grid<std::uint8_t> toGrid() const {
    Grid<std::uint8_t> out = *prior_;
    for (const auto& [i, value] : overlay_) out[static_cast<std::size_t>(i)] = value;
    return out;
  }

 private:
  std::uint32_t index(Cell c) const { return static_cast<std::uint32_t>(prior_->index(c)); }

  std::shared_ptr<const Grid<std::uint8_t>> prior_;
  std::unordered_map<std::uint32_t, std::uint8_t> overlay_;  // cell index -> believed value
};

}  // namespace fleet
