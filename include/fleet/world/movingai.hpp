#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fleet/core/cell.hpp"
#include "fleet/core/grid.hpp"

namespace fleet {

/// A MovingAI `.map` (type octile). Cells are stored in Fleet's frame (y up): the map's row r
/// (counted from the top, as in the file) is Fleet row `height - 1 - r`.
struct MovingAiMap {
  std::string path;            ///< file it was read from
  Grid<std::uint8_t> blocked;  ///< 1 where the map has anything but `.` or `G`
};

/// One query of a MovingAI `.scen` file, in the file's own coordinates (y down).
struct MovingAiQuery {
  int bucket = 0;              ///< difficulty bucket
  std::string map;             ///< map name as written
  int mapWidth = 0;            ///< width the scenario assumes
  int mapHeight = 0;           ///< height the scenario assumes
  int startX = 0, startY = 0;  ///< start column, row from the top
  int goalX = 0, goalY = 0;    ///< goal column, row from the top
  double optimalLength = 0.0;  ///< octile optimal length, no corner cutting
};

/// Reads a `.map` file; throws InputError naming file:line:column on malformed input.
MovingAiMap loadMovingAiMap(const std::string& path);
/// Parses `.map` text; `path` is only used in error messages.
MovingAiMap parseMovingAiMap(const std::string& text, const std::string& path);

/// Reads a `.scen` file (version 1); throws InputError on malformed input.
std::vector<MovingAiQuery> loadMovingAiScenarios(const std::string& path);
/// Parses `.scen` text; `path` is only used in error messages.
std::vector<MovingAiQuery> parseMovingAiScenarios(const std::string& text, const std::string& path);

/// Converts a MovingAI coordinate (column, row from the top) to a Fleet cell (y up).
inline Cell fromMovingAi(int x, int y, int height) {
  return {x, height - 1 - y};
}
/// Converts a Fleet cell back to MovingAI coordinates (column, row from the top).
inline Cell toMovingAi(Cell c, int height) {
  return {c.x, height - 1 - c.y};
}

}  // namespace fleet
