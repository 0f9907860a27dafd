// The sweep plots, read back from their pixels: where the runs land, how the winner and the
// runs that may not win are marked.

#include "fleet/views/sweep_plot.hpp"
#include "support/pixel_colour.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace fleet {
namespace {

// the plots' colours as bytes (lround(v * 255))
constexpr Rgb kLine{26, 92, 199};         // eligible runs
constexpr Rgb kBest{217, 84, 26};         // the winner's ring / outline
constexpr Rgb kHatchBack{204, 204, 209};  // heat map: may not win
constexpr Rgb kLow{68, 1, 84};            // heat map: the lowest value
constexpr Rgb kHigh{253, 231, 37};        // heat map: the highest value

using testing::nearColour;

struct Found {
  int count = 0;
  double meanX = 0, meanY = 0;
};
// the pixels of colour `c` in columns [x0, x1)
Found find(const Image& image, Rgb c, int x0 = 0, int x1 = -1) {
  if (x1 < 0) x1 = image.width;
  Found f;
  for (int y = 0; y < image.height; ++y)
    for (int x = x0; x < x1; ++x)
      if (nearColour(image.at(x, y), c)) {
        ++f.count;
        f.meanX += x;
        f.meanY += y;
      }
  if (f.count > 0) {
    f.meanX /= f.count;
    f.meanY /= f.count;
  }
  return f;
}

const TextPainter& painter() {
  static const TextPainter text;
  return text;
}

SweepPlot line(std::vector<std::string> xs, std::vector<double> values, int best = -1) {
  SweepPlot p;
  p.title = "crossing: makespan";
  p.xLabel = "weights.turn";
  p.yLabel = "makespan";
  p.xValues = std::move(xs);
  p.values = std::move(values);
  p.eligible.assign(p.values.size(), true);
  p.best = best;
  return p;
}

TEST(SweepPlot, ALineHasTheRequestedSizeAndIsTheSameEveryTime) {
  const SweepPlot p = line({"0", "0.5", "1"}, {21, 20, 23}, 1);
  const Image a = plotSweepLine(p, 400, 300, painter());
  EXPECT_EQ(a.width, 400);
  EXPECT_EQ(a.height, 300);
  EXPECT_EQ(a.rgba, plotSweepLine(p, 400, 300, painter()).rgba);
  const Image tiny = plotSweepLine(p, 10, 10, painter());  // clamped to 64 x 64
  EXPECT_EQ(tiny.width, 64);
  EXPECT_EQ(tiny.height, 64);
}

TEST(SweepPlot, AHigherValueIsDrawnHigherAndALargerParameterFurtherRight) {
  // two runs: x = 0 (value 10) and x = 1 (value 30); the plot is split at its middle
  const Image image = plotSweepLine(line({"0", "1"}, {10, 30}), 400, 300, painter());
  const Found left = find(image, kLine, 0, 200);
  const Found right = find(image, kLine, 200, 400);
  ASSERT_GT(left.count, 20);
  ASSERT_GT(right.count, 20);
  EXPECT_GT(left.meanY, right.meanY + 50);  // rows grow downwards
  // reversed order of the values: the low run moves right
  const Image flipped = plotSweepLine(line({"1", "0"}, {10, 30}), 400, 300, painter());
  EXPECT_LT(find(flipped, kLine, 0, 200).meanY, find(flipped, kLine, 200, 400).meanY - 50);
}

TEST(SweepPlot, NumericValuesAreToScaleOthersEvenlySpaced) {
  // 0, 1, 10: the middle run sits near the left on a numeric axis, in the middle by name
  const auto middleDotX = [](const SweepPlot& p) {
    const Image image = plotSweepLine(p, 600, 300, painter());
    SweepPlot only = p;  // only the middle run eligible: its dot is the only kLine pixels
    only.eligible = {false, true, false};
    return find(plotSweepLine(only, 600, 300, painter()), kLine).meanX / image.width;
  };
  EXPECT_LT(middleDotX(line({"0", "1", "10"}, {5, 5, 5})), 0.3);
  EXPECT_NEAR(middleDotX(line({"a", "b", "c"}, {5, 5, 5})), 0.5, 0.1);
}

TEST(SweepPlot, OnlyTheWinnerIsRinged) {
  EXPECT_EQ(find(plotSweepLine(line({"0", "1"}, {3, 4}), 400, 300, painter()), kBest).count, 0);
  const Found ring = find(plotSweepLine(line({"0", "1"}, {3, 4}, 0), 400, 300, painter()), kBest);
  EXPECT_GT(ring.count, 10);
  EXPECT_LT(ring.meanX, 200);  // around the first run, on the left
}

TEST(SweepPlot, RunsThatMayNotWinAreNotDrawnAsEligible) {
  SweepPlot p = line({"0", "1"}, {3, 4});
  p.eligible = {false, false};
  EXPECT_EQ(find(plotSweepLine(p, 400, 300, painter()), kLine).count, 0);
  // no run at all (NaN): nothing drawn, no failure
  const Image empty =
      plotSweepLine(line({"0"}, {std::numeric_limits<double>::quiet_NaN()}), 400, 300, painter());
  EXPECT_EQ(find(empty, kLine).count, 0);
}

SweepPlot heat(std::vector<double> values, std::vector<bool> eligible, int best) {
  SweepPlot p;
  p.title = "crossing: makespan";
  p.xLabel = "sim.dt";
  p.yLabel = "coordination.wait_bound";
  p.valueLabel = "makespan";
  p.xValues = {"0.05", "0.1"};
  p.yValues = {"0", "0.5"};
  p.values = std::move(values);
  p.eligible = std::move(eligible);
  p.best = best;
  return p;
}

TEST(SweepPlot, AHeatMapColoursLowValuesDarkAndHighValuesYellow) {
  // values row-major, row 0 (wait_bound 0) at the bottom: low at bottom-left, high top-right
  const Image image =
      plotSweepHeatMap(heat({1, 2, 3, 4}, {true, true, true, true}, -1), 500, 400, painter());
  const Found low = find(image, kLow, 0, 380);  // the colour bar is right of x = 380
  const Found high = find(image, kHigh, 0, 380);
  ASSERT_GT(low.count, 500);
  ASSERT_GT(high.count, 500);
  EXPECT_LT(low.meanX, high.meanX);
  EXPECT_GT(low.meanY, high.meanY);
  EXPECT_EQ(find(image, kBest).count, 0);
  EXPECT_LT(find(image, kHatchBack).count, 200);  // a few anti-aliased label pixels at most
}

TEST(SweepPlot, AHeatMapOutlinesTheWinnerHatchesIneligibleRunsAndLeavesMissingOnesWhite) {
  const double missing = std::numeric_limits<double>::quiet_NaN();
  const Image with = plotSweepHeatMap(heat({1, 2, 3, missing}, {true, false, true, false}, 0), 500,
                                      400, painter());
  const Found outline = find(with, kBest);
  EXPECT_GT(outline.count, 100);
  const Image without = plotSweepHeatMap(heat({1, 2, 3, missing}, {true, false, true, false}, -1),
                                         500, 400, painter());
  const Found hatch = find(without, kHatchBack);
  EXPECT_GT(hatch.count, 500);  // the ineligible run (bottom-right)
  EXPECT_GT(hatch.meanX, outline.meanX);
  EXPECT_GT(hatch.meanY, find(without, kHigh, 0, 380).meanY);
  // the missing run (top-right) is white: the image has far more white than with it filled
  constexpr Rgb kWhite{255, 255, 255};
  const Image filled =
      plotSweepHeatMap(heat({1, 2, 3, 4}, {true, false, true, true}, -1), 500, 400, painter());
  EXPECT_GT(find(without, kWhite).count, find(filled, kWhite).count + 5000);
}

}  // namespace
}  // namespace fleet
