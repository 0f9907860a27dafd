#include "fleet/world/world_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

#include "fleet/core/diagnostic.hpp"
#include "fleet/world/footprint.hpp"
#include "fleet/world/input_file.hpp"
#include "fleet/world/limits.hpp"
#include "fleet/world/movingai.hpp"
#include "fleet/world/movingai_scenario.hpp"
#include "fleet/world/physics_substeps.hpp"
#include "fleet/world/random_scenario.hpp"
#include "fleet/world/text_rules.hpp"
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
constexpr int kMaxImageSide = 8192;         // pixels (limits::kMaxFrameSide, as --size)
constexpr double kMaxFps = 1000.0;          // frames per simulated second
constexpr double kMaxSafetyMargin = 100.0;  // cells
constexpr std::size_t kMaxNameLength = 64;
constexpr double kMaxSensorRate = 1000.0;  // sensing passes per simulated second
constexpr int kMaxCount = 1000000000;      // contacts and replans in expectations
constexpr int kMaxExactRobots = 8;         // dimensions of an exact coordination diagram
constexpr int kMaxOrders = 1000;           // priority orders / proposers per group
// the limits shared with the command line and the docs (include/fleet/world/limits.hpp)
static_assert(kMaxSpeed == limits::kMaxSpeed && kMaxRobotSize == limits::kMaxRobotSize &&
              kMaxImageSide == limits::kMaxFrameSide && kMaxNameLength == limits::kMaxNameLength);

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

// fails at `at` unless `path` is a regular file the loader may read (see input_file.hpp)
void checkInputFile(const FieldNode& at, const std::string& what, const std::string& path) {
  const std::optional<std::string> problem = inputFileProblem(path);
  if (!problem) return;
  if (*problem == "cannot open file") at.fail("cannot open " + what + " file \"" + path + "\"");
  at.fail(what + " file \"" + path + "\" " + *problem);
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
    checkInputFile(file, "map", spec.mapPath);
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
  checkInputFile(png, "heightmap", path);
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
  if (const std::optional<std::string> problem = nameProblem(name)) node.fail(*problem);
  return name;
}

