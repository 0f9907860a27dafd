#include "fleet/views/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fleet/physics/physics_world.hpp"
#include "fleet/render/terrain.hpp"

namespace fleet {
namespace {

constexpr double kObstacleHeight = 0.9;
constexpr std::size_t kAutoLabelRobots = 30;  // render.labels: auto labels up to this many
constexpr double kPathLift = 0.03;            // paths float just above the floor

// lowest and highest terrain under the cells x0..x1, y0..y1 (centres and corners)
std::pair<double, double> terrainRange(const SceneTerrain& t, Cell lo, Cell hi) {
  double low = t.cell(lo.x, lo.y);
  double high = low;
  for (int y = lo.y; y <= hi.y + 1; ++y)
    for (int x = lo.x; x <= hi.x + 1; ++x) {
      for (double z : {t.corner(x, y), t.cell(std::min(x, hi.x), std::min(y, hi.y))}) {
        low = std::min(low, z);
        high = std::max(high, z);
      }
    }
  return {low, high};
}

// boxes covering `cells` (merged into rectangles), `height` tall, in `color`; on terrain a
// box reaches from the lowest ground under it to `height` above the highest
void addCellBoxes(const std::vector<Cell>& cells, int width, int height, const Rgba& color,
                  const SceneTerrain* terrain, std::vector<SceneBox>& out,
                  double boxHeight = kObstacleHeight) {
  if (cells.empty()) return;
  Grid<std::uint8_t> mask(width, height, 0);
  for (Cell c : cells)
    if (mask.contains(c)) mask[c] = 1;
  for (const ObstacleBlock& b : mergeIntoBlocks(mask, 0)) {
    SceneBox box;
    box.centre = {(b.lo.x + b.hi.x) / 2.0, (b.lo.y + b.hi.y) / 2.0, boxHeight / 2};
    box.size = {b.hi.x - b.lo.x + 1.0, b.hi.y - b.lo.y + 1.0, boxHeight};
    if (terrain) {
      const auto [low, high] = terrainRange(*terrain, b.lo, b.hi);
      box.centre.z() = (low + high + boxHeight) / 2;
      box.size.z() = high + boxHeight - low;
    }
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

constexpr double kTerrainSampleStep = 0.25;  // cells between path points on terrain

// points `lift` above the ground: flat, the points themselves; on terrain, every segment
// sampled at least each kTerrainSampleStep cells so the line follows the surface
std::vector<Eigen::Vector3d> onGround(const std::vector<Eigen::Vector2d>& points, double lift,
                                      const SceneTerrain* terrain) {
  std::vector<Eigen::Vector3d> out;
  if (!terrain) {
    for (const Eigen::Vector2d& p : points) out.push_back({p.x(), p.y(), lift});
    return out;
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int pieces =
        i == 0 ? 1
               : std::max(1, static_cast<int>(std::ceil((points[i] - points[i - 1]).norm() /
                                                        kTerrainSampleStep)));
    for (int k = i == 0 ? 0 : 1; k <= (i == 0 ? 0 : pieces); ++k) {
      const Eigen::Vector2d q =
          i == 0 ? points[0] : points[i - 1] + (points[i] - points[i - 1]) * (double(k) / pieces);
      out.push_back({q.x(), q.y(), terrain->surfaceAt(q.x(), q.y()) + lift});
    }
  }
  return out;
}

std::vector<Eigen::Vector2d> cellPoints(const std::vector<Cell>& cells) {
  std::vector<Eigen::Vector2d> points;
  for (Cell c : cells) points.push_back({double(c.x), double(c.y)});
  return points;
}

}  // namespace

Rgba toRgba(const Rgb& c, float alpha) {
  return {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, alpha};
}

SceneBuilder::SceneBuilder(const Simulation& sim, SceneCamera::Kind view, int width, int height)
    : sim_(sim), terrain_(makeSceneTerrain(sim.world().elevation, sim.world().cellSize)) {
  const WorldSpec& w = sim.world();
  // the top-down view draws the terrain hill-shaded at z = 0; objects stand on z = 0 there
  raised_ = view == SceneCamera::Kind::Perspective ? terrain_.get() : nullptr;
  const int imageWidth = width > 0 ? width : w.render.width;
  const int imageHeight = height > 0 ? height : w.render.height;
  const bool top = view == SceneCamera::Kind::Top;
  const double minZ = raised_ ? terrain_->minHeight : 0.0;
  const double maxZ = raised_ ? terrain_->maxHeight : 0.0;
  // what the view must show: top-down the grid plus defaultCamera's 0.75-cell margin on each
  // side; in perspective the picture of the floor (and 1.5 cells above it) in a square view
  double showWidth = w.width() + 1.5;
  double showHeight = w.height() + 1.5;
  if (!top) {
    const SceneCamera square = defaultCamera(w.width(), w.height(), view, minZ, maxZ);
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d p =
          projectToPixel(square, 1000, 1000,
                         {(i & 1) ? w.width() - 0.5 : -0.5, (i & 2) ? w.height() - 0.5 : -0.5,
                          (i & 4) ? maxZ + 1.5 : minZ});
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
    }
    showWidth = x1 - x0;
    showHeight = y1 - y0;
  }
  layout_ = frameLayout(imageWidth, imageHeight, showWidth, showHeight, w.robots.size());
  const double aspect = static_cast<double>(layout_.view.width) / layout_.view.height;
  camera_ = defaultCamera(w.width(), w.height(), view, minZ, maxZ, aspect);
  labels_ = w.render.labels == "true" ||
            (w.render.labels == "auto" && top && w.robots.size() <= kAutoLabelRobots);
  // listed obstacles in their colours; the remaining blocked cells (the map) in slate gray
  Grid<std::uint8_t> listed(w.width(), w.height(), 0);
  for (const ObstacleSpec& o : w.obstacles) {
    addCellBoxes(o.cells, w.width(), w.height(), toRgba(o.color), raised_, staticBoxes_);
    for (Cell c : o.cells) listed[c] = 1;
  }
  std::vector<Cell> mapCells;
  for (int y = 0; y < w.height(); ++y)
    for (int x = 0; x < w.width(); ++x)
      if (w.blocked.at(x, y) && !listed.at(x, y)) mapCells.push_back({x, y});
  addCellBoxes(mapCells, w.width(), w.height(), {0.36f, 0.40f, 0.46f, 1}, raised_, staticBoxes_);
}

Scene SceneBuilder::build() const {
  const WorldSpec& w = sim_.world();
  Scene scene;
  scene.gridWidth = w.width();
  scene.gridHeight = w.height();
  scene.camera = camera_;
  scene.terrain = terrain_;
  scene.boxes = staticBoxes_;
  scene.staticBoxCount = staticBoxes_.size();
  // hidden obstacles: translucent until some robot's belief holds the cell
  for (const ObstacleSpec& o : w.hiddenObstacles) {
    std::vector<Cell> sensed;
    std::vector<Cell> unknown;
    for (Cell c : o.cells) {
      bool seen = false;
      for (const auto& agent : sim_.agents()) seen = seen || agent->robot().belief()[c] != 0;
      (seen ? sensed : unknown).push_back(c);
    }
    addCellBoxes(sensed, w.width(), w.height(), toRgba(o.color), raised_, scene.boxes);
    addCellBoxes(unknown, w.width(), w.height(), toRgba(o.color, 0.3f), raised_, scene.boxes);
  }
  for (int e : sim_.dropsDone())
    addCellBoxes(w.events[e].obstacle.cells, w.width(), w.height(),
                 toRgba(w.events[e].obstacle.color), raised_, scene.boxes);
  // goals, robots, paths
  scene.viewport = layout_.view;
  std::vector<std::size_t> robotBoxes;  // index of each robot's box
  for (const auto& agent : sim_.agents()) {
    const RobotSpec& r = w.robots[agent->robot().id()];
    SceneBox goal;
    goal.centre = {double(r.goal.x), double(r.goal.y), 0.65 + groundAt(r.goal.x, r.goal.y)};
    goal.size = {1.3, 1.3, 1.3};
    goal.color = toRgba(r.color, 0.5f);
    scene.boxes.push_back(goal);

    const Vec2 p = sim_.physics().position(agent->robot().id());
    SceneBox robot;
    robot.centre = {p.x(), p.y(), r.size / 2 + groundAt(p.x(), p.y())};
    robot.size = {r.size, r.size, r.size};
    robot.color = toRgba(r.color);
    robotBoxes.push_back(scene.boxes.size());  // its goal is the box before it
    robot.outlined = agent->robot().mode() == RobotMode::Halted ||
                     agent->robot().mode() == RobotMode::Unreachable ||
                     agent->robot().mode() == RobotMode::Deadlocked ||
                     agent->robot().mode() == RobotMode::Trapped;
    scene.boxes.push_back(robot);

    // superseded paths: the first (render.paths: first_and_current), every one (all) or none
    const auto& paths = agent->robot().paths();
    const std::size_t superseded = paths.empty() ? 0 : paths.size() - 1;
    const std::size_t shown = w.render.paths == "all"       ? superseded
                              : w.render.paths == "current" ? 0
                                                            : std::min<std::size_t>(superseded, 1);
    const Rgba old =
        w.render.oldPathColor ? toRgba(*w.render.oldPathColor, 0.8f) : faded(toRgba(r.color));
    for (std::size_t i = 0; i < shown; ++i)
      scene.lines.push_back({onGround(cellPoints(paths[i].cells), kPathLift, raised_), old, 2.5f});
    if (!paths.empty() && agent->robot().mode() != RobotMode::Arrived) {
      // the current path from where the robot is now
      std::vector<Eigen::Vector2d> remaining;
      for (const Vec2& q : agent->robot().follower().remainingFrom(p))
        remaining.push_back({q.x(), q.y()});
      SceneLine current{onGround(remaining, kPathLift * 2, raised_), toRgba(r.color), 3.5f};
      if (current.points.size() >= 2) scene.lines.push_back(current);
    }
  }
  // predicted collisions of the uncoordinated paths (the report's figure 4: a short cube in
  // the colour of the second robot) at the deepest overlap, shown until the predicted
  // contact would have ended
  if (!sim_.agents().empty()) {
    const RobotAgent& first = *sim_.agents().front();
    const double since = first.team().adopted().startTime;
    for (const CollisionFinding& c : first.team().predictedCollisions()) {
      const double until = std::isfinite(c.end) ? c.end : c.deepest;  // +inf: they stay met
      if (sim_.time() > since + until) continue;
      SceneBox marker;
      marker.centre = {c.place.x(), c.place.y(), 0.12 + groundAt(c.place.x(), c.place.y())};
      marker.size = {0.7, 0.7, 0.24};
      marker.color = toRgba(w.robots[c.robotB].color, 0.85f);
      // over everything: at the collision state the robot that gets there first stands on it
      marker.overlay = true;
      scene.boxes.push_back(marker);
    }
  }
  // HUD: world, time, each robot's name, colour, state and where it is in the image
  SceneHud& hud = scene.hud;
  hud.title = w.name;
  char line[64];
  std::snprintf(line, sizeof line, "t = %.1f s", sim_.time());
  hud.time = line;
  hud.panel = layout_.panel;
  hud.mapView = layout_.view;
  hud.labels = labels_;
  for (std::size_t k = 0; k < sim_.agents().size(); ++k) {
    const RobotAgent& agent = *sim_.agents()[k];
    const char* state = toString(agent.robot().mode());
    const auto& paths = agent.robot().paths();
    if (paths.size() > 1 && sim_.time() - paths.back().time < 0.5 &&
        agent.robot().mode() == RobotMode::Moving)
      state = "replanning";
    const SceneBox& robot = scene.boxes[robotBoxes[k]];
    HudRobot entry{w.robots[agent.robot().id()].name, robot.color, state,
                   boxFootprint(camera_, layout_.view, robot)};
    hud.keepClear.push_back(entry.footprint);
    hud.keepClear.push_back(boxFootprint(camera_, layout_.view, scene.boxes[robotBoxes[k] - 1]));
    hud.robots.push_back(std::move(entry));
  }
  return scene;
}

double SceneBuilder::groundAt(double x, double y) const {
  return raised_ ? raised_->surfaceAt(x, y) : 0.0;
}

}  // namespace fleet
