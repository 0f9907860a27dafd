// `fleet plan`: the planner's stable command-line interface (see README "fleet plan"; the
// --json and --scen outputs field by field: docs/outputs.md).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/arguments.hpp"
#include "app/commands.hpp"
#include "app/world_files.hpp"
#include "fleet/core/diagnostic.hpp"
#include "fleet/core/output_schema.hpp"
#include "fleet/planning/grid_planner.hpp"
#include "fleet/world/movingai.hpp"
#include "fleet/world/movingai_scenario.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet::app {
namespace {

struct PlanOptions {
  std::string world;
  std::string map;
  std::string scen;
  std::string start;
  std::string goal;
  std::string from;
  std::vector<std::string> blocks;
  std::string robot;
  bool json = false;
};

// coordinates of the user's frame: MovingAI (y down) for --map, Fleet (y up) for worlds
struct Frame {
  int height = 0;
  bool movingAi = false;
  Cell toUser(Cell c) const { return movingAi ? toMovingAi(c, height) : c; }
  Cell fromUser(Cell c) const { return movingAi ? fromMovingAi(c.x, c.y, height) : c; }
};

nlohmann::json costJson(double cost) {
  return std::isfinite(cost) ? nlohmann::json(cost) : nlohmann::json(nullptr);
}

nlohmann::json pathJson(const std::vector<Cell>& path, const Frame& frame) {
  nlohmann::json out = nlohmann::json::array();
  for (Cell c : path) {
    const Cell u = frame.toUser(c);
    out.push_back({u.x, u.y});
  }
  return out;
}

// the --json line: `schema_version` first, then the keys of `out` (in nlohmann::json's sorted
// order, as before the version existed)
std::string jsonLine(const nlohmann::json& out) {
  nlohmann::ordered_json printed = {{"schema_version", kOutputSchemaVersion}};
  for (const auto& [key, value] : out.items()) printed[key] = nlohmann::ordered_json(value);
  return printed.dump();
}

std::string pathText(const std::vector<Cell>& path, const Frame& frame) {
  std::string out;
  for (Cell c : path) {
    const Cell u = frame.toUser(c);
    if (!out.empty()) out += ' ';
    out += "(" + std::to_string(u.x) + "," + std::to_string(u.y) + ")";
  }
  return out;
}

// microseconds of wall time since `began`
long long microsSince(std::chrono::steady_clock::time_point began) {
  return static_cast<long long>(std::chrono::duration_cast<std::chrono::microseconds>(
                                    std::chrono::steady_clock::now() - began)
                                    .count());
}

std::string costText(double cost) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.8f", cost);
  return std::isfinite(cost) ? buffer : "inf";
}

// a cell given on the command line (user frame), checked against the map; Fleet frame
Cell checkedCell(Cell user, const std::string& option, const Frame& frame, const GridGraph& graph,
                 const std::string& mapPath, bool mustBeFree) {
  const Cell c = frame.fromUser(user);
  const std::string where = "(" + std::to_string(user.x) + "," + std::to_string(user.y) + ")";
  if (!graph.contains(c))
    argumentError(option, "cell " + where + " is outside the " + std::to_string(graph.width()) +
                              "x" + std::to_string(graph.height()) + " map " + mapPath);
  if (mustBeFree && graph.isBlocked(c))
    argumentError(option, "cell " + where + " is blocked in " + mapPath);
  return c;
}

Cell mapCell(const std::string& text, const std::string& option, const Frame& frame,
             const GridGraph& graph, const std::string& mapPath, bool mustBeFree) {
  return checkedCell(parseCellArgument(text, option), option, frame, graph, mapPath, mustBeFree);
}

