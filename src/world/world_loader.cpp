#include "fleet/world/world_loader.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "fleet/core/diagnostic.hpp"
#include "fleet/world/movingai.hpp"
#include "fleet/world/movingai_scenario.hpp"
#include "world/yaml_reader.hpp"

namespace fleet {
namespace {

constexpr int kMaxGridSide = 8192;  // same limit as the MovingAI importer
// cells of the grid (blocked + elevation: 9 bytes a cell) and cells listed by obstacles,
// hidden obstacles and drops together (8 bytes each): a few lines of YAML must not make the
// loader allocate gigabytes
constexpr std::int64_t kMaxGridCells = 2048 * 2048;
constexpr std::int64_t kMaxListedCells = 2048 * 2048;
constexpr double kMaxWeight = 1e6;          // cost weights, priorities
constexpr double kMaxSpeed = 1e6;           // cells per second
constexpr double kMaxRobotSize = 100.0;     // cells
constexpr std::size_t kMaxRobots = 1000;    // every agent coordinates the whole team
constexpr double kMaxCellSize = 1000.0;     // metres
constexpr double kMaxElevation = 1e5;       // metres, either sign
constexpr double kMaxTime = 1e7;            // seconds of simulated time
constexpr double kMaxDt = 10.0;             // seconds per step
constexpr double kMaxSteps = 1e8;           // max_time / dt
constexpr int kMaxImageSide = 16384;        // pixels
constexpr double kMaxFps = 1000.0;          // frames per simulated second
constexpr double kMaxSafetyMargin = 100.0;  // cells
constexpr std::size_t kMaxNameLength = 64;
constexpr double kMaxSensorRate = 1000.0;  // sensing passes per simulated second
constexpr int kMaxCount = 1000000000;      // contacts and replans in expectations
constexpr int kMaxExactRobots = 8;         // dimensions of an exact coordination diagram
constexpr int kMaxOrders = 1000;           // priority orders / proposers per group

const Rgb kHiddenColor = *parseColor("purple");
const Rgb kObstacleColor = *parseColor("gray");

std::string cellText(Cell c) {
  std::string text = "(";
  text += std::to_string(c.x);
  text += ',';
  text += std::to_string(c.y);
  text += ')';
  return text;
}

std::string gridText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height) + " grid";
}

// fails unless the cell lies inside the world's grid
void checkInside(const Grid<std::uint8_t>& grid, const FieldNode& at, Cell c,
                 std::string_view what = "cell") {
  if (!grid.contains(c))
    at.fail(std::string(what) + " " + cellText(c) + " is outside the " +
            gridText(grid.width(), grid.height()));
}

// reads {rect: [x0, y0, x1, y1]} or {cells: [[x, y], ...]}, plus an optional colour
// `listed` counts the cells of all obstacles read so far (at most kMaxListedCells)
ObstacleSpec readObstacle(const FieldNode& node, const Grid<std::uint8_t>& grid, Rgb defaultColor,
                          std::int64_t& listed) {
  const MapReader m(node, {"rect", "cells", "color"});
  const std::optional<FieldNode> rect = m.find("rect");
  const std::optional<FieldNode> cells = m.find("cells");
  if (rect && cells) cells->failAs(node.path(), "give either \"rect\" or \"cells\", not both");
  if (!rect && !cells) node.fail("missing required key \"rect\" or \"cells\"");

  ObstacleSpec obstacle;
  obstacle.color = m.color("color", defaultColor);
  if (rect) {
    const std::vector<int> r =
        rect->asIntegers({"x0", "y0", "x1", "y1"}, "a rect [x0, y0, x1, y1] of 4 integers");
    const Cell lo{r[0], r[1]};
    const Cell hi{r[2], r[3]};
    checkInside(grid, *rect, lo, "corner");
    checkInside(grid, *rect, hi, "corner");
    if (lo.x > hi.x || lo.y > hi.y)
      rect->fail(lo.x > hi.x ? "x0 = " + std::to_string(lo.x) +
                                   " is greater than x1 = " + std::to_string(hi.x) +
                                   "; a rect is [x0, y0, x1, y1] with x0 <= x1"
                             : "y0 = " + std::to_string(lo.y) +
                                   " is greater than y1 = " + std::to_string(hi.y) +
                                   "; a rect is [x0, y0, x1, y1] with y0 <= y1");
    const std::int64_t area =
        (static_cast<std::int64_t>(hi.x) - lo.x + 1) * (static_cast<std::int64_t>(hi.y) - lo.y + 1);
    if (listed + area > kMaxListedCells)
      rect->fail("covers " + std::to_string(area) + " cells; obstacles, hidden_obstacles and " +
                 "events may cover at most " + std::to_string(kMaxListedCells) +
                 " listed cells in all");
    listed += area;
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x) obstacle.cells.push_back({x, y});
  } else {
    const std::size_t n = cells->expectSequence("a list of cells [[x, y], ...]");
    if (n == 0) cells->fail("expected at least one cell [x, y]");
    if (listed + static_cast<std::int64_t>(n) > kMaxListedCells)
      cells->fail("lists " + std::to_string(n) + " cells; obstacles, hidden_obstacles and " +
                  "events may cover at most " + std::to_string(kMaxListedCells) +
                  " listed cells in all");
    listed += static_cast<std::int64_t>(n);
    for (std::size_t i = 0; i < n; ++i) {
      const FieldNode item = cells->item(i);
      const Cell c = item.asCell();
      checkInside(grid, item, c);
      obstacle.cells.push_back(c);
    }
  }
  return obstacle;
}

