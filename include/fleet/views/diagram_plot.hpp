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
  std::string xLabel;  ///< e.g. `Stella: time along own path (s)`
  std::string yLabel;  ///< e.g. `Jay: time along own path (s)`
  double xMax = 1.0;   ///< axis length (e.g. the x robot's time to walk its path)
  double yMax = 1.0;   ///< axis length (e.g. the y robot's time to walk its path)
  /// Secondary scale on the top edge: its units per x unit (e.g. the robot's speed, for the
  /// distance in cells); 0 for none.
  double xSecondaryScale = 0.0;
  double ySecondaryScale = 0.0;  ///< the same for the right edge (y)
  std::string xSecondaryLabel;   ///< e.g. `Stella: cells`
  std::string ySecondaryLabel;   ///< e.g. `Jay: cells`
  /// Collision states on a raster: cell (i, j) covers x in [i, i+1)*xMax/width, y likewise.
  Grid<std::uint8_t> collision;
  std::vector<Eigen::Vector2d> schedule;  ///< the chosen path through the diagram, (x, y)
};

/// One tick of a diagram axis.
struct DiagramTick {
  double value = 0.0;  ///< in the axis' units
  std::string label;   ///< as drawn
  double pixel = 0.0;  ///< x (horizontal axes) or y (vertical axes) of the tick in the image
};

/// Where plotDiagram puts the plot area and the ticks of each axis.
struct DiagramLayout {
  int left = 0;                         ///< plot area's left edge (pixels)
  int top = 0;                          ///< plot area's top edge
  int plotWidth = 1;                    ///< plot area's width
  int plotHeight = 1;                   ///< plot area's height
  std::vector<DiagramTick> x;           ///< bottom axis
  std::vector<DiagramTick> y;           ///< left axis
  std::vector<DiagramTick> xSecondary;  ///< top edge (empty without a secondary scale)
  std::vector<DiagramTick> ySecondary;  ///< right edge (empty without a secondary scale)
};

/// The layout plotDiagram draws `plot` with at `width` x `height`.
DiagramLayout diagramLayout(const DiagramPlot& plot, int width, int height,
                            const TextPainter& text);

/// Draws one diagram: white plot area, light grid, collision region shaded red, schedule as
/// a thick blue curve from (0, 0) to (xMax, yMax), labelled axes with ticks (secondary scales
/// on the top and right edges when set), title on top.
Image plotDiagram(const DiagramPlot& plot, int width, int height, const TextPainter& text);

/// Tiles several diagrams (the pairwise projections for N > 2 robots) into one image, as
/// close to square as possible, each tile `tileSize` pixels square.
Image plotDiagrams(const std::vector<DiagramPlot>& plots, int tileSize, const TextPainter& text);

}  // namespace fleet
