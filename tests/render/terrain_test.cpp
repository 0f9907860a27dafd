// Terrain in frames (src/render/terrain.cpp): the height field's surface, its normals and
// shaded mesh; hill shading top-down, objects raised onto the ground in perspective, and
// byte-identical terrain frames.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "fleet/render/image.hpp"
#include "fleet/render/renderer.hpp"
#include "fleet/render/scene.hpp"
#include "fleet/render/terrain.hpp"

namespace fleet {
namespace {

using Kind = SceneCamera::Kind;

// a 21x21 ridge along y: ground rising to the east over x = 5..15, flat on both sides
std::shared_ptr<const SceneTerrain> ramp() {
  Grid<double> elevation(21, 21, 0.0);
  for (int y = 0; y < 21; ++y)
    for (int x = 0; x < 21; ++x) elevation.at(x, y) = std::clamp(x - 5, 0, 10) * 0.4;
  return makeSceneTerrain(elevation, 1.0);
}

// a pyramid: four faces looking north, south, east and west
std::shared_ptr<const SceneTerrain> pyramid() {
  Grid<double> elevation(21, 21, 0.0);
  for (int y = 0; y < 21; ++y)
    for (int x = 0; x < 21; ++x)
      elevation.at(x, y) = std::max(0, 8 - std::max(std::abs(x - 10), std::abs(y - 10))) * 0.5;
  return makeSceneTerrain(elevation, 1.0);
}

Scene sceneWith(std::shared_ptr<const SceneTerrain> terrain, Kind kind) {
  Scene scene;
  scene.gridWidth = 21;
  scene.gridHeight = 21;
  scene.terrain = terrain;
  scene.camera = terrain && kind == Kind::Perspective
                     ? defaultCamera(21, 21, kind, terrain->minHeight, terrain->maxHeight)
                     : defaultCamera(21, 21, kind);
  return scene;
}

int brightness(const Image& image, const Eigen::Vector3d& pixel) {
  const std::uint8_t* p = image.at(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
  return p[0] + p[1] + p[2];
}

TEST(SceneTerrain, FlatElevationGivesNoTerrain) {
  EXPECT_EQ(makeSceneTerrain(Grid<double>(4, 3, 0.0), 1.0), nullptr);
  EXPECT_EQ(makeSceneTerrain(Grid<double>(), 1.0), nullptr);
}

TEST(SceneTerrain, SurfacePassesThroughCellCentresAndCornerMeans) {
  Grid<double> elevation(2, 2, 0.0);
  elevation.at(1, 0) = 2.0;
  elevation.at(1, 1) = 4.0;
  const auto t = makeSceneTerrain(elevation, 0.5);  // cells: heights / cell size
  ASSERT_NE(t, nullptr);
  EXPECT_DOUBLE_EQ(t->surfaceAt(1, 0), 4.0);
  EXPECT_DOUBLE_EQ(t->surfaceAt(1, 1), 8.0);
  EXPECT_DOUBLE_EQ(t->surfaceAt(0.5, 0.5), 3.0);  // the middle corner: mean of 0, 4, 0, 8
  // the east edge of cell (0,0): halfway between corners (1,0) = 2 and (1,1) = 3
  EXPECT_DOUBLE_EQ(t->surfaceAt(0.5, 0.0), 2.5);
  EXPECT_DOUBLE_EQ(t->surfaceAt(0.25, 0.0), (0.0 + 2.5) / 2);  // halfway from the centre
  EXPECT_DOUBLE_EQ(t->surfaceAt(-3, -3), 0.0);  // beyond the border: the border's height
  EXPECT_DOUBLE_EQ(t->maxHeight, 8.0);
  EXPECT_GT(t->cellNormal(0, 0).x(), -1.0);
  EXPECT_LT(t->cellNormal(0, 0).x(), 0.0);  // rising to the east: the normal leans west
}

TEST(TerrainRender, TopDownHillShadingLightsTheSlopeFacingTheLight) {
  // light from the north-west: the west and north faces brighter than the east and south
  Renderer renderer(200, 200);
  const Scene scene = sceneWith(pyramid(), Kind::Top);
  const Image image = renderer.render(scene);
  auto at = [&](double x, double y) {
    return brightness(image, projectToPixel(scene.camera, 200, 200, {x, y, 0}));
  };
  const int west = at(6.2, 10.3), east = at(13.8, 10.3);
  const int north = at(10.3, 13.8), south = at(10.3, 6.2);
  EXPECT_GT(west, east + 60);
  EXPECT_GT(north, south + 60);
  EXPECT_LT(east, at(1.2, 1.2));  // darker than flat ground
}

TEST(TerrainRender, PerspectiveTerrainRaisesTheRobotOnScreen) {
  const auto t = ramp();
  Scene flat = sceneWith(nullptr, Kind::Perspective);
  Scene hilly = sceneWith(t, Kind::Perspective);
  hilly.camera = flat.camera;  // same view: only the ground differs
  SceneBox robot;
  robot.size = {0.8, 0.8, 0.8};
  robot.color = {0.9f, 0.1f, 0.1f, 1};
  robot.centre = {15, 10, 0.4};
  flat.boxes.push_back(robot);
  robot.centre.z() = 0.4 + t->surfaceAt(15, 10);
  hilly.boxes.push_back(robot);
  const Eigen::Vector3d low = projectToPixel(flat.camera, 200, 200, flat.boxes[0].centre);
  const Eigen::Vector3d high = projectToPixel(hilly.camera, 200, 200, hilly.boxes[0].centre);
  EXPECT_LT(high.y(), low.y() - 10);  // rows count from the top: higher on screen
  Renderer renderer(200, 200);
  const Image image = renderer.render(hilly);
  const std::uint8_t* p = image.at(static_cast<int>(high.x()), static_cast<int>(high.y()));
  EXPECT_GT(p[0], 150);  // the red robot is drawn there, on top of the ramp
  EXPECT_LT(p[1], 80);
}

TEST(TerrainRender, TerrainFramesAreByteIdenticalWithAndWithoutTheCache) {
  Scene scene = sceneWith(pyramid(), Kind::Perspective);
  Renderer a(160, 160);
  Renderer b(160, 160);
  b.setStaticCache(false);
  const Image first = a.render(scene);
  EXPECT_EQ(a.render(scene).rgba, first.rgba);
  EXPECT_EQ(b.render(scene).rgba, first.rgba);
  // a different terrain is not served from the cache
  scene.terrain = ramp();
  EXPECT_NE(a.render(scene).rgba, first.rgba);
}

// the mesh's triangle `k` (three points from 3 k)
double signedArea2d(const TerrainMesh& mesh, std::size_t k) {
  const Eigen::Vector3d& a = mesh.points[3 * k];
  const Eigen::Vector3d& b = mesh.points[3 * k + 1];
  const Eigen::Vector3d& c = mesh.points[3 * k + 2];
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

TEST(TerrainMesh, FourTrianglesPerCellFromItsCentreCounterClockwise) {
  const auto t = ramp();
  const TerrainMesh mesh = buildTerrainMesh(*t, Rgba{0.5f, 0.5f, 0.5f, 1}, Kind::Perspective);
  ASSERT_EQ(mesh.points.size(), 21u * 21u * 12u);
  ASSERT_EQ(mesh.colors.size(), mesh.points.size());
  double area = 0.0;
  for (std::size_t k = 0; k < mesh.points.size() / 3; ++k) {
    const double a = signedArea2d(mesh, k);
    EXPECT_GT(a, 0.0) << "triangle " << k;  // counter-clockwise seen from above
    area += a / 2.0;
  }
  EXPECT_NEAR(area, 21.0 * 21.0, 1e-9);  // together they tile the grid once
  // cell (7, 3): first point of each of its triangles is its centre at its own height; the
  // others are corners at the mean height of the cells around them
  const std::size_t first = (3u * 21u + 7u) * 12u;
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(mesh.points[first + 3 * k], Eigen::Vector3d(7, 3, t->cell(7, 3)));
    for (std::size_t c = 1; c < 3; ++c) {
      const Eigen::Vector3d& p = mesh.points[first + 3 * k + c];
      const int i = static_cast<int>(std::lround(p.x() + 0.5));
      const int j = static_cast<int>(std::lround(p.y() + 0.5));
      EXPECT_DOUBLE_EQ(p.z(), t->corner(i, j));
      EXPECT_DOUBLE_EQ(std::abs(p.x() - 7.0), 0.5);
      EXPECT_DOUBLE_EQ(std::abs(p.y() - 3.0), 0.5);
    }
  }
  // the corner (8, 3) between x = 7 (height 0.8) and x = 8 (1.2): their mean
  EXPECT_DOUBLE_EQ(t->corner(8, 3), 1.0);
}

TEST(TerrainMesh, GridLinesRunAlongTheInnerCellEdgesJustAboveTheGround) {
  const auto t = ramp();
  for (const Kind kind : {Kind::Perspective, Kind::Top}) {
    const TerrainMesh mesh = buildTerrainMesh(*t, Rgba{0.5f, 0.5f, 0.5f, 1}, kind);
    ASSERT_EQ(mesh.gridLines.size(), 20u + 20u);
    for (const auto& line : mesh.gridLines) {
      ASSERT_EQ(line.size(), 22u);
      for (const Eigen::Vector3d& p : line) {
        const int i = static_cast<int>(std::lround(p.x() + 0.5));
        const int j = static_cast<int>(std::lround(p.y() + 0.5));
        const double ground = kind == Kind::Top ? 0.0 : t->corner(i, j);
        EXPECT_NEAR(p.z() - ground, 0.001, 1e-12);
      }
    }
    EXPECT_DOUBLE_EQ(mesh.gridLines[0][0].x(), 0.5);  // x = 0.5: between cells 0 and 1
    EXPECT_DOUBLE_EQ(mesh.gridLines[0][0].y(), -0.5);
    EXPECT_DOUBLE_EQ(mesh.gridLines[20][0].y(), 0.5);  // the first line along x
  }
}

TEST(TerrainMesh, TopDownIsFlatAndLevelGroundTakesTheFloorWithAMeadowTint) {
  // a plateau: every cell at the same height, so nothing slopes and nothing is higher
  Grid<double> elevation(3, 2, 2.0);
  const auto t = makeSceneTerrain(elevation, 1.0);
  ASSERT_NE(t, nullptr);
  const Rgba floor{0.5f, 0.5f, 0.5f, 1};
  for (const Kind kind : {Kind::Perspective, Kind::Top}) {
    const TerrainMesh mesh = buildTerrainMesh(*t, floor, kind);
    for (std::size_t i = 0; i < mesh.points.size(); ++i) {
      EXPECT_DOUBLE_EQ(mesh.points[i].z(), kind == Kind::Top ? 0.0 : 2.0);
      // 65 % floor, 35 % meadow (0.72, 0.80, 0.64), lit as flat ground (factor 1)
      EXPECT_NEAR(mesh.colors[i].r, 0.65 * 0.5 + 0.35 * 0.72, 1e-6);
      EXPECT_NEAR(mesh.colors[i].g, 0.65 * 0.5 + 0.35 * 0.80, 1e-6);
      EXPECT_NEAR(mesh.colors[i].b, 0.65 * 0.5 + 0.35 * 0.64, 1e-6);
      EXPECT_EQ(mesh.colors[i].a, 1.0f);
    }
  }
}

TEST(SceneTerrain, NormalsAreUnitAndLeanAwayFromTheRise) {
  const auto t = ramp();  // rises by 0.4 per cell to the east over x = 5..15
  const Eigen::Vector3d n = t->cellNormal(10, 10);
  EXPECT_NEAR(n.norm(), 1.0, 1e-12);
  EXPECT_NEAR(n.x(), -0.4 / std::sqrt(1.16), 1e-12);  // central difference: slope 0.4
  EXPECT_NEAR(n.y(), 0.0, 1e-12);
  EXPECT_EQ(t->cellNormal(1, 1), Eigen::Vector3d(0, 0, 1));  // flat ground
  const Eigen::Vector3d c = t->cornerNormal(10, 10);
  EXPECT_NEAR(c.x(), -0.4 / std::sqrt(1.16), 1e-12);
  EXPECT_NEAR(c.norm(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(t->minHeight, 0.0);
  EXPECT_DOUBLE_EQ(t->maxHeight, 4.0);
}

}  // namespace
}  // namespace fleet