std::vector<ObstacleSpec> readObstacleList(const std::optional<FieldNode>& node,
                                           const Grid<std::uint8_t>& grid, Rgb defaultColor,
                                           std::int64_t& listed) {
  std::vector<ObstacleSpec> out;
  if (!node) return out;
  const std::size_t n = node->expectSequence("a list of obstacles");
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(readObstacle(node->item(i), grid, defaultColor, listed));
  return out;
}

std::vector<DropEvent> readEvents(const std::optional<FieldNode>& node,
                                  const Grid<std::uint8_t>& grid, std::int64_t& listed) {
  std::vector<DropEvent> events;
  if (!node) return events;
  const std::size_t n = node->expectSequence("a list of events");
  for (std::size_t i = 0; i < n; ++i) {
    const MapReader e(node->item(i), {"at", "drop"});
    DropEvent event;
    event.at = e.required("at").asNumber(NumberRange::nonNegative(kMaxTime));
    event.obstacle = readObstacle(e.required("drop"), grid, kHiddenColor, listed);
    events.push_back(std::move(event));
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const DropEvent& a, const DropEvent& b) { return a.at < b.at; });
  return events;
}

std::string resolveMapPath(const std::string& worldPath, const std::string& mapPath) {
  std::filesystem::path p(mapPath);
  if (p.is_relative()) p = std::filesystem::path(worldPath).parent_path() / p;
  return p.lexically_normal().string();
}

// map: and grid: together fix the grid size, the map cells of the prior map and the cell size
void readGridAndMap(const MapReader& top, const std::string& worldPath, WorldSpec& spec) {
  std::optional<MovingAiMap> map;
  std::optional<FieldNode> mapFile;
  if (const std::optional<FieldNode> node = top.find("map")) {
    const MapReader m(*node, {"movingai"});
    const FieldNode file = m.required("movingai");
    mapFile = file;
    const std::string given = file.asString();
    if (given.empty()) file.fail("expected the path of a MovingAI .map file, found \"\"");
    spec.mapPath = resolveMapPath(worldPath, given);
    std::error_code ec;
    if (std::filesystem::is_directory(spec.mapPath, ec) || !std::ifstream(spec.mapPath))
      file.fail("cannot open map file \"" + spec.mapPath + "\"");
    map = loadMovingAiMap(spec.mapPath);
  }

  const std::optional<FieldNode> gridNode = top.find("grid");
  if (!gridNode && !map)
    top.self().fail("missing required key \"grid\" (give grid.width and grid.height, or a map)");
  int width = map ? map->blocked.width() : 0;
  int height = map ? map->blocked.height() : 0;
  if (gridNode) {
    const MapReader g(*gridNode, {"width", "height", "cell_size"});
    spec.cellSize = g.number("cell_size", 1.0, NumberRange::positive(kMaxCellSize));
    for (const auto& [key, side] : {std::pair<const char*, int*>{"width", &width},
                                    std::pair<const char*, int*>{"height", &height}}) {
      if (!map) {
        *side = g.required(key).asInt(1, kMaxGridSide);
      } else if (const std::optional<FieldNode> given = g.find(key)) {
        const int value = given->asInt(1, kMaxGridSide);
        if (value != *side)
          given->fail(std::to_string(value) + " disagrees with the " + key + " " +
                      std::to_string(*side) + " of the map \"" + spec.mapPath + "\"");
      }
    }
  }
  if (static_cast<std::int64_t>(width) * height > kMaxGridCells) {
    const std::string message = std::to_string(width) + "x" + std::to_string(height) + " is " +
                                std::to_string(static_cast<std::int64_t>(width) * height) +
                                " cells; at most " + std::to_string(kMaxGridCells) +
                                " are allowed (2048x2048)";
    if (map) mapFile->fail("the map \"" + spec.mapPath + "\" is " + message);
    gridNode->fail(message);
  }
  spec.blocked = map ? std::move(map->blocked) : Grid<std::uint8_t>(width, height, 0);
  spec.elevation = Grid<double>(width, height, 0.0);
}

