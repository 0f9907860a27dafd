#pragma once

// Terrain in frames: the world's elevations as a height field in scene units (cells), the
// surface objects stand on, and its shaded mesh (GL-free, so tests can check it).

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "fleet/core/grid.hpp"
#include "fleet/render/scene.hpp"

namespace fleet {

/// Heights at cell centres in cells (elevation / cell size). The surface is, in each cell, a
/// fan of four triangles from the centre (the cell's own height) to its corners (the mean of
/// the up to four cells that share the corner); outside the grid it continues the border.
struct SceneTerrain {
  int width = 0;                ///< cells along x
  int height = 0;               ///< cells along y
  std::vector<double> heights;  ///< width * height, row y = 0 first
  double minHeight = 0.0;       ///< lowest cell
  double maxHeight = 0.0;       ///< highest cell

  /// Height of cell (x, y), the coordinates clamped into the grid.
  double cell(int x, int y) const;
  /// Height of the corner at (i - 0.5, j - 0.5), i in 0..width, j in 0..height.
  double corner(int i, int j) const;
  /// Height of the surface at (x, y) in cells.
  double surfaceAt(double x, double y) const;
  /// Upward unit normal of the surface at the centre of cell (x, y) or at corner (i, j).
  Eigen::Vector3d cellNormal(int x, int y) const;
  /// See cellNormal.
  Eigen::Vector3d cornerNormal(int i, int j) const;
};

/// The terrain of `elevation` (metres) with `cellSize` metres per cell; null when every cell
/// is at 0 (flat worlds draw the plain floor).
std::shared_ptr<const SceneTerrain> makeSceneTerrain(const Grid<double>& elevation,
                                                     double cellSize);

/// Triangles (three points each) with a colour per point, and the grid lines on them.
struct TerrainMesh {
  std::vector<Eigen::Vector3d> points;                  ///< 3 per triangle
  std::vector<Rgba> colors;                             ///< one per point
  std::vector<std::vector<Eigen::Vector3d>> gridLines;  ///< polylines along cell edges
};

/// The shaded mesh of `terrain` for a view. Perspective: the height field, Lambert-lit from
/// the south-west, with a gentle hypsometric tint of `floor`. Top-down: the same at z = 0,
/// hill-shaded from the north-west (slopes facing the light brighter, away darker). Flat
/// ground keeps about the floor colour.
TerrainMesh buildTerrainMesh(const SceneTerrain& terrain, const Rgba& floor,
                             SceneCamera::Kind kind);

}  // namespace fleet
