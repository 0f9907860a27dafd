#pragma once

// The coordination diagram as a picture (the report's figure 5): two robots' progress along
// their paths as axes, the collision region shaded, the chosen schedule as a curve.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "fleet/core/grid.hpp"
#include "fleet/render/image.hpp"
#include "fleet/render/text.hpp"

namespace fleet {

/// One 2-D coordination diagram (or the projection of an N-D one onto two robots' axes).
struct DiagramPlot {
  std::string title;   ///< e.g. `Jay vs Stella`
  std::string xLabel;  ///< e.g. `Stella: distance along path (cells)`
  std::string yLabel;  ///< e.g. `Jay: distance along path (cells)`
  double xMax = 1.0;   ///< axis length (the x robot's path length)
  double yMax = 1.0;   ///< axis length (the y robot's path length)
  /// Collision states on a raster: cell (i, j) covers x in [i, i+1)*xMax/width, y likewise.
  Grid<std::uint8_t> collision;
  std::vector<Eigen::Vector2d> schedule;  ///< the chosen path through the diagram, (x, y)
};

/// Draws one diagram: white plot area, light grid, collision region shaded red, schedule as
/// a thick blue curve from (0, 0) to (xMax, yMax), labelled axes with ticks, title on top.
Image plotDiagram(const DiagramPlot& plot, int width, int height, const TextPainter& text);

/// Tiles several diagrams (the pairwise projections for N > 2 robots) into one image, as
/// close to square as possible, each tile `tileSize` pixels square.
Image plotDiagrams(const std::vector<DiagramPlot>& plots, int tileSize, const TextPainter& text);

}  // namespace fleet