void readElevationRows(const FieldNode& e, WorldSpec& spec) {
  const std::size_t rows = e.expectSequence("a list of rows of elevations (y = 0 first)");
  if (rows != static_cast<std::size_t>(spec.height()))
    e.fail("has " + std::to_string(rows) + " rows, expected " + std::to_string(spec.height()) +
           " (one per grid row, y = 0 first)");
  for (int y = 0; y < spec.height(); ++y) {
    const FieldNode row = e.item(static_cast<std::size_t>(y));
    const std::size_t n = row.expectSequence("a row of elevations");
    if (n != static_cast<std::size_t>(spec.width()))
      row.fail("row has " + std::to_string(n) + " values, expected " +
               std::to_string(spec.width()));
    for (int x = 0; x < spec.width(); ++x)
      spec.elevation.at(x, y) =
          row.item(static_cast<std::size_t>(x)).asNumber({-kMaxElevation, kMaxElevation, false});
  }
}

// the decoded image at the png node's path, with every failure reported at that node
GrayImage readHeightmapImage(const FieldNode& png, const std::string& path,
                             const WorldLoadOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec) || !std::ifstream(path))
    png.fail("cannot open heightmap file \"" + path + "\"");
  if (!options.readHeightmap)
    png.fail("this program was built without a heightmap reader; use `fleet` to load \"" + path +
             "\"");
  GrayImage image;
  try {
    image = options.readHeightmap(path);
  } catch (const std::exception& e) {
    png.fail(std::string("cannot read heightmap: ") + e.what());
  }
  if (image.bitDepth != 8 && image.bitDepth != 16)
    png.fail("heightmap \"" + path + "\" has " + std::to_string(image.bitDepth) +
             "-bit samples; expected 8- or 16-bit grayscale");
  if (image.samples.size() != static_cast<std::size_t>(image.width) * image.height)
    png.fail("heightmap \"" + path + "\" decoded to the wrong number of samples");
  return image;
}

// heightmap: {png, scale, offset}: elevation = offset + scale * sample; PNG row 0 is the top
void readHeightmap(const FieldNode& node, const std::string& worldPath,
                   const WorldLoadOptions& options, WorldSpec& spec) {
  const MapReader h(node, {"png", "scale", "offset"});
  const FieldNode png = h.required("png");
  const std::string given = png.asString();
  if (given.empty()) png.fail("expected the path of a grayscale PNG file, found \"\"");
  const double scale = h.required("scale").asNumber(NumberRange::positive(kMaxElevation));
  const double offset = h.number("offset", 0.0, {-kMaxElevation, kMaxElevation, false});
  spec.heightmapPath = resolveMapPath(worldPath, given);
  const GrayImage image = readHeightmapImage(png, spec.heightmapPath, options);
  if (image.width != spec.width() || image.height != spec.height())
    png.fail("heightmap \"" + spec.heightmapPath + "\" is " + std::to_string(image.width) + "x" +
             std::to_string(image.height) + " pixels; expected the grid's " +
             std::to_string(spec.width()) + "x" + std::to_string(spec.height()));
  for (int row = 0; row < image.height; ++row)
    for (int x = 0; x < image.width; ++x) {
      const std::uint16_t sample = image.samples[static_cast<std::size_t>(row) * image.width + x];
      const double metres = offset + scale * sample;
      if (metres < -kMaxElevation || metres > kMaxElevation)
        node.fail("offset + scale * sample is " + formatNumber(metres) + " m at pixel (" +
                  std::to_string(x) + "," + std::to_string(row) + "); elevations must be in [" +
                  formatNumber(-kMaxElevation) + ", " + formatNumber(kMaxElevation) + "]");
      spec.elevation.at(x, spec.height() - 1 - row) = metres;
    }
}