// `fleet plan --map M --scen S`: one CSV row per scenario query
int planScenarios(const PlanOptions& o) {
  const MovingAiMap map = loadMovingAiMap(o.map);
  const MovingAiScenarioFile scen = loadMovingAiScenarioFile(o.scen);
  const std::vector<MovingAiQuery>& queries = scen.queries;
  const int h = map.blocked.height();
  checkScenarioRows(scen, map.blocked.width(), h);  // located at the row's field
  const GridGraph graph(map.blocked, {}, 1.0, GridWeights{});
  std::printf("row,start_x,start_y,goal_x,goal_y,cost,expansions,micros\n");
  for (std::size_t row = 0; row < queries.size(); ++row) {
    const MovingAiQuery& q = queries[row];
    const auto began = std::chrono::steady_clock::now();
    GridPlanner planner(graph, fromMovingAi(q.goalX, q.goalY, h));
    const GridPlan plan = planner.plan(fromMovingAi(q.startX, q.startY, h));
    const auto micros = std::chrono::duration_cast<std::chrono::microseconds>(
                            std::chrono::steady_clock::now() - began)
                            .count();
    std::printf("%zu,%d,%d,%d,%d,%s,%llu,%lld\n", row, q.startX, q.startY, q.goalX, q.goalY,
                costText(plan.cost).c_str(), static_cast<unsigned long long>(plan.expansions),
                static_cast<long long>(micros));
  }
  return kExitOk;
}

// `fleet plan --map M --start X,Y --goal X,Y [--block ...] [--from X,Y]`
int planQuery(const PlanOptions& o) {
  if (o.start.empty() || o.goal.empty())
    argumentError("--map", "needs either --scen FILE or both --start X,Y and --goal X,Y");
  const MovingAiMap map = loadMovingAiMap(o.map);
  const Frame frame{map.blocked.height(), true};
  const GridGraph graph(map.blocked, {}, 1.0, GridWeights{});
  const Cell start = mapCell(o.start, "--start", frame, graph, o.map, true);
  const Cell goal = mapCell(o.goal, "--goal", frame, graph, o.map, true);
  std::vector<Cell> blocked;
  for (const std::string& b : o.blocks) {
    const auto rect = parseRectArgument(b, "--block");
    const Cell lo = checkedCell(rect[0], "--block", frame, graph, o.map, false);
    const Cell hi = checkedCell(rect[1], "--block", frame, graph, o.map, false);
    for (int y = std::min(lo.y, hi.y); y <= std::max(lo.y, hi.y); ++y)
      for (int x = lo.x; x <= hi.x; ++x) blocked.push_back({x, y});
  }
  if (!o.from.empty() && o.blocks.empty())
    argumentError("--from", "only makes sense with --block (where the robot learns of them)");
  const Cell from = o.from.empty() ? start : mapCell(o.from, "--from", frame, graph, o.map, true);

  const auto planBegan = std::chrono::steady_clock::now();
  GridPlanner planner(graph, goal);
  const GridPlan first = planner.plan(start);
  const long long planMicros = microsSince(planBegan);
  nlohmann::json out = {{"status", toString(first.status)},
                        {"cost", costJson(first.cost)},
                        {"expansions", first.expansions},
                        {"micros", planMicros},
                        {"path", pathJson(first.path, frame)}};
  long long repairMicros = 0;
  std::optional<GridPlan> repaired;
  std::optional<GridPlan> scratch;
  if (!blocked.empty()) {
    for (Cell c : blocked)
      if (c == from) argumentError("--block", "covers the robot's position (--from)");
    const auto repairBegan = std::chrono::steady_clock::now();
    planner.setBlocked(blocked, true);
    repaired = planner.plan(from);
    repairMicros = microsSince(repairBegan);
    auto changed = map.blocked;
    for (Cell c : blocked) changed[c] = 1;
    GridPlanner fresh(GridGraph(changed, {}, 1.0, GridWeights{}), goal);
    scratch = fresh.plan(from);
    out["replan"] = {
        {"status", toString(repaired->status)},     {"cost", costJson(repaired->cost)},
        {"expansions", repaired->expansions},       {"micros", repairMicros},
        {"path", pathJson(repaired->path, frame)},  {"scratch_cost", costJson(scratch->cost)},
        {"scratch_expansions", scratch->expansions}};
  }
  if (o.json) {
    std::printf("%s\n", jsonLine(out).c_str());
    return kExitOk;
  }
  std::printf("status: %s\ncost: %s\nexpansions: %llu\npath: %s\n", toString(first.status),
              costText(first.cost).c_str(), static_cast<unsigned long long>(first.expansions),
              pathText(first.path, frame).c_str());
  if (repaired)
    std::printf(
        "replan from (%s): status %s, cost %s, %llu expansions (from scratch: cost %s, %llu "
        "expansions)\nreplanned path: %s\n",
        o.from.empty() ? o.start.c_str() : o.from.c_str(), toString(repaired->status),
        costText(repaired->cost).c_str(), static_cast<unsigned long long>(repaired->expansions),
        costText(scratch->cost).c_str(), static_cast<unsigned long long>(scratch->expansions),
        pathText(repaired->path, frame).c_str());
  return kExitOk;
}

