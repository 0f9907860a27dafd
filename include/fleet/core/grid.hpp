#pragma once

#include <cassert>
#include <cstddef>
#include <vector>

#include "fleet/core/cell.hpp"

namespace fleet {

/// A dense W x H array of T, stored row-major with row 0 (y = 0) first.
template <class T>
class Grid {
 public:
  Grid() = default;
  /// A width x height grid filled with `fill`.
  Grid(int width, int height, T fill = T{})
      : width_(width), height_(height), data_(static_cast<std::size_t>(width) * height, fill) {
    assert(width >= 0 && height >= 0);
  }

  /// Number of columns.
  int width() const { return width_; }
  /// Number of rows.
  int height() const { return height_; }
  /// Number of cells.
  std::size_t size() const { return data_.size(); }
  /// True when (x, y) lies inside the grid.
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  /// True when the cell lies inside the grid.
  bool contains(Cell c) const { return contains(c.x, c.y); }
  /// Flat index of (x, y); (x, y) must be inside.
  std::size_t index(int x, int y) const {
    assert(contains(x, y));
    return static_cast<std::size_t>(y) * width_ + x;
  }
  /// Flat index of a cell inside the grid.
  std::size_t index(Cell c) const { return index(c.x, c.y); }
  /// The cell at a flat index.
  Cell cellAt(std::size_t i) const {
    return {static_cast<int>(i % width_), static_cast<int>(i / width_)};
  }

  /// Element at (x, y).
  T& at(int x, int y) { return data_[index(x, y)]; }
  /// Element at (x, y).
  const T& at(int x, int y) const { return data_[index(x, y)]; }
  /// Element at a cell.
  T& operator[](Cell c) { return data_[index(c)]; }
  /// Element at a cell.
  const T& operator[](Cell c) const { return data_[index(c)]; }
  /// Element at a flat index.
  T& operator[](std::size_t i) { return data_[i]; }
  /// Element at a flat index.
  const T& operator[](std::size_t i) const { return data_[i]; }

  /// Raw row-major storage.
  const std::vector<T>& data() const { return data_; }

  friend bool operator==(const Grid&, const Grid&) = default;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<T> data_;
};

}  // namespace fleet