// terrain: exactly one of elevation (inline rows) and heightmap (a PNG), plus max_slope
void readTerrain(const FieldNode& node, const std::string& worldPath,
                 const WorldLoadOptions& options, WorldSpec& spec) {
  const MapReader t(node, {"elevation", "heightmap", "max_slope"});
  const std::optional<FieldNode> elevation = t.find("elevation");
  const std::optional<FieldNode> heightmap = t.find("heightmap");
  if (elevation && heightmap)
    heightmap->failAs(node.path(), "give either \"elevation\" or \"heightmap\", not both");
  if (!elevation && !heightmap) node.fail("missing required key \"elevation\" or \"heightmap\"");
  if (elevation) readElevationRows(*elevation, spec);
  if (heightmap) readHeightmap(*heightmap, worldPath, options, spec);
  spec.weights.maxSlope =
      t.number("max_slope", spec.weights.maxSlope, NumberRange::positive(kMaxWeight));
}

std::string readRobotName(const FieldNode& node) {
  const std::string name = node.asString();
  if (name.empty()) node.fail("must not be empty");
  if (name.size() > kMaxNameLength)
    node.fail("is longer than " + std::to_string(kMaxNameLength) + " characters");
  for (char c : name)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      node.fail("must not contain control characters");
  return name;
}

// locations of each robot's start and goal, kept for the cross-checks that need them
struct RobotFields {
  FieldNode start;
  FieldNode goal;
};

std::vector<RobotFields> readRobots(const FieldNode& node, WorldSpec& spec) {
  const std::size_t n = node.expectSequence("a list of robots");
  if (n == 0) node.fail("expected at least one robot");
  if (n > kMaxRobots) {
    node.fail("at most " + std::to_string(kMaxRobots) + " robots, found " + std::to_string(n));
  }
  std::vector<RobotFields> fields;
  for (std::size_t i = 0; i < n; ++i) {
    const MapReader r(node.item(i), {"name", "color", "start", "goal", "speed", "size", "priority",
                                     "sensor_range", "line_of_sight"});
    RobotSpec robot;
    const FieldNode nameNode = r.required("name");
    robot.name = readRobotName(nameNode);
    for (std::size_t j = 0; j < spec.robots.size(); ++j)
      if (spec.robots[j].name == robot.name)
        nameNode.fail("duplicate robot name \"" + robot.name + "\" (also robots[" +
                      std::to_string(j) + "])");
    robot.color = r.color("color", defaultRobotColor(i));
    RobotFields f{r.required("start"), r.required("goal")};
    robot.start = f.start.asCell();
    checkInside(spec.blocked, f.start, robot.start);
    robot.goal = f.goal.asCell();
    checkInside(spec.blocked, f.goal, robot.goal);
    robot.speed = r.number("speed", robot.speed, NumberRange::positive(kMaxSpeed));
    robot.size = r.number("size", robot.size, NumberRange::positive(kMaxRobotSize));
    robot.priority = r.number("priority", robot.priority, NumberRange::nonNegative(kMaxWeight));
    robot.sensorRange =
        r.number("sensor_range", robot.sensorRange, NumberRange::nonNegative(2.0 * kMaxGridSide));
    robot.lineOfSight = r.boolean("line_of_sight", robot.lineOfSight);
    spec.robots.push_back(std::move(robot));
    fields.push_back(std::move(f));
  }
  return fields;
}

