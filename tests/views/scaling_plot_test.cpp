#include "fleet/views/scaling_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace fleet {
namespace {

// the scaling table's shape: x real time falling with the robots, one run that timed out
LogLogPlot scalingPlot() {
  LogLogPlot plot;
  plot.title = "x real time against robots";
  plot.xLabel = "robots";
  plot.yLabel = "x real time";
  plot.series.push_back({"combined", {10, 30, 100, 300, 1000}, {101.3, 42.7, 12.5, 5.3, 1.6}, {}});
  plot.series.push_back({"none", {100, 1000}, {40.0, 8.0}, {true, false}});
  plot.references.push_back({1.0, "real time"});
  return plot;
}

const LogTick& tickAt(const std::vector<LogTick>& ticks, double value) {
  for (const LogTick& t : ticks)
    if (std::fabs(t.value - value) < 1e-9 * value) return t;
  ADD_FAILURE() << "no tick at " << value;
  return ticks.front();
}

TEST(ScalingPlot, DecadeTicksAreEquallySpacedAndValuesMapLogarithmically) {
  const TextPainter text;
  const LogLogLayout l = logLogLayout(scalingPlot(), 900, 600, text);
  // x: 10, 100 and 1000 one decade apart each; 100 halfway between 10 and 1000
  const double x10 = tickAt(l.xTicks, 10).pixel, x100 = tickAt(l.xTicks, 100).pixel;
  const double x1000 = tickAt(l.xTicks, 1000).pixel;
  EXPECT_NEAR(x100 - x10, x1000 - x100, 1e-9);
  EXPECT_GT(x100 - x10, 100.0);
  EXPECT_NEAR(l.x.pixel(100), (l.x.pixel(10) + l.x.pixel(1000)) / 2, 1e-9);
  EXPECT_NEAR(l.x.pixel(100), x100, 1e-9);
  // 30 is log10(3) = 0.477 of the way from 10 to 100, not 20/90 = 0.22
  EXPECT_NEAR((l.x.pixel(30) - x10) / (x100 - x10), std::log10(3.0), 1e-9);
  // y: up is more; decades 1, 10, 100 equally spaced
  const double y1 = tickAt(l.yTicks, 1).pixel, y10 = tickAt(l.yTicks, 10).pixel;
  const double y100 = tickAt(l.yTicks, 100).pixel;
  EXPECT_LT(y10, y1);
  EXPECT_NEAR(y1 - y10, y10 - y100, 1e-9);
  EXPECT_NEAR(l.y.pixel(std::sqrt(10.0)), (y1 + y10) / 2, 1e-9);
  // the minor ticks crowd towards the next decade
  EXPECT_GT(tickAt(l.xTicks, 20).pixel - x10,
            tickAt(l.xTicks, 90).pixel - tickAt(l.xTicks, 80).pixel);
  EXPECT_FALSE(tickAt(l.xTicks, 30).decade);
  EXPECT_TRUE(tickAt(l.xTicks, 100).decade);
}

TEST(ScalingPlot, DecadesAreLabelledAndTheAxesCoverEveryValue) {
  const TextPainter text;
  const LogLogLayout l = logLogLayout(scalingPlot(), 900, 600, text);
  EXPECT_EQ(tickAt(l.xTicks, 10).label, "10");
  EXPECT_EQ(tickAt(l.xTicks, 1000).label, "1000");
  EXPECT_EQ(tickAt(l.yTicks, 1).label, "1");
  EXPECT_EQ(tickAt(l.yTicks, 100).label, "100");
  EXPECT_EQ(tickAt(l.xTicks, 30).label, "");    // minor ticks between 2 and 5 are unlabelled
  EXPECT_EQ(tickAt(l.xTicks, 50).label, "50");  // two decades over 800 pixels: 2 and 5 too
  for (const LogTick& t : l.xTicks) {
    EXPECT_GE(t.pixel, l.left - 1e-9);
    EXPECT_LE(t.pixel, l.left + l.plotWidth + 1e-9);
  }
  // every point strictly inside the plot area (a margin beyond the extreme values)
  for (const LogLogSeries& s : scalingPlot().series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      EXPECT_GT(l.x.pixel(s.x[i]), l.left);
      EXPECT_LT(l.x.pixel(s.x[i]), l.left + l.plotWidth);
      EXPECT_GT(l.y.pixel(s.y[i]), l.top);
      EXPECT_LT(l.y.pixel(s.y[i]), l.top + l.plotHeight);
    }
  // decimals below 1
  LogLogPlot slow = scalingPlot();
  slow.series[0].y[4] = 0.04;
  const LogLogLayout ls = logLogLayout(slow, 900, 600, text);
  EXPECT_EQ(tickAt(ls.yTicks, 0.1).label, "0.1");
}

TEST(ScalingPlot, ANarrowRangeStillSpansADecadeWithLabels) {
  const TextPainter text;
  LogLogPlot plot;
  plot.series.push_back({"one", {3, 4}, {2.5, 2.6}, {}});
  const LogLogLayout l = logLogLayout(plot, 600, 400, text);
  EXPECT_GE(l.x.highLog - l.x.lowLog, 1.0);
  EXPECT_GE(l.y.highLog - l.y.lowLog, 1.0);
  int labelled = 0;
  for (const LogTick& t : l.yTicks) labelled += t.label.empty() ? 0 : 1;
  EXPECT_GE(labelled, 2);
}

bool near(const std::uint8_t* p, const Rgba& c, int tolerance) {
  return std::abs(p[0] - c.r * 255) <= tolerance && std::abs(p[1] - c.g * 255) <= tolerance &&
         std::abs(p[2] - c.b * 255) <= tolerance;
}

TEST(ScalingPlot, MarkersAreDrawnWhereTheLayoutPutsThePoints) {
  const TextPainter text;
  const LogLogPlot plot = scalingPlot();
  const Image image = plotLogLog(plot, 900, 600, text);
  ASSERT_EQ(image.width, 900);
  ASSERT_EQ(image.height, 600);
  const LogLogLayout l = logLogLayout(plot, 900, 600, text);
  const Rgba blue{0.12f, 0.47f, 0.71f, 1.0f}, orange{0.90f, 0.43f, 0.05f, 1.0f};
  auto at = [&](double x, double y) {
    return image.at(static_cast<int>(l.x.pixel(x)), static_cast<int>(l.y.pixel(y)));
  };
  EXPECT_TRUE(near(at(100, 12.5), blue, 8));
  EXPECT_TRUE(near(at(10, 101.3), blue, 8));
  EXPECT_TRUE(near(at(100, 40.0), orange, 8));  // the second series' filled square
  // the timed-out run is hollow: white inside, orange on its outline
  const std::uint8_t* centre = at(1000, 8.0);
  EXPECT_GT(centre[0], 240);
  EXPECT_GT(centre[2], 240);
  bool outlined = false;
  const int cx = static_cast<int>(l.x.pixel(1000)), cy = static_cast<int>(l.y.pixel(8.0));
  for (int dx = -12; dx <= 12; ++dx) outlined = outlined || near(image.at(cx + dx, cy), orange, 40);
  EXPECT_TRUE(outlined);
  // halfway along the line from 10 to 30 robots (a straight line in log-log)
  const double mx = std::sqrt(10.0 * 30.0), my = std::sqrt(101.3 * 42.7);
  EXPECT_TRUE(near(at(mx, my), blue, 40));
  // the same picture every time
  const Image again = plotLogLog(plot, 900, 600, text);
  EXPECT_EQ(image.rgba, again.rgba);
}

TEST(ScalingPlot, ValuesThatALogScaleCannotShowAreRejected) {
  const TextPainter text;
  LogLogPlot zero = scalingPlot();
  zero.series[1].y[0] = 0.0;
  try {
    logLogLayout(zero, 900, 600, text);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("series \"none\", point 1: y"), std::string::npos)
        << e.what();
  }
  LogLogPlot nan = scalingPlot();
  nan.series[0].x[2] = std::nan("");
  EXPECT_THROW(plotLogLog(nan, 900, 600, text), std::invalid_argument);
  LogLogPlot uneven = scalingPlot();
  uneven.series[0].y.pop_back();
  EXPECT_THROW(logLogLayout(uneven, 900, 600, text), std::invalid_argument);
  LogLogPlot reference = scalingPlot();
  reference.references[0].y = -1.0;
  EXPECT_THROW(logLogLayout(reference, 900, 600, text), std::invalid_argument);
}

}  // namespace
}  // namespace fleet
