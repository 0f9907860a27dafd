#pragma once

// Plots of a parameter sweep: a metric against one parameter's values, or a heat map of a
// metric over two parameters with a colour bar. Plain CPU drawing with FreeType labels.

#include <string>
#include <vector>

#include "fleet/render/image.hpp"
#include "fleet/render/text.hpp"

namespace fleet {

/// A metric over one parameter (line plot) or two (heat map).
struct SweepPlot {
  std::string title;                 ///< e.g. `crossing: makespan`
  std::string xLabel;                ///< the first parameter's name
  std::string yLabel;                ///< line: the metric; heat map: the second parameter
  std::string valueLabel;            ///< heat map: the colour bar's label (the metric)
  std::vector<std::string> xValues;  ///< the first parameter's values, in order
  std::vector<std::string> yValues;  ///< heat map: the second parameter's values, in order
  /// line: one per x value; heat map: row-major, `values[y * xValues.size() + x]`; NaN where
  /// there is no run
  std::vector<double> values;
  /// per entry of `values`: the run may win (status ok, no robot-robot contact)
  std::vector<bool> eligible;
  int best = -1;  ///< index into `values` of the winner, or -1
};

/// Draws a line plot: the metric against the values (numeric values to scale, others evenly
/// spaced), eligible runs as filled dots joined by a line, the others as hollow grey
/// circles, the winner ringed; labelled axes with ticks, title on top.
Image plotSweepLine(const SweepPlot& plot, int width, int height, const TextPainter& text);

/// Draws a heat map: one cell per (x value, y value), coloured by the metric (dark blue low,
/// yellow high), runs that may not win hatched grey, missing runs white, the winner
/// outlined; labelled axes, a colour bar with ticks and the metric's name.
Image plotSweepHeatMap(const SweepPlot& plot, int width, int height, const TextPainter& text);

}  // namespace fleet