// the index of the first obstacle covering `c`, if any
std::optional<std::size_t> obstacleAt(const std::vector<ObstacleSpec>& obstacles, Cell c) {
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (std::find(obstacles[i].cells.begin(), obstacles[i].cells.end(), c) !=
        obstacles[i].cells.end())
      return i;
  return std::nullopt;
}

void checkPriorMap(const WorldSpec& spec, const FieldNode& at, Cell cell, const char* what) {
  if (!spec.blocked[cell]) return;
  const std::string prefix = std::string(what) + " cell " + cellText(cell);
  if (const std::optional<std::size_t> k = obstacleAt(spec.obstacles, cell))
    at.fail(prefix + " is inside obstacles[" + std::to_string(*k) + "]");
  at.fail(prefix + " is blocked in the map \"" + spec.mapPath + "\"");
}

// a robot must not start or end inside the prior map, nor start inside a hidden obstacle;
// a goal inside a hidden obstacle is allowed (the robot finds it unreachable on the way)
void checkRobotCells(const WorldSpec& spec, const std::vector<RobotFields>& fields) {
  Grid<std::uint8_t> hidden(spec.width(), spec.height(), 0);
  for (const ObstacleSpec& o : spec.hiddenObstacles)
    for (Cell c : o.cells) hidden[c] = 1;

  std::map<Cell, std::size_t> starts;
  std::map<Cell, std::size_t> goals;
  for (std::size_t i = 0; i < spec.robots.size(); ++i) {
    const RobotSpec& robot = spec.robots[i];
    checkPriorMap(spec, fields[i].start, robot.start, "start");
    checkPriorMap(spec, fields[i].goal, robot.goal, "goal");
    if (hidden[robot.start]) {
      const std::size_t k = *obstacleAt(spec.hiddenObstacles, robot.start);
      fields[i].start.fail("start cell " + cellText(robot.start) + " is inside hidden_obstacles[" +
                           std::to_string(k) + "]; a robot cannot start inside an obstacle");
    }
    const auto [s, newStart] = starts.emplace(robot.start, i);
    if (!newStart)
      fields[i].start.fail("robots \"" + spec.robots[s->second].name + "\" and \"" + robot.name +
                           "\" both start at " + cellText(robot.start));
    const auto [g, newGoal] = goals.emplace(robot.goal, i);
    if (!newGoal)
      fields[i].goal.fail("robots \"" + spec.robots[g->second].name + "\" and \"" + robot.name +
                          "\" share the goal " + cellText(robot.goal));
  }
}

// scenario: {movingai, agents, offset}: the robots are rows of a MovingAI .scen on the map
void readScenario(const FieldNode& node, const MapReader& top, const std::string& worldPath,
                  WorldSpec& spec) {
  const MapReader s(node, {"movingai", "agents", "offset"});
  if (top.has("robots")) node.fail("give either \"robots\" or \"scenario\", not both");
  if (spec.mapPath.empty()) node.fail("needs a MovingAI map: give map: {movingai: FILE.map} too");
  const FieldNode file = s.required("movingai");
  const std::string given = file.asString();
  if (given.empty()) file.fail("expected the path of a MovingAI .scen file, found \"\"");
  const std::string path = resolveMapPath(worldPath, given);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec) || !std::ifstream(path))
    file.fail("cannot open scenario file \"" + path + "\"");
  const FieldNode agentsNode = s.required("agents");
  const int agents = agentsNode.asInt(1, static_cast<int>(kMaxRobots));
  const int offset = s.integer("offset", 0, 0, kMaxCount);
  const MovingAiScenarioFile scen = loadMovingAiScenarioFile(path);
  spec.robots = selectScenarioRobots(scen, spec.blocked, agents, offset);
  if (spec.robots.size() < static_cast<std::size_t>(agents))
    agentsNode.fail("\"" + path + "\" " +
                    scenarioShortage(scen, agents, offset, spec.robots.size()));
  for (const RobotSpec& robot : spec.robots)
    if (const std::optional<std::size_t> k = obstacleAt(spec.hiddenObstacles, robot.start))
      node.fail("start cell " + cellText(robot.start) + " of " + robot.name +
                " is inside hidden_obstacles[" + std::to_string(*k) +
                "]; a robot cannot start inside an obstacle");
}

