// Greedy merging of blocked cells into rectangles (one Box2D static body each).
//
// Scan order is row-major from the bottom row (y = 0), left to right. At the first blocked
// cell not yet covered, take the maximal horizontal run of blocked, uncovered cells to its
// right; then grow the rectangle upward while every cell of that run's columns in the next row
// is blocked and uncovered. The cells are marked covered and the scan continues after the run.
// Pure function of the grid: deterministic, exact cover, no overlaps.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fleet/physics/physics_world.hpp"

namespace fleet {

std::vector<ObstacleBlock> mergeIntoBlocks(const Grid<std::uint8_t>& blocked, int source,
                                           int eventIndex) {
  const int width = blocked.width();
  const int height = blocked.height();
  std::vector<std::uint8_t> used(blocked.size(), 0);
  auto open = [&](int x, int y) {
    const std::size_t i = blocked.index(x, y);
    return blocked[i] != 0 && used[i] == 0;
  };

  std::vector<ObstacleBlock> blocks;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (!open(x, y)) continue;
      int x1 = x;
      while (x1 + 1 < width && open(x1 + 1, y)) ++x1;
      int y1 = y;
      for (;;) {
        if (y1 + 1 >= height) break;
        bool rowOpen = true;
        for (int cx = x; cx <= x1 && rowOpen; ++cx) rowOpen = open(cx, y1 + 1);
        if (!rowOpen) break;
        ++y1;
      }
      for (int cy = y; cy <= y1; ++cy)
        for (int cx = x; cx <= x1; ++cx) used[blocked.index(cx, cy)] = 1;
      blocks.push_back(ObstacleBlock{Cell{x, y}, Cell{x1, y1}, source, eventIndex});
      x = x1;
    }
  }
  return blocks;
}

}  // namespace fleet