// `fleet plan WORLD.yaml [--robot NAME]`: each robot's own D* plan on the prior map
int planWorld(const PlanOptions& o) {
  const WorldSpec world = loadWorldFile(o.world);
  const Frame frame{world.height(), false};
  nlohmann::json robots = nlohmann::json::array();
  bool found = o.robot.empty();
  for (const RobotSpec& r : world.robots) {
    if (!o.robot.empty() && r.name != o.robot) continue;
    found = true;
    const auto began = std::chrono::steady_clock::now();
    GridPlanner planner(GridGraph(world.blocked, world.elevation, world.cellSize, world.weights),
                        r.goal);
    const GridPlan plan = planner.plan(r.start);
    const long long micros = microsSince(began);
    robots.push_back({{"name", r.name},
                      {"status", toString(plan.status)},
                      {"cost", costJson(plan.cost)},
                      {"expansions", plan.expansions},
                      {"micros", micros},
                      {"path", pathJson(plan.path, frame)}});
    if (!o.json)
      std::printf("%s: %s, cost %s, %zu cells, %llu expansions\n  %s\n", r.name.c_str(),
                  toString(plan.status), costText(plan.cost).c_str(), plan.path.size(),
                  static_cast<unsigned long long>(plan.expansions),
                  pathText(plan.path, frame).c_str());
  }
  if (!found) {
    std::vector<std::string> names;
    for (const RobotSpec& r : world.robots) names.push_back(r.name);
    const auto near = nearestWord(o.robot, names);
    argumentError("--robot", "no robot named \"" + o.robot + "\" in " + o.world +
                                 (near ? " (did you mean \"" + *near + "\"?)" : ""));
  }
  if (o.json) {
    const nlohmann::json out = {{"world", world.name}, {"robots", robots}};
    std::printf("%s\n", jsonLine(out).c_str());
  }
  return kExitOk;
}

}  // namespace

Command addPlanCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plan", "Plan with D*: a world's robots, one query on a MovingAI map, or a .scen file");
  auto o = std::make_shared<PlanOptions>();
  cmd->add_option("world", o->world, "World file (.yaml): plan each robot on its prior map");
  cmd->add_option("--map", o->map, "MovingAI .map file (coordinates: x column, y row from top)");
  cmd->add_option("--scen", o->scen, "MovingAI .scen file: CSV row per query (needs --map)");
  cmd->add_option("--start", o->start, "Start cell X,Y (with --map)");
  cmd->add_option("--goal", o->goal, "Goal cell X,Y (with --map)");
  cmd->add_option("--block", o->blocks,
                  "Rectangle X0,Y0,X1,Y1 (inclusive) blocked after the first plan; repeatable");
  cmd->add_option("--from", o->from, "Where the robot stands when it learns of the blocks");
  cmd->add_option("--robot", o->robot, "Plan only this robot of the world");
  cmd->add_flag("--json", o->json, "Print JSON instead of text");
  return {cmd, [o] {
            if (!o->world.empty() && !o->map.empty())
              argumentError("plan", "give either a WORLD file or --map, not both");
            if (o->world.empty() && o->map.empty())
              argumentError("plan", "give a WORLD file or --map FILE.map");
            if (!o->world.empty()) {
              for (const auto& [value, name] :
                   {std::pair{&o->scen, "--scen"}, std::pair{&o->start, "--start"},
                    std::pair{&o->goal, "--goal"}, std::pair{&o->from, "--from"}})
                if (!value->empty()) argumentError(name, "only applies with --map");
              if (!o->blocks.empty()) argumentError("--block", "only applies with --map");
              return planWorld(*o);
            }
            if (!o->robot.empty()) argumentError("--robot", "only applies to a WORLD file");
            if (!o->scen.empty()) {
              if (!o->start.empty() || !o->goal.empty() || !o->blocks.empty())
                argumentError("--scen", "cannot be combined with --start/--goal/--block");
              return planScenarios(*o);
            }
            return planQuery(*o);
          }};
}

}  // namespace fleet::app
