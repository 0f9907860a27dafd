// The plots' drawing helpers (src/render/plot_canvas.cpp) on small images: coverage-weighted
// blending, exact area coverage of rectangles, round-capped segments and rings by distance,
// tick steps of 1, 2 and 5 times a power of ten with their labels, and text turned upright.

#include "fleet/render/plot_canvas.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>

namespace fleet {
namespace {

constexpr Rgba kCanvasBlack{0.0f, 0.0f, 0.0f, 1.0f};

Image whiteCanvas(int width, int height) {
  return Image::filled(width, height, 255, 255, 255, 255);
}

// the red channel of (x, y): 255 untouched white, 0 wholly black
int canvasRed(const Image& image, int x, int y) {
  return image.at(x, y)[0];
}

TEST(PlotCanvas, BlendWeighsTheColourByCoverageAndIgnoresPixelsOutside) {
  Image image = whiteCanvas(3, 2);
  plot::blend(image, 0, 0, kCanvasBlack, 1.0f);
  plot::blend(image, 1, 0, kCanvasBlack, 0.5f);
  plot::blend(image, 2, 0, Rgba{0, 0, 0, 0.5f}, 0.5f);  // opacity times coverage: 0.25
  plot::blend(image, 0, 1, kCanvasBlack, 0.0f);
  for (const auto& [x, y] : {std::pair{-1, 0}, {3, 0}, {0, -1}, {0, 2}})
    plot::blend(image, x, y, kCanvasBlack, 1.0f);  // outside: nothing, no crash
  EXPECT_EQ(canvasRed(image, 0, 0), 0);
  EXPECT_EQ(canvasRed(image, 1, 0), 128);  // 255 * 0.5 rounded
  EXPECT_EQ(canvasRed(image, 2, 0), 191);  // 255 * 0.75 rounded
  EXPECT_EQ(canvasRed(image, 0, 1), 255);
  EXPECT_EQ(image.at(1, 0)[3], 255);  // an opaque background stays opaque
}

TEST(PlotCanvas, OverlapIsThePartOfThePixelSpanInsideTheInterval) {
  EXPECT_DOUBLE_EQ(plot::overlap(2, 2.25, 2.75), 0.5);
  EXPECT_DOUBLE_EQ(plot::overlap(2, 1.0, 5.0), 1.0);
  EXPECT_DOUBLE_EQ(plot::overlap(2, 2.5, 10.0), 0.5);
  EXPECT_DOUBLE_EQ(plot::overlap(2, 0.0, 2.25), 0.25);
  EXPECT_DOUBLE_EQ(plot::overlap(2, 3.0, 4.0), 0.0);  // touching is not overlapping
  EXPECT_DOUBLE_EQ(plot::overlap(2, 5.0, 1.0), 0.0);  // an empty interval
}

TEST(PlotCanvas, FillRectCoversEachPixelByTheAreaInside) {
  Image image = whiteCanvas(6, 4);
  plot::fillRect(image, 1.5, 1.0, 3.5, 2.5, kCanvasBlack);
  EXPECT_EQ(canvasRed(image, 0, 1), 255);
  EXPECT_EQ(canvasRed(image, 1, 1), 128);  // half of the pixel
  EXPECT_EQ(canvasRed(image, 2, 1), 0);
  EXPECT_EQ(canvasRed(image, 3, 1), 128);
  EXPECT_EQ(canvasRed(image, 4, 1), 255);
  EXPECT_EQ(canvasRed(image, 2, 2), 128);  // the bottom row half inside
  EXPECT_EQ(canvasRed(image, 1, 2), 191);  // a quarter
  EXPECT_EQ(canvasRed(image, 2, 0), 255);
  EXPECT_EQ(canvasRed(image, 2, 3), 255);
  // clipped to the image, whatever the rectangle
  plot::fillRect(image, -10, -10, 100, 100, Rgba{0, 0, 0, 0.5f});
  EXPECT_EQ(canvasRed(image, 5, 3), 128);
  EXPECT_EQ(canvasRed(image, 0, 0), 128);
}

TEST(PlotCanvas, NiceStepsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(plot::niceStep(10.0, 5), 2.0);
  EXPECT_DOUBLE_EQ(plot::niceStep(7.0, 5), 2.0);  // 1.4 -> 2
  EXPECT_DOUBLE_EQ(plot::niceStep(1.0, 4), 0.5);  // 0.25 -> 0.5
  EXPECT_DOUBLE_EQ(plot::niceStep(100.0, 10), 10.0);
  EXPECT_DOUBLE_EQ(plot::niceStep(30.0, 10), 5.0);  // 3 -> 5
  EXPECT_DOUBLE_EQ(plot::niceStep(0.06, 3), 0.02);
  EXPECT_DOUBLE_EQ(plot::niceStep(3.0, 0), 5.0);  // at least one interval
  EXPECT_DOUBLE_EQ(plot::niceStep(0.0, 5), 1.0);  // nothing to span: a unit step
  EXPECT_DOUBLE_EQ(plot::niceStep(-4.0, 5), 1.0);
  EXPECT_DOUBLE_EQ(plot::niceStep(std::numeric_limits<double>::infinity(), 5), 1.0);
}

TEST(PlotCanvas, TickLabelsHaveTheDecimalsTheStepNeedsAndNoMinusZero) {
  EXPECT_EQ(plot::tickLabel(2.0, 2.0), "2");
  EXPECT_EQ(plot::tickLabel(1000.0, 500.0), "1000");
  EXPECT_EQ(plot::tickLabel(0.5, 0.5), "0.5");
  EXPECT_EQ(plot::tickLabel(0.25, 0.05), "0.25");
  EXPECT_EQ(plot::tickLabel(0.3, 0.1), "0.3");
  EXPECT_EQ(plot::tickLabel(-1e-13, 0.1), "0.0");  // rounding residue at zero
  EXPECT_EQ(plot::tickLabel(-0.2, 0.1), "-0.2");
}

TEST(PlotCanvas, TextMetricsScaleWithTheSize) {
  EXPECT_EQ(plot::textAscent(10), 10);      // ceil(9.3)
  EXPECT_EQ(plot::textLineHeight(10), 12);  // ceil(11.7)
  EXPECT_EQ(plot::textAscent(20), 19);      // ceil(18.6)
  EXPECT_EQ(plot::textLineHeight(20), 24);  // ceil(23.4)
}

TEST(PlotCanvas, ASegmentCoversByDistanceWithRoundCaps) {
  Image image = whiteCanvas(12, 10);
  plot::strokeSegment(image, 2.0, 5.5, 8.0, 5.5, 0.5, kCanvasBlack);
  for (int x = 2; x < 8; ++x) {
    EXPECT_EQ(canvasRed(image, x, 5), 0) << x;    // centre on the line
    EXPECT_EQ(canvasRed(image, x, 4), 255) << x;  // a pixel away: outside the half width
    EXPECT_EQ(canvasRed(image, x, 6), 255) << x;
  }
  EXPECT_EQ(canvasRed(image, 1, 5), 128);  // half a pixel beyond the end: the cap's edge
  EXPECT_EQ(canvasRed(image, 8, 5), 128);
  EXPECT_EQ(canvasRed(image, 0, 5), 255);
  Image dot = whiteCanvas(12, 10);
  plot::strokeSegment(dot, 5.5, 5.5, 5.5, 5.5, 1.0, kCanvasBlack);
  EXPECT_EQ(canvasRed(dot, 5, 5), 0);    // the centre
  EXPECT_EQ(canvasRed(dot, 6, 5), 128);  // 1 away: on the edge of the half width 1
  EXPECT_EQ(canvasRed(dot, 7, 5), 255);  // 2 away
  EXPECT_EQ(canvasRed(dot, 6, 6), 233);  // sqrt(2) away: coverage 1.5 - sqrt(2) = 0.086
}

TEST(PlotCanvas, ARingCoversByDistanceFromTheCircle) {
  Image image = whiteCanvas(22, 22);
  plot::ring(image, 10.5, 10.5, 5.0, 0.5, kCanvasBlack);
  EXPECT_EQ(canvasRed(image, 15, 10), 0);  // on the circle
  EXPECT_EQ(canvasRed(image, 5, 10), 0);
  EXPECT_EQ(canvasRed(image, 10, 15), 0);
  EXPECT_EQ(canvasRed(image, 10, 10), 255);  // the centre stays empty
  EXPECT_EQ(canvasRed(image, 13, 10), 255);  // 2 inside the circle
  EXPECT_EQ(canvasRed(image, 17, 10), 255);  // 2 outside
}

TEST(PlotCanvas, VerticalTextReadsUpwardsBesideTheLeftEdgeCentredOnTheMiddle) {
  const TextPainter text;
  const int size = 14;
  const std::string s = "W......";  // ink heavy at the start: it ends up at the bottom
  Image image = whiteCanvas(60, 120);
  const int x = 20, cy = 60;
  plot::drawVertical(image, s, x, cy, size, text, kCanvasBlack);
  int minX = 60, maxX = -1, minY = 120, maxY = -1;
  long long inkY = 0, ink = 0;
  for (int y = 0; y < 120; ++y)
    for (int px = 0; px < 60; ++px) {
      const int darkness = 255 - canvasRed(image, px, y);
      if (darkness == 0) continue;
      minX = std::min(minX, px);
      maxX = std::max(maxX, px);
      minY = std::min(minY, y);
      maxY = std::max(maxY, y);
      inkY += static_cast<long long>(darkness) * y;
      ink += darkness;
    }
  ASSERT_GT(ink, 0);
  const int w = text.measure(s, size) + 2;
  EXPECT_GE(minX, x);
  EXPECT_LE(maxX, x + plot::textLineHeight(size));
  EXPECT_GE(minY, cy + w / 2 - w);
  EXPECT_LE(maxY, cy + w / 2 - 1);
  EXPECT_GT(maxY - minY, maxX - minX);             // taller than wide: turned
  EXPECT_GT(static_cast<double>(inkY) / ink, cy);  // the first letter below the middle
}

}  // namespace
}  // namespace fleet