void readWeights(const FieldNode& node, GridWeights& w) {
  const MapReader m(node, {"distance", "slope", "obstacle", "obstacle_radius", "turn"});
  const NumberRange weight = NumberRange::nonNegative(kMaxWeight);
  w.distance = m.number("distance", w.distance, weight);
  w.slope = m.number("slope", w.slope, weight);
  w.obstacle = m.number("obstacle", w.obstacle, weight);
  w.obstacleRadius =
      m.number("obstacle_radius", w.obstacleRadius, NumberRange::nonNegative(kMaxGridSide));
  w.turn = m.number("turn", w.turn, weight);
}

void readCoordination(const FieldNode& node, CoordinationSpec& c) {
  const MapReader m(node, {"obstacle", "distance", "idle", "giveway", "safety_margin",
                           "max_exact_robots", "max_expansions", "strategy", "wait_bound",
                           "detour_penalty", "max_detour_rounds", "max_orders", "proposers"});
  const NumberRange weight = NumberRange::nonNegative(kMaxWeight);
  c.obstacle = m.number("obstacle", c.obstacle, weight);
  c.distance = m.number("distance", c.distance, weight);
  c.idle = m.number("idle", c.idle, weight);
  c.giveway = m.number("giveway", c.giveway, weight);
  c.safetyMargin =
      m.number("safety_margin", c.safetyMargin, NumberRange::nonNegative(kMaxSafetyMargin));
  c.maxExactRobots = m.integer("max_exact_robots", c.maxExactRobots, 1, kMaxExactRobots);
  c.maxExpansions = m.integer("max_expansions", c.maxExpansions, 1, kMaxCount);
  if (const std::optional<FieldNode> s = m.find("strategy")) {
    const std::string name = s->asString();
    if (name == "combined") {
      c.strategy = CoordinationSpec::Strategy::Combined;
    } else if (name == "velocity") {
      c.strategy = CoordinationSpec::Strategy::VelocityOnly;
    } else if (name == "detour") {
      c.strategy = CoordinationSpec::Strategy::DetourOnly;
    } else {
      s->fail("expected one of combined, velocity, detour, got '" + name + "'");
    }
  }
  c.waitBound = m.number("wait_bound", c.waitBound, NumberRange::nonNegative(kMaxWeight));
  // the pairwise detours these tuned were replaced by space-time planning
  for (const char* retired : {"detour_penalty", "max_detour_rounds"})
    if (const std::optional<FieldNode> f = m.find(retired))
      f->fail("no longer used: detours are planned in space-time (see max_orders, proposers)");
  c.maxOrders = m.integer("max_orders", c.maxOrders, 1, kMaxOrders);
  c.proposers = m.integer("proposers", c.proposers, 1, kMaxOrders);
}

void readSim(const FieldNode& node, SimSpec& sim) {
  const MapReader m(node, {"dt", "max_time", "sensor_rate"});
  sim.dt = m.number("dt", sim.dt, NumberRange::positive(kMaxDt));
  sim.maxTime = m.number("max_time", sim.maxTime, NumberRange::positive(kMaxTime));
  sim.sensorRate = m.number("sensor_rate", sim.sensorRate, NumberRange::positive(kMaxSensorRate));
  const FieldNode at = m.find("dt").value_or(node);
  if (sim.dt > sim.maxTime)
    at.failAs(childPath(node.path(), "dt"),
              "must not exceed sim.max_time (" + formatNumber(sim.maxTime) + ")");
  if (sim.maxTime / sim.dt > kMaxSteps)
    at.failAs(childPath(node.path(), "dt"),
              "sim.max_time / sim.dt is " + formatNumber(std::ceil(sim.maxTime / sim.dt)) +
                  " steps, more than the limit of " + formatNumber(kMaxSteps));
}

