#pragma once

// A log-log line plot, as the scaling benchmark draws × real time against robots: both axes
// logarithmic with decade ticks (labelled 0.1, 1, 10, ...) and unlabelled 2..9 minor ticks,
// one line with markers per series, horizontal reference lines, a legend. Plain CPU drawing
// with FreeType labels.

#include <string>
#include <vector>

#include "fleet/render/image.hpp"
#include "fleet/render/text.hpp"

namespace fleet {

/// One curve of a log-log plot (e.g. one coordination strategy).
struct LogLogSeries {
  std::string name;       ///< its legend entry
  std::vector<double> x;  ///< positive and finite, any order (the line joins them in x order)
  std::vector<double> y;  ///< positive and finite, one per x
  /// per point: a filled marker (true) or a hollow one (false, e.g. a run that timed out);
  /// empty: all filled
  std::vector<bool> filled;
};

/// A horizontal reference line across the plot, labelled at its right end.
struct LogLogReference {
  double y = 1.0;     ///< positive
  std::string label;  ///< e.g. `real time`
};

/// What plotLogLog draws.
struct LogLogPlot {
  std::string title;                        ///< on top
  std::string xLabel;                       ///< under the x axis
  std::string yLabel;                       ///< beside the y axis, rotated
  std::vector<LogLogSeries> series;         ///< drawn in order, coloured and shaped by index
  std::vector<LogLogReference> references;  ///< dashed grey lines
  std::string hollowMeaning = "hollow: timed out";  ///< legend entry when a marker is hollow
};

/// One logarithmic axis: 10^lowLog at pixel `low`, 10^highLog at pixel `high` (for the
/// y axis `low` is the bottom, the larger pixel row).
struct LogAxis {
  double lowLog = 0.0;   ///< log10 of the value at the axis' start
  double highLog = 1.0;  ///< log10 of the value at the axis' end
  double low = 0.0;      ///< pixel of the start
  double high = 1.0;     ///< pixel of the end
  /// The pixel (x for the horizontal axis, y for the vertical) of `value` > 0.
  double pixel(double value) const;
};

/// One tick of a logarithmic axis.
struct LogTick {
  double value = 0.0;   ///< e.g. 100
  std::string label;    ///< as drawn; empty for an unlabelled minor tick
  bool decade = false;  ///< a power of ten (long tick, darker grid line)
  double pixel = 0.0;   ///< x (horizontal axis) or y (vertical axis) in the image
};

/// Where plotLogLog puts the plot area and the ticks.
struct LogLogLayout {
  int left = 0;                 ///< plot area's left edge (pixels)
  int top = 0;                  ///< plot area's top edge
  int plotWidth = 1;            ///< plot area's width
  int plotHeight = 1;           ///< plot area's height
  LogAxis x;                    ///< bottom axis
  LogAxis y;                    ///< left axis
  std::vector<LogTick> xTicks;  ///< in increasing value
  std::vector<LogTick> yTicks;  ///< in increasing value
};

/// The layout plotLogLog draws `plot` with at `width` x `height`: each axis spans whole
/// decades around every value (and reference) with a small margin. Throws
/// std::invalid_argument naming the series and point if a value is not positive and finite
/// or a series' x and y differ in length.
LogLogLayout logLogLayout(const LogLogPlot& plot, int width, int height, const TextPainter& text);

/// Draws the plot: white plot area, grid lines at every tick (darker at decades), labelled
/// decade ticks (2 and 5 labelled too where a decade is wide), each series as a line through
/// its points in x order with a marker (circle, square, diamond, ... by index) at each,
/// references dashed, a legend in the corner the data leaves freest, title on top. Throws as
/// logLogLayout does.
Image plotLogLog(const LogLogPlot& plot, int width, int height, const TextPainter& text);

}  // namespace fleet
