#include "fleet/render/terrain.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace fleet {
namespace {

constexpr double kGridLineLift = 0.001;  // as the flat floor's lines
const Eigen::Vector3d kTopLight = Eigen::Vector3d(-1.0, 1.0, std::sqrt(2.0)).normalized();
const Eigen::Vector3d kPerspectiveLight = Eigen::Vector3d(-0.5, -0.8, 1.0).normalized();
const Rgba kLowTint{0.72f, 0.80f, 0.64f, 1};   // meadow green
const Rgba kHighTint{0.80f, 0.68f, 0.52f, 1};  // earth brown

float mix(float a, float b, double t) {
  return static_cast<float>(a + (b - a) * t);
}

Eigen::Vector3d normalFromSlopes(double dzdx, double dzdy) {
  return Eigen::Vector3d(-dzdx, -dzdy, 1.0).normalized();
}

// Lambert shade relative to flat ground (1 on the flat), with ambient light, times the tint.
Rgba shade(const SceneTerrain& t, const Rgba& floor, double z, const Eigen::Vector3d& normal,
           const Eigen::Vector3d& light) {
  const double range = t.maxHeight - t.minHeight;
  const double level = range > 0 ? (z - t.minHeight) / range : 0.0;
  auto tinted = [&](float f, float low, float high) {
    return mix(mix(f, low, 0.35), high, 0.75 * level);  // meadow at the foot, earth higher up
  };
  const Rgba tint{tinted(floor.r, kLowTint.r, kHighTint.r),
                  tinted(floor.g, kLowTint.g, kHighTint.g),
                  tinted(floor.b, kLowTint.b, kHighTint.b), 1};
  const double lit = std::max(0.0, normal.dot(light)) / light.z();
  const double factor = std::clamp(0.3 + 0.7 * lit, 0.3, 1.08);
  auto channel = [&](float c) { return static_cast<float>(std::min(1.0, c * factor)); };
  return Rgba{channel(tint.r), channel(tint.g), channel(tint.b), 1};
}

}  // namespace

double SceneTerrain::cell(int x, int y) const {
  x = std::clamp(x, 0, width - 1);
  y = std::clamp(y, 0, height - 1);
  return heights[static_cast<std::size_t>(y) * width + x];
}

double SceneTerrain::corner(int i, int j) const {
  return (cell(i - 1, j - 1) + cell(i, j - 1) + cell(i - 1, j) + cell(i, j)) / 4.0;
}

double SceneTerrain::surfaceAt(double x, double y) const {
  x = std::clamp(x, -0.5, width - 0.5);
  y = std::clamp(y, -0.5, height - 0.5);
  const int cx = std::clamp(static_cast<int>(std::lround(x)), 0, width - 1);
  const int cy = std::clamp(static_cast<int>(std::lround(y)), 0, height - 1);
  const double u = x - cx;  // in [-0.5, 0.5]
  const double v = y - cy;
  const double centre = cell(cx, cy);
  // the fan triangle holding (u, v): centre, and the two corners of the nearest edge
  double a, b, s, r;  // corner heights, and barycentric weights along/across the edge
  if (std::abs(u) >= std::abs(v)) {
    const int i = u >= 0 ? cx + 1 : cx;
    a = corner(i, cy);
    b = corner(i, cy + 1);
    r = std::abs(u) * 2.0;                            // 0 at the centre, 1 on the edge
    s = r > 0 ? (v / std::abs(u) + 1.0) / 2.0 : 0.5;  // 0 at corner a, 1 at corner b
  } else {
    const int j = v >= 0 ? cy + 1 : cy;
    a = corner(cx, j);
    b = corner(cx + 1, j);
    r = std::abs(v) * 2.0;
    s = r > 0 ? (u / std::abs(v) + 1.0) / 2.0 : 0.5;
  }
  return centre * (1.0 - r) + r * (a * (1.0 - s) + b * s);
}

Eigen::Vector3d SceneTerrain::cellNormal(int x, int y) const {
  const double dx = (cell(x + 1, y) - cell(x - 1, y)) / 2.0;
  const double dy = (cell(x, y + 1) - cell(x, y - 1)) / 2.0;
  return normalFromSlopes(dx, dy);
}

Eigen::Vector3d SceneTerrain::cornerNormal(int i, int j) const {
  const double dx = (cell(i, j - 1) + cell(i, j) - cell(i - 1, j - 1) - cell(i - 1, j)) / 2.0;
  const double dy = (cell(i - 1, j) + cell(i, j) - cell(i - 1, j - 1) - cell(i, j - 1)) / 2.0;
  return normalFromSlopes(dx, dy);
}

std::shared_ptr<const SceneTerrain> makeSceneTerrain(const Grid<double>& elevation,
                                                     double cellSize) {
  if (elevation.size() == 0) return nullptr;
  bool flat = true;
  for (std::size_t i = 0; i < elevation.size(); ++i) flat = flat && elevation[i] == 0.0;
  if (flat) return nullptr;
  auto terrain = std::make_shared<SceneTerrain>();
  terrain->width = elevation.width();
  terrain->height = elevation.height();
  terrain->heights.resize(elevation.size());
  for (int y = 0; y < elevation.height(); ++y)
    for (int x = 0; x < elevation.width(); ++x)
      terrain->heights[static_cast<std::size_t>(y) * elevation.width() + x] =
          elevation.at(x, y) / cellSize;
  const auto [lo, hi] = std::minmax_element(terrain->heights.begin(), terrain->heights.end());
  terrain->minHeight = *lo;
  terrain->maxHeight = *hi;
  return terrain;
}

TerrainMesh buildTerrainMesh(const SceneTerrain& t, const Rgba& floor, SceneCamera::Kind kind) {
  const bool top = kind == SceneCamera::Kind::Top;
  const Eigen::Vector3d& light = top ? kTopLight : kPerspectiveLight;
  TerrainMesh mesh;
  mesh.points.reserve(static_cast<std::size_t>(t.width) * t.height * 12);
  mesh.colors.reserve(mesh.points.capacity());
  auto add = [&](double x, double y, double z, const Eigen::Vector3d& normal) {
    mesh.points.emplace_back(x, y, top ? 0.0 : z);
    mesh.colors.push_back(shade(t, floor, z, normal, light));
  };
  auto addCorner = [&](int i, int j) {
    add(i - 0.5, j - 0.5, t.corner(i, j), t.cornerNormal(i, j));
  };
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) {
      // corners counter-clockwise: (x, y), (x+1, y), (x+1, y+1), (x, y+1) in corner indices
      const int ci[4] = {x, x + 1, x + 1, x};
      const int cj[4] = {y, y, y + 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        add(x, y, t.cell(x, y), t.cellNormal(x, y));
        addCorner(ci[k], cj[k]);
        addCorner(ci[(k + 1) % 4], cj[(k + 1) % 4]);
      }
    }
  auto linePoint = [&](int i, int j) {
    return Eigen::Vector3d(i - 0.5, j - 0.5, (top ? 0.0 : t.corner(i, j)) + kGridLineLift);
  };
  for (int i = 1; i < t.width; ++i) {
    std::vector<Eigen::Vector3d> line;
    for (int j = 0; j <= t.height; ++j) line.push_back(linePoint(i, j));
    mesh.gridLines.push_back(std::move(line));
  }
  for (int j = 1; j < t.height; ++j) {
    std::vector<Eigen::Vector3d> line;
    for (int i = 0; i <= t.width; ++i) line.push_back(linePoint(i, j));
    mesh.gridLines.push_back(std::move(line));
  }
  return mesh;
}

}  // namespace fleet
