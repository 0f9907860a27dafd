#include "fleet/world/movingai_scenario.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "fleet/core/diagnostic.hpp"
#include "fleet/world/color.hpp"
#include "fleet/world/input_file.hpp"
#include "fleet/world/limits.hpp"

namespace fleet {
namespace {

std::string cellText(int x, int y) {
  return "(" + std::to_string(x) + "," + std::to_string(y) + ")";
}

[[noreturn]] void failRow(const MovingAiScenarioFile& scen, std::size_t row, int field,
                          const std::string& name, const std::string& message) {
  const int line = row < scen.lines.size() ? scen.lines[row] : 0;
  const int column = row < scen.columns.size() ? scen.columns[row][field] : 0;
  throw InputError(Diagnostic{{scen.path, line, column}, name, message});
}

// fails unless the row's cell (file coordinates: column, row from the top) is a free cell
void checkRowCell(const MovingAiScenarioFile& scen, std::size_t row, int field, const char* name,
                  int x, int y, const Grid<std::uint8_t>& blocked) {
  const int w = blocked.width();
  const int h = blocked.height();
  if (x >= w || y >= h)
    failRow(scen, row, x >= w ? field : field + 1, name,
            "cell " + cellText(x, y) + " of row " + std::to_string(row) + " is outside the " +
                std::to_string(w) + "x" + std::to_string(h) + " map");
  if (blocked[fromMovingAi(x, y, h)])
    failRow(scen, row, field, name,
            "cell " + cellText(x, y) + " of row " + std::to_string(row) +
                " (file coordinates, y down) is blocked");
}

}  // namespace

void checkScenarioRows(const MovingAiScenarioFile& scen, int width, int height) {
  for (std::size_t row = 0; row < scen.queries.size(); ++row) {
    const MovingAiQuery& q = scen.queries[row];
    if (q.mapWidth != width || q.mapHeight != height)
      failRow(scen, row, q.mapWidth != width ? 2 : 3, q.mapWidth != width ? "width" : "height",
              "row " + std::to_string(row) + " is for a " + std::to_string(q.mapWidth) + "x" +
                  std::to_string(q.mapHeight) + " map, the map is " + std::to_string(width) + "x" +
                  std::to_string(height));
    for (const auto& [field, name, x, y] :
         {std::tuple{4, "start", q.startX, q.startY}, std::tuple{6, "goal", q.goalX, q.goalY}})
      if (x >= width || y >= height)
        failRow(scen, row, x >= width ? field : field + 1, name,
                "cell " + cellText(x, y) + " of row " + std::to_string(row) + " is outside the " +
                    std::to_string(width) + "x" + std::to_string(height) + " map");
  }
}

MovingAiScenarioFile parseMovingAiScenarioFile(const std::string& text, const std::string& path) {
  MovingAiScenarioFile scen;
  scen.path = path;
  scen.queries = parseMovingAiScenarios(text, path);
  // where each row is: the parser's rules (lines split at '\n', a trailing '\r' dropped, empty
  // lines after the first skipped, fields split at tabs)
  std::size_t begin = 0;
  int lineNo = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++lineNo;
    begin = end + 1;
    if (lineNo == 1 || line.empty()) continue;
    std::array<int, 9> columns{};
    std::size_t field = 0;
    for (std::size_t at = 0; field < columns.size(); ++field) {
      columns[field] = static_cast<int>(at) + 1;
      const std::size_t tab = line.find('\t', at);
      if (tab == std::string::npos) break;
      at = tab + 1;
    }
    scen.lines.push_back(lineNo);
    scen.columns.push_back(columns);
  }
  scen.lines.resize(scen.queries.size());
  scen.columns.resize(scen.queries.size());
  return scen;
}

MovingAiScenarioFile loadMovingAiScenarioFile(const std::string& path) {
  return parseMovingAiScenarioFile(readInputFile(path), path);
}

