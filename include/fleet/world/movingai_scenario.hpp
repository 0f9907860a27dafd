#pragma once

// MovingAI MAPF benchmark instances as Fleet teams: N rows of a `.scen` file, from row K on,
// become robots r0, r1, ... on the `.map` (y-down rows flipped to Fleet's y-up cells).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fleet/core/grid.hpp"
#include "fleet/world/movingai.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet {

/// A `.scen` file's queries together with where each row stands in the file (for errors).
struct MovingAiScenarioFile {
  std::string path;                         ///< file it was read from
  std::vector<MovingAiQuery> queries;       ///< rows in file order (row 0 after `version 1`)
  std::vector<int> lines;                   ///< 1-based line of each row
  std::vector<std::array<int, 9>> columns;  ///< 1-based column of each row's 9 fields
};

/// Reads a `.scen` file (parseMovingAiScenarios) and records each row's line and columns;
/// throws InputError naming file:line:column on malformed input.
MovingAiScenarioFile loadMovingAiScenarioFile(const std::string& path);
/// Parses `.scen` text; `path` is only used in error messages.
MovingAiScenarioFile parseMovingAiScenarioFile(const std::string& text, const std::string& path);

/// Fails (InputError at the row's field, with line and column) unless every row of `scen` was
/// written for a `width` x `height` map and names start and goal cells inside it.
void checkScenarioRows(const MovingAiScenarioFile& scen, int width, int height);

/// The robots of rows `offset`, `offset + 1`, ... of `scen` on the map `blocked` (Fleet frame,
/// y up), until there are `agents` of them or the rows run out: a row whose start is an
/// earlier robot's start, or whose goal is an earlier robot's goal, is skipped. Robot i is
/// named `r<i>`, speed 1, size 0.8, colour defaultRobotColor(i). Throws InputError located in
/// the `.scen` file when a row used lies outside the map, is blocked, or was written for a map
/// of another size (checkScenarioRows, on every row). Returns fewer than `agents` robots when the
/// file ends first (the caller reports that where the request was made, see scenarioShortage).
std::vector<RobotSpec> selectScenarioRobots(const MovingAiScenarioFile& scen,
                                            const Grid<std::uint8_t>& blocked, int agents,
                                            int offset);

/// The message for a request that `scen` cannot fill: `found` robots from row `offset` on,
/// `agents` wanted.
std::string scenarioShortage(const MovingAiScenarioFile& scen, int agents, int offset,
                             std::size_t found);

/// The world name of a scenario instance: `<scen stem>_n<agents>_o<offset>`.
std::string scenarioWorldName(const std::string& scenPath, int agents, int offset);

/// A whole world from a `.map` and `agents` robots of a `.scen` from row `offset` on (every
/// other setting at its default): what `fleet run --map --scen --agents --offset` runs.
/// Throws InputError (the `.map`, the `.scen`, or too few rows, naming the `.scen`).
WorldSpec loadMovingAiScenarioWorld(const std::string& mapPath, const std::string& scenPath,
                                    int agents, int offset);

}  // namespace fleet