// locations of each robot's start and goal, kept for the cross-checks that need them
struct RobotFields {
  FieldNode start;
  FieldNode goal;
  std::optional<FieldNode> speed;  // absent: the default
  std::optional<FieldNode> size;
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
    RobotFields f{r.required("start"), r.required("goal"), std::nullopt, std::nullopt};
    robot.start = f.start.asCell();
    checkInside(spec.blocked, f.start, robot.start);
    robot.goal = f.goal.asCell();
    checkInside(spec.blocked, f.goal, robot.goal);
    robot.speed = r.number("speed", robot.speed, NumberRange::positive(kMaxSpeed));
    if (robot.speed < limits::kMinSpeed)
      r.find("speed")->fail(r.find("speed")->node().Scalar() + " cells/s is below the minimum of " +
                            formatNumber(limits::kMinSpeed) + " cells/s");
    robot.size = r.number("size", robot.size, NumberRange::positive(kMaxRobotSize));
    if (robot.size < limits::kMinRobotSize)
      r.find("size")->fail(r.find("size")->node().Scalar() + " cells is below the minimum of " +
                           formatNumber(limits::kMinRobotSize) +
                           " cells (the physics cannot resolve a smaller body)");
    f.speed = r.find("speed");
    f.size = r.find("size");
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

// no two robots may start with footprints (grown by the safety margin) that overlap, nor end
// so: the collision check would see them collide at once, or forever once both have arrived.
// Robots of the default size on distinct cells pass; footprints that only touch are allowed,
// as in the collision check.
void checkFootprintSpacing(const WorldSpec& spec, const std::vector<RobotFields>& fields) {
  const double margin = spec.coordination.safetyMargin;
  for (std::size_t j = 1; j < spec.robots.size(); ++j)
    for (std::size_t i = 0; i < j; ++i) {
      const RobotSpec& a = spec.robots[i];
      const RobotSpec& b = spec.robots[j];
      const double need = 0.5 * (a.size + b.size) + margin;
      for (const auto& [ca, cb, at, what] :
           {std::tuple{a.start, b.start, &fields[j].start, "start"},
            std::tuple{a.goal, b.goal, &fields[j].goal, "goal"}}) {
        const int apart = std::max(std::abs(ca.x - cb.x), std::abs(ca.y - cb.y));
        if (static_cast<double>(apart) >= need) continue;  // as the collision check: overlap
        at->fail("robots \"" + a.name + "\" and \"" + b.name + "\" " + what + " too close: " +
                 cellText(ca) + " and " + cellText(cb) + " are " + std::to_string(apart) +
                 " cells apart, and their footprints (sizes " + formatNumber(a.size) + " and " +
                 formatNumber(b.size) + ") with the safety margin of " + formatNumber(margin) +
                 " need at least " + formatNumber(need) + " cells between centres along x or y");
      }
    }
}

// a robot wider than a cell must fit the prior map at its start and goal (its footprint may
// not overlap a blocked cell or leave the grid), and some route between them must be wide
// enough for it (the prior map inflated by its footprint connects them) when a point robot
// could make the trip
void checkFootprints(const WorldSpec& spec, const std::vector<RobotFields>& fields) {
  std::map<int, std::pair<Grid<std::uint8_t>, Grid<int>>> byReach;  // inflated map, components
  std::optional<Grid<int>> plain;
  for (std::size_t i = 0; i < spec.robots.size(); ++i) {
    const RobotSpec& robot = spec.robots[i];
    const int reach = footprintReach(robot.size);
    if (reach == 0) continue;
    auto it = byReach.find(reach);
    if (it == byReach.end()) {
      Grid<std::uint8_t> inflated = inflateBlocked(spec.blocked, reach);
      Grid<int> components = freeComponents(inflated);
      it = byReach.emplace(reach, std::pair{std::move(inflated), std::move(components)}).first;
    }
    const Grid<std::uint8_t>& inflated = it->second.first;
    const std::string side = std::to_string(2 * reach + 1);
    const std::string footprint = "the footprint of size " + formatNumber(robot.size) +
                                  " and its clearance of " + formatNumber(kFootprintClearance) +
                                  " cells reach the " + side + "x" + side +
                                  " cells around its centre";
    for (const auto& [cell, at, what] : {std::tuple{robot.start, &fields[i].start, "start"},
                                         std::tuple{robot.goal, &fields[i].goal, "goal"}}) {
      if (!inflated[cell]) continue;
      std::string where = "it leaves the " + gridText(spec.width(), spec.height());
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
          const Cell c{cell.x + dx, cell.y + dy};
          if (spec.blocked.contains(c) && spec.blocked[c] && where.rfind("it leaves", 0) == 0)
            where = "it overlaps the blocked cell " + cellText(c);
        }
      at->fail(std::string(what) + " cell " + cellText(cell) + ": " + footprint + " and " + where);
    }
    if (!plain) plain = freeComponents(spec.blocked);
    const Grid<int>& wide = it->second.second;
    if ((*plain)[robot.start] == (*plain)[robot.goal] && wide[robot.start] != wide[robot.goal]) {
      const FieldNode& at = fields[i].size ? *fields[i].size : fields[i].start;
      at.fail("no route from " + cellText(robot.start) + " to " + cellText(robot.goal) +
              " is wide enough: " + footprint +
              ", and every way between them passes fewer free cells side by side");
    }
  }
}

// the coordination samples each robot's track at the team's step, the time the fastest robot
// needs for half a cell: a track of L cells has L / (speed * step) samples. A simple path
// crosses each free cell once, so L < free cells * sqrt(2); the slowest robot must be fast
// enough that this bound stays within limits::kMaxAxisSteps
void checkCoordinationAxes(const WorldSpec& spec, const std::vector<RobotFields>& fields) {
  if (spec.robots.size() < 2) return;
  double fastest = 0.0;
  for (const RobotSpec& r : spec.robots) fastest = std::max(fastest, r.speed);
  std::int64_t freeCells = 0;
  for (std::size_t k = 0; k < spec.blocked.size(); ++k) freeCells += spec.blocked[k] == 0;
  const double longest = std::sqrt(2.0) * static_cast<double>(freeCells);
  for (std::size_t i = 0; i < spec.robots.size(); ++i) {
    const double speed = spec.robots[i].speed;
    const double steps = longest * fastest / (speed * limits::kMinStepSegment);
    if (steps <= limits::kMaxAxisSteps) continue;
    const double exact = longest * fastest / (limits::kMaxAxisSteps * limits::kMinStepSegment);
    const double unit = std::pow(10.0, std::floor(std::log10(exact)) - 2);  // 3 digits, up
    const double least = std::ceil(exact / unit) * unit;
    const FieldNode& at = fields[i].speed ? *fields[i].speed : fields[i].start;
    at.failAs(
        childPath(fields[i].start.path().substr(0, fields[i].start.path().rfind('.')), "speed"),
        formatNumber(speed) + " cells/s is too slow beside the fastest robot's " +
            formatNumber(fastest) + " cells/s on this grid of " + std::to_string(freeCells) +
            " free cells: coordinating them could take " + formatNumber(std::ceil(steps)) +
            " steps, more than the limit of " + formatNumber(limits::kMaxAxisSteps) +
            "; give at least " + formatNumber(least) + " cells/s");
  }
}

