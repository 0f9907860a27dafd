#include "fleet/render/scene_builder.hpp"

#include <cstdio>

#include "fleet/physics/physics_world.hpp"

namespace fleet {
namespace {

constexpr double kObstacleHeight = 0.9;
constexpr double kPathLift = 0.03;  // paths float just above the floor

// boxes covering `cells` (merged into rectangles), `height` tall, in `color`
void addCellBoxes(const std::vector<Cell>& cells, int width, int height, const Rgba& color,
                  std::vector<SceneBox>& out, double boxHeight = kObstacleHeight) {
  if (cells.empty()) return;
  Grid<std::uint8_t> mask(width, height, 0);
  for (Cell c : cells)
    if (mask.contains(c)) mask[c] = 1;
  for (const ObstacleBlock& b : mergeIntoBlocks(mask, 0)) {
    SceneBox box;
    box.centre = {(b.lo.x + b.hi.x) / 2.0, (b.lo.y + b.hi.y) / 2.0, boxHeight / 2};
    box.size = {b.hi.x - b.lo.x + 1.0, b.hi.y - b.lo.y + 1.0, boxHeight};
    box.color = color;
    out.push_back(box);
  }
}

// a lighter, translucent version of a colour for superseded paths
Rgba faded(Rgba c) {
  c.r = 0.5f * c.r + 0.5f;
  c.g = 0.5f * c.g + 0.5f;
  c.b = 0.5f * c.b + 0.5f;
  c.a = 0.55f;
  return c;
}

std::vector<Eigen::Vector3d> lifted(const std::vector<Cell>& cells, double z) {
  std::vector<Eigen::Vector3d> points;
  for (Cell c : cells) points.push_back({double(c.x), double(c.y), z});
  return points;
}

}  // namespace

Rgba toRgba(const Rgb& c, float alpha) {
  return {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, alpha};
}

SceneBuilder::SceneBuilder(const Simulation& sim, SceneCamera::Kind view)
    : sim_(sim), camera_(defaultCamera(sim.world().width(), sim.world().height(), view)) {
  const WorldSpec& w = sim.world();
  // listed obstacles in their colours; the remaining blocked cells (the map) in slate gray
  Grid<std::uint8_t> listed(w.width(), w.height(), 0);
  for (const ObstacleSpec& o : w.obstacles) {
    addCellBoxes(o.cells, w.width(), w.height(), toRgba(o.color), staticBoxes_);
    for (Cell c : o.cells) listed[c] = 1;
  }
  std::vector<Cell> mapCells;
  for (int y = 0; y < w.height(); ++y)
    for (int x = 0; x < w.width(); ++x)
      if (w.blocked.at(x, y) && !listed.at(x, y)) mapCells.push_back({x, y});
  addCellBoxes(mapCells, w.width(), w.height(), {0.36f, 0.40f, 0.46f, 1}, staticBoxes_);
}

Scene SceneBuilder::build() const {
  const WorldSpec& w = sim_.world();
  Scene scene;
  scene.gridWidth = w.width();
  scene.gridHeight = w.height();
  scene.camera = camera_;
  scene.boxes = staticBoxes_;
  scene.staticBoxCount = staticBoxes_.size();
  // hidden obstacles: translucent until some robot's belief holds the cell
  for (const ObstacleSpec& o : w.hiddenObstacles) {
    std::vector<Cell> sensed;
    std::vector<Cell> unknown;
    for (Cell c : o.cells) {
      bool seen = false;
      for (const auto& agent : sim_.agents()) seen = seen || agent->belief()[c] != 0;
      (seen ? sensed : unknown).push_back(c);
    }
    addCellBoxes(sensed, w.width(), w.height(), toRgba(o.color), scene.boxes);
    addCellBoxes(unknown, w.width(), w.height(), toRgba(o.color, 0.3f), scene.boxes);
  }
  for (int e : sim_.dropsDone())
    addCellBoxes(w.events[e].obstacle.cells, w.width(), w.height(),
                 toRgba(w.events[e].obstacle.color), scene.boxes);
  // goals, robots, paths
  for (const auto& agent : sim_.agents()) {
    const RobotSpec& r = w.robots[agent->id()];
    SceneBox goal;
    goal.centre = {double(r.goal.x), double(r.goal.y), 0.65};
    goal.size = {1.3, 1.3, 1.3};
    goal.color = toRgba(r.color, 0.5f);
    scene.boxes.push_back(goal);

    const Vec2 p = sim_.physics().position(agent->id());
    SceneBox robot;
    robot.centre = {p.x(), p.y(), r.size / 2};
    robot.size = {r.size, r.size, r.size};
    robot.color = toRgba(r.color);
    robot.outlined = agent->mode() == RobotMode::Halted || agent->mode() == RobotMode::Unreachable;
    scene.boxes.push_back(robot);

    const auto& paths = agent->paths();
    for (std::size_t i = 0; i + 1 < paths.size(); ++i)
      scene.lines.push_back({lifted(paths[i].cells, kPathLift), faded(toRgba(r.color)), 2.5f});
    if (!paths.empty() && agent->mode() != RobotMode::Arrived) {
      // the current path from where the robot is now
      SceneLine current{{}, toRgba(r.color), 3.5f};
      for (const Vec2& q : agent->follower().remainingFrom(p))
        current.points.push_back({q.x(), q.y(), kPathLift * 2});
      if (current.points.size() >= 2) scene.lines.push_back(current);
    }
  }
  // predicted collisions of the uncoordinated paths (the report's figure 4: a short cube in
  // the colour of the second robot), shown until the time they would have happened
  if (!sim_.agents().empty()) {
    const RobotAgent& first = *sim_.agents().front();
    const double since = first.adopted().startTime;
    for (const CollisionFinding& c : first.predictedCollisions()) {
      if (sim_.time() > since + c.start) continue;
      SceneBox marker;
      marker.centre = {c.place.x(), c.place.y(), 0.12};
      marker.size = {0.7, 0.7, 0.24};
      marker.color = toRgba(w.robots[c.robotB].color, 0.85f);
      scene.boxes.push_back(marker);
    }
  }
  // HUD: world, time, each robot's state
  char line[160];
  scene.hud.push_back(w.name);
  std::snprintf(line, sizeof line, "t = %.1f s", sim_.time());
  scene.hud.push_back(line);
  for (const auto& agent : sim_.agents()) {
    const char* state = toString(agent->mode());
    const auto& paths = agent->paths();
    if (paths.size() > 1 && sim_.time() - paths.back().time < 0.5 &&
        agent->mode() == RobotMode::Moving)
      state = "replanning";
    std::snprintf(line, sizeof line, "%s: %s", w.robots[agent->id()].name.c_str(), state);
    scene.hud.push_back(line);
  }
  return scene;
}

}  // namespace fleet