std::vector<RobotSpec> selectScenarioRobots(const MovingAiScenarioFile& scen,
                                            const Grid<std::uint8_t>& blocked, int agents,
                                            int offset) {
  std::vector<RobotSpec> robots;
  checkScenarioRows(scen, blocked.width(), blocked.height());
  if (agents <= 0 || offset < 0) return robots;
  std::set<Cell> starts;
  std::set<Cell> goals;
  const int h = blocked.height();
  for (std::size_t row = static_cast<std::size_t>(offset);
       row < scen.queries.size() && robots.size() < static_cast<std::size_t>(agents); ++row) {
    const MovingAiQuery& q = scen.queries[row];
    if (q.mapWidth != blocked.width() || q.mapHeight != h)
      failRow(scen, row, 2, "width",
              "row " + std::to_string(row) + " is for a " + std::to_string(q.mapWidth) + "x" +
                  std::to_string(q.mapHeight) + " map, the map is " +
                  std::to_string(blocked.width()) + "x" + std::to_string(h));
    checkRowCell(scen, row, 4, "start", q.startX, q.startY, blocked);
    checkRowCell(scen, row, 6, "goal", q.goalX, q.goalY, blocked);
    const Cell start = fromMovingAi(q.startX, q.startY, h);
    const Cell goal = fromMovingAi(q.goalX, q.goalY, h);
    if (starts.count(start) != 0 || goals.count(goal) != 0) continue;  // an earlier robot's
    starts.insert(start);
    goals.insert(goal);
    RobotSpec robot;
    robot.name = "r" + std::to_string(robots.size());
    robot.color = defaultRobotColor(robots.size());
    robot.start = start;
    robot.goal = goal;
    robots.push_back(std::move(robot));
  }
  return robots;
}

std::string scenarioShortage(const MovingAiScenarioFile& scen, int agents, int offset,
                             std::size_t found) {
  return "has " + std::to_string(scen.queries.size()) + " rows; from row " +
         std::to_string(offset) + " on they give " + std::to_string(found) +
         " robots with distinct starts and goals, " + std::to_string(agents) + " requested";
}

std::string scenarioWorldName(const std::string& scenPath, int agents, int offset) {
  return std::filesystem::path(scenPath).stem().string() + "_n" + std::to_string(agents) + "_o" +
         std::to_string(offset);
}

WorldSpec loadMovingAiScenarioWorld(const std::string& mapPath, const std::string& scenPath,
                                    int agents, int offset) {
  // the default sim's steps for every robot (as the loader's sim check)
  const SimSpec sim;
  const double robotSteps = std::ceil(sim.maxTime / sim.dt) * agents;
  if (robotSteps > limits::kMaxRobotSteps)
    throw InputError(
        Diagnostic{{scenPath, 0, 0},
                   "agents",
                   std::to_string(agents) + " robots for the default " +
                       std::to_string(static_cast<int>(std::ceil(sim.maxTime / sim.dt))) +
                       " steps are more than the limit of " +
                       std::to_string(static_cast<long long>(limits::kMaxRobotSteps)) +
                       " robot-steps; use a world file with a shorter sim.max_time"});
  MovingAiMap map = loadMovingAiMap(mapPath);
  const MovingAiScenarioFile scen = loadMovingAiScenarioFile(scenPath);
  WorldSpec world;
  world.name = scenarioWorldName(scenPath, agents, offset);
  world.sourcePath = scenPath;
  world.mapPath = mapPath;
  world.elevation = Grid<double>(map.blocked.width(), map.blocked.height(), 0.0);
  world.blocked = std::move(map.blocked);
  world.robots = selectScenarioRobots(scen, world.blocked, agents, offset);
  if (world.robots.size() < static_cast<std::size_t>(agents))
    throw InputError(Diagnostic{
        {scenPath, 0, 0}, "agents", scenarioShortage(scen, agents, offset, world.robots.size())});
  return world;
}

}  // namespace fleet
