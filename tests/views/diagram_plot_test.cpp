#include "fleet/views/diagram_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fleet {
namespace {

// A hand-made 20 x 20 diagram: a 6 x 6 collision block in the middle, [7, 13) on both axes,
// and a monotone schedule passing below and right of it.
DiagramPlot handMade() {
  DiagramPlot plot;
  plot.title = "Jay vs Stella";
  plot.xLabel = "Stella: time (s)";
  plot.yLabel = "Jay: time (s)";
  plot.xMax = 20;
  plot.yMax = 20;
  plot.collision = Grid<std::uint8_t>(20, 20, 0);
  for (int j = 7; j < 13; ++j) {
    for (int i = 7; i < 13; ++i) plot.collision.at(i, j) = 1;
  }
  plot.schedule = {{0, 0}, {14, 6}, {20, 20}};
  return plot;
}

bool isFrame(const std::uint8_t* p) {
  return p[0] < 110 && p[1] < 110 && p[2] < 110 && std::abs(p[0] - p[1]) < 12 &&
         std::abs(p[1] - p[2]) < 12;
}
bool isReddish(const std::uint8_t* p) {
  return p[0] > p[1] + 50 && p[0] > p[2] + 50;
}
bool isBluish(const std::uint8_t* p) {
  return p[2] > p[0] + 70 && p[2] > p[1] + 40;
}
bool isWhite(const std::uint8_t* p) {
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

// The plot area [left, right) x [top, bottom), found by walking out from the image centre to
// the dark frame drawn just outside it.
struct Area {
  int left = 0, right = 0, top = 0, bottom = 0;
};
Area findArea(const Image& image) {
  const int cx = image.width / 2;
  const int cy = image.height / 2;
  Area a;
  int x = cx;
  while (x > 0 && !isFrame(image.at(x, cy))) --x;
  a.left = x + 1;
  x = cx;
  while (x < image.width - 1 && !isFrame(image.at(x, cy))) ++x;
  a.right = x;
  int y = cy;
  while (y > 0 && !isFrame(image.at(cx, y))) --y;
  a.top = y + 1;
  y = cy;
  while (y < image.height - 1 && !isFrame(image.at(cx, y))) ++y;
  a.bottom = y;
  return a;
}

const std::uint8_t* pixelAt(const Image& image, const Area& a, double x, double y) {
  const int px = static_cast<int>(std::floor(a.left + x / 20.0 * (a.right - a.left)));
  const int py = static_cast<int>(std::floor(a.bottom - y / 20.0 * (a.bottom - a.top)));
  return image.at(px, py);
}

TEST(DiagramPlot, HandMadeRegionAndSchedule) {
  const TextPainter text;
  const Image image = plotDiagram(handMade(), 800, 800, text);
  ASSERT_EQ(image.width, 800);
  ASSERT_EQ(image.height, 800);
  const Area a = findArea(image);
  // margins for labels on the left and at the bottom, a sizeable plot area
  EXPECT_GT(a.left, 40);
  EXPECT_LT(a.right, 800);
  EXPECT_GT(a.top, 10);
  EXPECT_LT(a.bottom, 760);
  EXPECT_GT(a.right - a.left, 500);
  EXPECT_GT(a.bottom - a.top, 500);

  EXPECT_TRUE(isReddish(pixelAt(image, a, 9.5, 10.5)));    // the block's centre
  EXPECT_TRUE(isReddish(pixelAt(image, a, 7.8, 12.2)));    // inside the block, near a corner
  EXPECT_TRUE(isBluish(pixelAt(image, a, 7.0, 3.0)));      // the middle of the first leg
  EXPECT_TRUE(isBluish(pixelAt(image, a, 17.0, 13.0)));    // the middle of the second leg
  EXPECT_TRUE(isBluish(pixelAt(image, a, 0.0, 0.0)));      // start dot
  EXPECT_TRUE(isBluish(pixelAt(image, a, 19.99, 19.99)));  // end dot
  EXPECT_TRUE(isWhite(pixelAt(image, a, 17.5, 2.5)));      // empty plot area
  EXPECT_TRUE(isWhite(pixelAt(image, a, 11.5, 17.5)));
  // y up: the block is not mirrored into the lower half
  EXPECT_FALSE(isReddish(pixelAt(image, a, 10.0, 3.0)));
  EXPECT_TRUE(isWhite(image.at(799, 400)));  // right margin
}

TEST(DiagramPlot, LabelsAndTicksAreDrawnInTheMargins) {
  const TextPainter text;
  DiagramPlot bare = handMade();
  bare.title.clear();
  bare.xLabel.clear();
  bare.yLabel.clear();
  const Image labelled = plotDiagram(handMade(), 600, 600, text);
  const Image plain = plotDiagram(bare, 600, 600, text);
  const Area a = findArea(labelled);
  // ink above the plot (the title) and below the tick numbers (the x label)
  int titleInk = 0;
  for (int y = 0; y < a.top - 2; ++y) {
    for (int x = a.left; x < a.right; ++x) titleInk += labelled.at(x, y)[0] < 128;
  }
  EXPECT_GT(titleInk, 30);
  int darkPlain = 0, darkLabelled = 0;
  for (std::size_t i = 0; i < plain.rgba.size(); i += 4) darkPlain += plain.rgba[i] < 128;
  for (std::size_t i = 0; i < labelled.rgba.size(); i += 4) darkLabelled += labelled.rgba[i] < 128;
  EXPECT_GT(darkLabelled, darkPlain + 100);
  // tick numbers exist even without labels: ink left of the frame
  const Area b = findArea(plain);
  int tickInk = 0;
  for (int y = b.top; y < b.bottom; ++y) {
    for (int x = 0; x < b.left - 3; ++x) tickInk += plain.at(x, y)[0] < 128;
  }
  EXPECT_GT(tickInk, 30);
}

TEST(DiagramPlot, AxesInSecondsWithCellsAsTheSecondaryScale) {
  const TextPainter text;
  DiagramPlot plot = handMade();  // 20 s on both axes
  const DiagramLayout bare = diagramLayout(plot, 600, 600, text);
  EXPECT_TRUE(bare.xSecondary.empty());
  EXPECT_TRUE(bare.ySecondary.empty());
  plot.xSecondaryScale = std::sqrt(2.0);  // cells per second
  plot.ySecondaryScale = 2.0;
  plot.xSecondaryLabel = "Stella: cells";
  plot.ySecondaryLabel = "Jay: cells";
  const DiagramLayout l = diagramLayout(plot, 600, 600, text);
  // primary ticks: seconds from 0 to 20, at their place on the plot
  ASSERT_GE(l.x.size(), 3u);
  EXPECT_EQ(l.x.front().value, 0.0);
  EXPECT_NEAR(l.x.back().value, 20.0, 1e-9);
  EXPECT_EQ(l.x.back().label, "20");
  EXPECT_NEAR(l.x.back().pixel, l.left + l.plotWidth, 1e-9);
  EXPECT_NEAR(l.y.back().pixel, l.top, 1e-9);
  // secondary: cells, up to 20 sqrt(2) = 28.3 and 40, placed where that distance is walked
  ASSERT_GE(l.xSecondary.size(), 3u);
  EXPECT_LE(l.xSecondary.back().value, 20 * std::sqrt(2.0) + 1e-9);
  EXPECT_GT(l.xSecondary.back().value, 20.0);
  for (const DiagramTick& t : l.xSecondary)
    EXPECT_NEAR(t.pixel, l.left + t.value / std::sqrt(2.0) / 20.0 * l.plotWidth, 1e-9) << t.label;
  EXPECT_NEAR(l.ySecondary.back().value, 40.0, 1e-9);
  EXPECT_EQ(l.ySecondary.back().label, "40");
  EXPECT_NEAR(l.ySecondary.back().pixel, l.top, 1e-9);
  // room above and to the right for them
  EXPECT_GT(l.top, bare.top);
  EXPECT_LT(l.plotWidth, bare.plotWidth);
  // and they are drawn: ink right of the plot area that the bare plot does not have
  const Image with = plotDiagram(plot, 600, 600, text);
  const Image without = plotDiagram(handMade(), 600, 600, text);
  const auto inkRightOf = [](const Image& image, const DiagramLayout& at) {
    int ink = 0;
    for (int y = at.top; y < at.top + at.plotHeight; ++y)
      for (int x = at.left + at.plotWidth + 4; x < image.width; ++x) ink += image.at(x, y)[0] < 128;
    return ink;
  };
  EXPECT_GT(inkRightOf(with, l), inkRightOf(without, bare) + 30);
}

TEST(DiagramPlot, Deterministic) {
  const TextPainter text;
  EXPECT_EQ(plotDiagram(handMade(), 400, 300, text).rgba,
            plotDiagram(handMade(), 400, 300, text).rgba);
}

TEST(DiagramPlot, DegenerateInputsDoNotCrash) {
  const TextPainter text;
  DiagramPlot empty;
  const Image a = plotDiagram(empty, 200, 200, text);
  EXPECT_EQ(a.width, 200);
  DiagramPlot odd = handMade();
  odd.xMax = 0;
  odd.schedule = {{5, 5}};
  odd.collision = Grid<std::uint8_t>(3, 1, 1);
  const Image b = plotDiagram(odd, 64, 48, text);
  EXPECT_EQ(b.width, 64);
  EXPECT_EQ(b.height, 48);
  const Image c = plotDiagram(handMade(), 1, 1, text);
  EXPECT_EQ(c.width, 1);
}

TEST(DiagramPlots, TilesInANearSquareGrid) {
  const TextPainter text;
  const std::vector<DiagramPlot> three(3, handMade());
  const Image tiled = plotDiagrams(three, 200, text);
  EXPECT_EQ(tiled.width, 400);
  EXPECT_EQ(tiled.height, 400);
  // each tile is the single plot; the fourth stays white
  const Image single = plotDiagram(handMade(), 200, 200, text);
  for (int y = 0; y < 200; ++y) {
    for (int x = 0; x < 200; ++x) {
      ASSERT_EQ(*reinterpret_cast<const std::uint32_t*>(tiled.at(200 + x, y)),
                *reinterpret_cast<const std::uint32_t*>(single.at(x, y)));
      ASSERT_TRUE(isWhite(tiled.at(200 + x, 200 + y)));
    }
  }
  EXPECT_EQ(plotDiagrams(std::vector<DiagramPlot>(1, handMade()), 150, text).width, 150);
  const Image five = plotDiagrams(std::vector<DiagramPlot>(5, handMade()), 100, text);
  EXPECT_EQ(five.width, 300);
  EXPECT_EQ(five.height, 200);
  EXPECT_EQ(plotDiagrams({}, 120, text).width, 120);
}

// not a check: writes /tmp/fleet_plot_800.png, /tmp/fleet_plots_256.png and
// /tmp/fleet_hud_{800,256}.png to look at; run with --gtest_also_run_disabled_tests
TEST(DiagramPlot, DISABLED_WritesPngsForEyeballing) {
  const TextPainter text;
  writePng(plotDiagram(handMade(), 800, 800, text), "/tmp/fleet_plot_800.png");
  DiagramPlot jay = handMade();
  jay.title = "Jay vs Stella";
  std::vector<DiagramPlot> three(3, jay);
  three[1].title = "Jay vs Kim";
  three[2].title = "Stella vs Kim";
  writePng(plotDiagrams(three, 256, text), "/tmp/fleet_plots_256.png");
  for (const int size : {800, 256}) {
    Image frame = Image::filled(size, size, 200, 205, 210);
    drawHud(frame,
            {"crossing_obstacles",
             "t = 12.3 s  \xC3\x97"
             "1.0  \xCE\x94t = 1/60",
             "Jay: moving \xE2\x86\x92 (20, 20)", "Stella: halted", "Kim: replanning"},
            text);
    writePng(frame, "/tmp/fleet_hud_" + std::to_string(size) + ".png");
  }
}

}  // namespace
}  // namespace fleet
