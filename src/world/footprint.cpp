#include "fleet/world/footprint.hpp"

#include <cmath>
#include <vector>

namespace fleet {

int footprintReach(double size) {
  if (!(size > 1.0)) return 0;
  // the smallest k with k + 0.5 >= size / 2 + clearance: the nearest cell it leaves free has its
  // edge at k + 0.5 from the centre, so the footprint with its clearance never touches it
  return static_cast<int>(std::ceil(size / 2.0 + kFootprintClearance - 0.5));
}

Grid<std::uint8_t> inflateBlocked(const Grid<std::uint8_t>& blocked, int reach) {
  const int w = blocked.width();
  const int h = blocked.height();
  if (reach <= 0) return blocked;
  // sum[y][x]: blocked cells in [0, x) x [0, y)
  std::vector<std::int64_t> sum(static_cast<std::size_t>(w + 1) * (h + 1), 0);
  const auto s = [&](int x, int y) -> std::int64_t& {
    return sum[static_cast<std::size_t>(y) * (w + 1) + x];
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      s(x + 1, y + 1) = s(x, y + 1) + s(x + 1, y) - s(x, y) + (blocked.at(x, y) != 0 ? 1 : 0);
  Grid<std::uint8_t> out(w, h, 1);
  for (int y = reach; y < h - reach; ++y)
    for (int x = reach; x < w - reach; ++x) {
      const int x0 = x - reach, x1 = x + reach + 1, y0 = y - reach, y1 = y + reach + 1;
      out.at(x, y) = s(x1, y1) - s(x0, y1) - s(x1, y0) + s(x0, y0) > 0 ? 1 : 0;
    }
  return out;
}

Grid<int> freeComponents(const Grid<std::uint8_t>& blocked) {
  const int w = blocked.width();
  const int h = blocked.height();
  Grid<int> label(w, h, -1);
  const auto free = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && blocked.at(x, y) == 0;
  };
  std::vector<Cell> stack;
  int next = 0;
  for (int y0 = 0; y0 < h; ++y0)
    for (int x0 = 0; x0 < w; ++x0) {
      if (!free(x0, y0) || label.at(x0, y0) >= 0) continue;
      label.at(x0, y0) = next;
      stack.push_back({x0, y0});
      while (!stack.empty()) {
        const Cell c = stack.back();
        stack.pop_back();
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int x = c.x + dx;
            const int y = c.y + dy;
            if ((dx == 0 && dy == 0) || !free(x, y) || label.at(x, y) >= 0) continue;
            if (dx != 0 && dy != 0 && (!free(c.x + dx, c.y) || !free(c.x, c.y + dy))) continue;
            label.at(x, y) = next;
            stack.push_back({x, y});
          }
      }
      ++next;
    }
  return label;
}

}  // namespace fleet