void readRender(const FieldNode& node, RenderSpec& render) {
  const MapReader m(node, {"width", "height", "fps", "view", "old_path_color", "paths", "labels"});
  render.width = m.integer("width", render.width, 1, kMaxImageSide);
  render.height = m.integer("height", render.height, 1, kMaxImageSide);
  render.fps = m.number("fps", render.fps, NumberRange::positive(kMaxFps));
  if (const std::optional<FieldNode> view = m.find("view")) {
    render.view = view->asString();
    static constexpr std::string_view kViews[] = {"perspective", "top"};
    if (std::find(std::begin(kViews), std::end(kViews), render.view) == std::end(kViews)) {
      std::string message = "unknown view \"" + render.view + "\"";
      if (const std::optional<std::string> near = nearestWord(render.view, kViews))
        message += " (did you mean \"" + *near + "\"?)";
      view->fail(message + "; expected \"perspective\" or \"top\"");
    }
  }
  if (m.find("old_path_color")) render.oldPathColor = m.color("old_path_color", Rgb{});
  if (const std::optional<FieldNode> paths = m.find("paths")) {
    render.paths = paths->asString();
    static constexpr std::string_view kPaths[] = {"first_and_current", "all", "current"};
    if (std::find(std::begin(kPaths), std::end(kPaths), render.paths) == std::end(kPaths)) {
      std::string message = "unknown paths \"" + render.paths + "\"";
      if (const std::optional<std::string> near = nearestWord(render.paths, kPaths))
        message += " (did you mean \"" + *near + "\"?)";
      paths->fail(message + "; expected \"first_and_current\", \"all\" or \"current\"");
    }
  }
  if (const std::optional<FieldNode> labels = m.find("labels")) {
    const YAML::Node& n = labels->node();
    static constexpr std::string_view kBools[] = {"true",  "True",  "TRUE",
                                                  "false", "False", "FALSE"};
    if (n.IsScalar() && n.Scalar() == "auto") {
      render.labels = "auto";
    } else if (n.IsScalar() &&
               std::find(std::begin(kBools), std::end(kBools), n.Scalar()) != std::end(kBools)) {
      render.labels = labels->asBool() ? "true" : "false";  // a quoted "true" fails here
    } else {
      labels->fail("expected auto, true or false, found " + labels->describe());
    }
  }
}

// a string at `key` that must be one of `allowed` (`what` names it in the message)
template <std::size_t N>
std::optional<std::string> readChoice(const MapReader& m, std::string_view key,
                                      const std::string_view (&allowed)[N], std::string_view what) {
  const std::optional<FieldNode> node = m.find(key);
  if (!node) return std::nullopt;
  std::string value = node->asString();
  if (std::find(std::begin(allowed), std::end(allowed), value) != std::end(allowed)) return value;
  std::string message = "unknown " + std::string(what) + " \"" + value + "\"";
  if (const std::optional<std::string> near = nearestWord(value, allowed))
    message += " (did you mean \"" + *near + "\"?)";
  message += "; expected one of";
  for (std::size_t i = 0; i < N; ++i)
    message += std::string(i == 0 ? " " : ", ") + "\"" + std::string(allowed[i]) + "\"";
  node->fail(message);
}

template <class T>
std::optional<T> readOptional(const MapReader& m, std::string_view key,
                              T (*read)(const FieldNode&)) {
  const std::optional<FieldNode> node = m.find(key);
  return node ? std::optional<T>(read(*node)) : std::nullopt;
}

double readSeconds(const FieldNode& n) {
  return n.asNumber(NumberRange::nonNegative(kMaxTime));
}
int readCount(const FieldNode& n) {
  return n.asInt(0, kMaxCount);
}
bool readBool(const FieldNode& n) {
  return n.asBool();
}

RobotExpectSpec readRobotExpect(const FieldNode& node, std::string name) {
  const MapReader m(
      node, {"reaches_goal", "max_arrival_time", "max_idle_time", "min_replans", "max_replans"});
  RobotExpectSpec r;
  r.name = std::move(name);
  r.reachesGoal = readOptional(m, "reaches_goal", readBool);
  r.maxArrivalTime = readOptional(m, "max_arrival_time", readSeconds);
  r.maxIdleTime = readOptional(m, "max_idle_time", readSeconds);
  r.minReplans = readOptional(m, "min_replans", readCount);
  r.maxReplans = readOptional(m, "max_replans", readCount);
  if (r.minReplans && r.maxReplans && *r.minReplans > *r.maxReplans)
    m.find("min_replans")
        ->fail(std::to_string(*r.minReplans) + " is greater than max_replans (" +
               std::to_string(*r.maxReplans) + ")");
  return r;
}