// scenario: {movingai, agents, offset}: the robots are rows of a MovingAI .scen on the map
// scenario: {random: {agents, seed, min_distance}}: seeded random tasks on the map
void readRandomScenario(const FieldNode& node, WorldSpec& spec) {
  const MapReader r(node, {"agents", "seed", "min_distance"});
  RandomScenarioRequest request;
  const FieldNode agentsNode = r.required("agents");
  request.agents = agentsNode.asInt(1, static_cast<int>(kMaxRobots));
  request.seed = static_cast<std::uint64_t>(r.integer("seed", 0, 0, kMaxCount));
  request.minDistance = r.number("min_distance", 0.0, NumberRange::nonNegative(2.0 * kMaxGridSide));
  std::vector<Cell> avoid;
  for (const ObstacleSpec& o : spec.hiddenObstacles)
    avoid.insert(avoid.end(), o.cells.begin(), o.cells.end());
  for (const DropEvent& e : spec.events)
    avoid.insert(avoid.end(), e.obstacle.cells.begin(), e.obstacle.cells.end());
  RandomScenarioResult drawn = drawRandomScenario(spec.blocked, avoid, request);
  if (drawn.problem) {
    if (drawn.tooFewCells) agentsNode.fail(*drawn.problem);
    r.find("min_distance")
        .value_or(node)
        .failAs(childPath(node.path(), "min_distance"), *drawn.problem);
  }
  spec.robots = std::move(drawn.robots);
}

