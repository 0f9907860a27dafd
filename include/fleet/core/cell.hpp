#pragma once

#include <cstdint>
#include <functional>

namespace fleet {

/// A grid cell by integer coordinates: x to the right, y up (row 0 at the bottom).
struct Cell {
  int x = 0;  ///< column
  int y = 0;  ///< row, 0 at the bottom

  friend constexpr bool operator==(Cell, Cell) = default;
  /// Orders by y, then x (row-major), for deterministic iteration.
  friend constexpr bool operator<(Cell a, Cell b) { return a.y != b.y ? a.y < b.y : a.x < b.x; }
};

/// The eight compass moves, counter-clockwise from east; index = heading in units of 45 degrees.
inline constexpr int kDirX[8] = {1, 1, 0, -1, -1, -1, 0, 1};
/// y components of the eight compass moves (see kDirX).
inline constexpr int kDirY[8] = {0, 1, 1, 1, 0, -1, -1, -1};

/// The heading (0..7) of a unit move (dx, dy), or -1 if it is not one of the eight moves.
constexpr int headingOf(int dx, int dy) {
  for (int d = 0; d < 8; ++d)
    if (kDirX[d] == dx && kDirY[d] == dy) return d;
  return -1;
}

/// Smallest rotation between two headings, in units of 45 degrees (0..4).
constexpr int headingChange(int a, int b) {
  const int d = (a - b + 8) % 8;
  return d > 4 ? 8 - d : d;
}

}  // namespace fleet