// expect: the world's regression expectations, checked against the run by `fleet run --check`
ExpectSpec readExpect(const FieldNode& node, const std::vector<RobotSpec>& robots) {
  const MapReader m(node, {"status", "all_arrive", "max_makespan", "robot_robot_contacts",
                           "robot_obstacle_contacts", "robots"});
  static constexpr std::string_view kStatuses[] = {"ok", "timeout", "unreachable", "deadlock"};
  ExpectSpec e;
  e.present = true;
  e.status = readChoice(m, "status", kStatuses, "status");
  e.allArrive = readOptional(m, "all_arrive", readBool);
  e.maxMakespan = readOptional(m, "max_makespan", readSeconds);
  e.maxRobotRobotContacts = readOptional(m, "robot_robot_contacts", readCount);
  e.maxRobotObstacleContacts = readOptional(m, "robot_obstacle_contacts", readCount);
  if (const std::optional<FieldNode> n = m.find("robots")) {
    const MapReader byName(*n);
    std::vector<std::string> names;
    for (const RobotSpec& r : robots) names.push_back(r.name);
    for (const std::string& name : byName.keys()) {
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        std::string message = "no robot named \"" + name + "\"";
        if (const std::optional<std::string> near = nearestWord(name, names))
          message += " (did you mean \"" + *near + "\"?)";
        byName.keyField(name).fail(message);
      }
      e.robots.push_back(readRobotExpect(*byName.find(name), name));
    }
  }
  return e;
}

WorldSpec readWorld(const YAML::Node& root, const std::string& path,
                    const WorldLoadOptions& options) {
  const FieldNode top(root, path, "", root.Mark());
  if (!root.IsMap())
    top.fail("expected a map of world settings at the top level, found " + top.describe());
  const MapReader m(
      top, {"name", "grid", "map", "obstacles", "hidden_obstacles", "events", "terrain", "robots",
            "scenario", "weights", "coordination", "sim", "render", "expect"});
  WorldSpec spec;
  spec.sourcePath = path;
  spec.name = std::filesystem::path(path).stem().string();
  if (const std::optional<FieldNode> name = m.find("name")) {
    spec.name = name->asString();
    if (spec.name.empty()) name->fail("must not be empty");
  }
  readGridAndMap(m, path, spec);
  if (const std::optional<FieldNode> terrain = m.find("terrain"))
    readTerrain(*terrain, path, options, spec);

  std::int64_t listed = 0;  // obstacle cells listed so far
  spec.obstacles = readObstacleList(m.find("obstacles"), spec.blocked, kObstacleColor, listed);
  for (const ObstacleSpec& o : spec.obstacles)
    for (Cell c : o.cells) spec.blocked[c] = 1;
  spec.hiddenObstacles =
      readObstacleList(m.find("hidden_obstacles"), spec.blocked, kHiddenColor, listed);
  spec.events = readEvents(m.find("events"), spec.blocked, listed);

  if (const std::optional<FieldNode> scenario = m.find("scenario")) {
    readScenario(*scenario, m, path, spec);
  } else {
    checkRobotCells(spec, readRobots(m.required("robots"), spec));
  }

  if (const std::optional<FieldNode> n = m.find("weights")) readWeights(*n, spec.weights);
  if (const std::optional<FieldNode> n = m.find("coordination"))
    readCoordination(*n, spec.coordination);
  if (const std::optional<FieldNode> n = m.find("sim")) readSim(*n, spec.sim);
  if (const std::optional<FieldNode> n = m.find("render")) readRender(*n, spec.render);
  if (const std::optional<FieldNode> n = m.find("expect"))
    spec.expect = readExpect(*n, spec.robots);
  return spec;
}

}  // namespace

WorldSpec parseWorld(const std::string& yamlText, const std::string& path,
                     const WorldLoadOptions& options) {
  const YAML::Node root = loadSingleDocument(yamlText, path);
  try {
    return readWorld(root, path, options);
  } catch (const YAML::Exception& e) {
    // the readers only use non-throwing yaml-cpp calls; this is a safety net
    failAt(path, e.mark, e.msg);
  }
}

WorldSpec loadWorld(const std::string& path, const WorldLoadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(path, ec))
    failAt(path, YAML::Mark::null_mark(), "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseWorld(text.str(), path, options);
}

}  // namespace fleet