void readScenario(const FieldNode& node, const MapReader& top, const std::string& worldPath,
                  WorldSpec& spec) {
  if (top.has("robots")) node.fail("give either \"robots\" or \"scenario\", not both");
  if (const MapReader s(node, {"random", "movingai", "agents", "offset"}); s.has("random")) {
    for (const char* other : {"movingai", "agents", "offset"})
      if (const std::optional<FieldNode> f = s.find(other))
        f->fail("give either \"random\" or a MovingAI .scen (\"movingai\"), not both");
    readRandomScenario(s.required("random"), spec);
    return;
  }
  const MapReader s(node, {"movingai", "agents", "offset"});
  if (spec.mapPath.empty()) node.fail("needs a MovingAI map: give map: {movingai: FILE.map} too");
  const FieldNode file = s.required("movingai");
  const std::string given = file.asString();
  if (given.empty()) file.fail("expected the path of a MovingAI .scen file, found \"\"");
  const std::string path = resolveMapPath(worldPath, given);
  checkInputFile(file, "scenario", path);
  const FieldNode agentsNode = s.required("agents");
  const int agents = agentsNode.asInt(1, static_cast<int>(kMaxRobots));
  const int offset = s.integer("offset", 0, 0, kMaxCount);
  const MovingAiScenarioFile scen = loadMovingAiScenarioFile(path);
  spec.scenarioPath = path;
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
    } else if (name == "none") {
      c.strategy = CoordinationSpec::Strategy::None;
    } else {
      s->fail("expected one of combined, velocity, detour, none, got '" + name + "'");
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

// every robot records a trace row at every step: steps x robots is bounded (limits.hpp), at
// sim.dt when a sim section is given, else where the robots are
void checkRobotSteps(const WorldSpec& spec, const MapReader& top) {
  const double steps = std::ceil(spec.sim.maxTime / spec.sim.dt);
  const double robotSteps = steps * static_cast<double>(spec.robots.size());
  if (robotSteps <= limits::kMaxRobotSteps) return;
  const std::string message = "sim.max_time / sim.dt is " + formatNumber(steps) + " steps for " +
                              std::to_string(spec.robots.size()) +
                              (spec.robots.size() == 1 ? " robot, " : " robots, ") +
                              formatNumber(robotSteps) + " robot-steps, more than the limit of " +
                              formatNumber(limits::kMaxRobotSteps);
  if (const std::optional<FieldNode> sim = top.find("sim")) {
    const MapReader m(*sim, {"dt", "max_time", "sensor_rate"});
    const FieldNode at = m.find("dt").value_or(*sim);
    at.failAs(childPath(sim->path(), "dt"), message);
  }
  const std::optional<FieldNode> robots = top.find("robots");
  const FieldNode at = robots ? *robots : *top.find("scenario");
  at.fail(message + " (with the default sim: give a shorter sim.max_time or fewer robots)");
}

void readRender(const FieldNode& node, RenderSpec& render) {
  const MapReader m(node, {"width", "height", "fps", "view", "old_path_color", "paths", "labels"});
  render.width = m.integer("width", render.width, limits::kMinFrameSide, kMaxImageSide);
  render.height = m.integer("height", render.height, limits::kMinFrameSide, kMaxImageSide);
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

// a robot name of the world (at `at`), or a located error with the nearest name
std::string readExpectRobot(const FieldNode& at, const std::string& name,
                            const std::vector<std::string>& names) {
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string message = "no robot named \"" + name + "\"";
    if (const std::optional<std::string> near = nearestWord(name, names))
      message += " (did you mean \"" + *near + "\"?)";
    at.fail(message);
  }
  return name;
}

// `[lo, hi]`: two numbers in `range`, lo <= hi
ExpectRange readExpectRange(const FieldNode& n, const NumberRange& range) {
  if (n.expectSequence("a range [lo, hi] of two numbers") != 2)
    n.fail("expected a range [lo, hi] of two numbers, found " + n.describe());
  const ExpectRange r{n.item(0).asNumber(range), n.item(1).asNumber(range)};
  if (r.lo > r.hi)
    n.fail("the range is empty: lo = " + formatNumber(r.lo) +
           " is greater than hi = " + formatNumber(r.hi));
  return r;
}

// one map or a list of maps, each read by `read` (at `expect.KEY` or `expect.KEY[i]`)
template <class T, class Read>
std::vector<T> readExpectEntries(const FieldNode& n, Read read) {
  std::vector<T> out;
  if (!n.isSequence()) {
    out.push_back(read(n));
    return out;
  }
  const std::size_t count = n.expectSequence();
  for (std::size_t i = 0; i < count; ++i) out.push_back(read(n.item(i)));
  return out;
}

// expect.halts: [{robot, from: [lo, hi], duration: [lo, hi]}, ...]
HaltExpectSpec readHaltExpect(const FieldNode& n, const std::vector<std::string>& names) {
  const MapReader m(n, {"robot", "from", "duration"});
  HaltExpectSpec h;
  const FieldNode robot = m.required("robot");
  h.robot = readExpectRobot(robot, robot.asString(), names);
  if (const std::optional<FieldNode> f = m.find("from"))
    h.from = readExpectRange(*f, NumberRange::nonNegative(kMaxTime));
  if (const std::optional<FieldNode> d = m.find("duration"))
    h.duration = readExpectRange(*d, NumberRange::nonNegative(kMaxTime));
  return h;
}

// expect.arrives: {robot, before, after} or a list of them
ArrivalExpectSpec readArrivalExpect(const FieldNode& n, const std::vector<std::string>& names) {
  const MapReader m(n, {"robot", "before", "after"});
  ArrivalExpectSpec a;
  const FieldNode robot = m.required("robot");
  a.robot = readExpectRobot(robot, robot.asString(), names);
  a.before = readOptional(m, "before", readSeconds);
  a.after = readOptional(m, "after", readSeconds);
  if (a.before && a.after && *a.after > *a.before)
    m.find("after")->fail(formatNumber(*a.after) + " is greater than before (" +
                          formatNumber(*a.before) + ")");
  return a;
}

// expect.waits_for: {NAME: [OTHER, ...], ...}
std::vector<WaitsForExpectSpec> readWaitsForExpect(const FieldNode& n,
                                                   const std::vector<std::string>& names) {
  const MapReader byName(n);
  std::vector<WaitsForExpectSpec> out;
  for (const std::string& name : byName.keys()) {
    WaitsForExpectSpec w;
    w.robot = readExpectRobot(byName.keyField(name), name, names);
    const FieldNode list = *byName.find(name);
    const std::size_t count = list.expectSequence("a list of robot names");
    for (std::size_t i = 0; i < count; ++i) {
      const FieldNode item = list.item(i);
      const std::string other = readExpectRobot(item, item.asString(), names);
      if (other == name) item.fail("a robot cannot wait for itself");
      if (std::find(w.robots.begin(), w.robots.end(), other) != w.robots.end())
        item.fail("\"" + other + "\" is listed twice");
      w.robots.push_back(other);
    }
    out.push_back(std::move(w));
  }
  return out;
}

// expect.detours: {NAME: N or [MIN, MAX], ...}
std::vector<DetourExpectSpec> readDetoursExpect(const FieldNode& n,
                                                const std::vector<std::string>& names) {
  const MapReader byName(n);
  std::vector<DetourExpectSpec> out;
  for (const std::string& name : byName.keys()) {
    DetourExpectSpec d;
    d.robot = readExpectRobot(byName.keyField(name), name, names);
    const FieldNode v = *byName.find(name);
    if (v.isSequence()) {
      if (v.expectSequence("a count or a range [min, max]") != 2)
        v.fail("expected a count or a range [min, max] of two integers, found " + v.describe());
      d.min = v.item(0).asInt(0, kMaxCount);
      d.max = v.item(1).asInt(0, kMaxCount);
      if (d.min > d.max)
        v.fail("the range is empty: min = " + std::to_string(d.min) +
               " is greater than max = " + std::to_string(d.max));
    } else {
      d.min = d.max = v.asInt(0, kMaxCount);
    }
    out.push_back(std::move(d));
  }
  return out;
}

// expect: the world's regression expectations, checked against the run by `fleet run --check`
ExpectSpec readExpect(const FieldNode& node, const std::vector<RobotSpec>& robots) {
  const MapReader m(
      node, {"status", "all_arrive", "max_makespan", "robot_robot_contacts",
             "robot_obstacle_contacts", "robots", "halts", "arrives", "waits_for", "detours"});
  static constexpr std::string_view kStatuses[] = {"ok", "timeout", "unreachable", "deadlock",
                                                   "trapped"};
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
  std::vector<std::string> robotNames;
  for (const RobotSpec& r : robots) robotNames.push_back(r.name);
  if (const std::optional<FieldNode> n = m.find("halts"))
    e.halts = readExpectEntries<HaltExpectSpec>(
        *n, [&](const FieldNode& h) { return readHaltExpect(h, robotNames); });
  if (const std::optional<FieldNode> n = m.find("arrives"))
    e.arrives = readExpectEntries<ArrivalExpectSpec>(
        *n, [&](const FieldNode& a) { return readArrivalExpect(a, robotNames); });
  if (const std::optional<FieldNode> n = m.find("waits_for"))
    e.waitsFor = readWaitsForExpect(*n, robotNames);
  if (const std::optional<FieldNode> n = m.find("detours"))
    e.detours = readDetoursExpect(*n, robotNames);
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
    if (const std::optional<std::string> problem = worldNameProblem(spec.name))
      name->fail(*problem);
  } else if (const std::optional<std::string> problem = worldNameProblem(spec.name)) {
    top.failAs("name", "the file name's stem \"" + spec.name + "\", the default world name, " +
                           *problem + "; give a name:");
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

  // before the robots: their spacing is checked against coordination.safety_margin
  if (const std::optional<FieldNode> n = m.find("coordination"))
    readCoordination(*n, spec.coordination);
  if (const std::optional<FieldNode> scenario = m.find("scenario")) {
    readScenario(*scenario, m, path, spec);
  } else {
    const std::vector<RobotFields> fields = readRobots(m.required("robots"), spec);
    checkRobotCells(spec, fields);
    checkFootprintSpacing(spec, fields);
    checkFootprints(spec, fields);
    checkCoordinationAxes(spec, fields);
  }

  if (const std::optional<FieldNode> n = m.find("weights")) readWeights(*n, spec.weights);
  if (const std::optional<FieldNode> n = m.find("sim")) readSim(*n, spec.sim);
  checkRobotSteps(spec, m);
  if (const std::optional<std::string> why = substepProblem(spec))  // dt too coarse for a speed
    m.find("sim").value_or(m.find("robots").value_or(top)).failAs("sim.dt", *why);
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

std::string readWorldText(const std::string& path) {
  return readInputFile(path);
}

WorldSpec loadWorld(const std::string& path, const WorldLoadOptions& options) {
  return parseWorld(readWorldText(path), path, options);
}

}  // namespace fleet
