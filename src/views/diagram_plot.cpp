#include "fleet/views/diagram_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "fleet/render/plot_canvas.hpp"

namespace fleet {

namespace {

using plot::blend;
using plot::fillRect;
using plot::niceStep;
using plot::overlap;
using plot::textAscent;
using plot::textLineHeight;
using plot::tickLabel;
using plot::ticksBetween;

using plot::kFrame;
using plot::kGrid;
using plot::kInk;
using plot::kLegendBox;
using plot::kLegendEdge;
const Rgba kCollision{0.851f, 0.325f, 0.310f, 0.55f};  // #d9534f
const Rgba kCollisionEdge{0.72f, 0.20f, 0.19f, 0.85f};
const Rgba kSchedule{0.10f, 0.36f, 0.78f, 1.0f};

// A float coverage layer, blended once so overlapping shapes don't darken each other.
struct Mask {
  int width = 0;
  int height = 0;
  std::vector<float> value;
  Mask(int w, int h) : width(w), height(h), value(static_cast<std::size_t>(w) * h, 0.0f) {}
  float& at(int x, int y) { return value[static_cast<std::size_t>(y) * width + x]; }
  void apply(Image& image, const Rgba& color) const {
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const float v = value[static_cast<std::size_t>(y) * width + x];
        if (v > 0.0f) blend(image, x, y, color, std::min(v, 1.0f));
      }
    }
  }
};

// A thick anti-aliased segment with round caps into the mask (the most coverage wins).
void strokeSegment(Mask& mask, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   double halfWidth) {
  plot::forSegmentCoverage(a.x(), a.y(), b.x(), b.y(), halfWidth,
                           [&mask](int x, int y, float coverage) {
                             if (x < 0 || y < 0 || x >= mask.width || y >= mask.height) return;
                             mask.at(x, y) = std::max(mask.at(x, y), coverage);
                           });
}

// Font sizes and spacings of a diagram drawn in an image whose smaller side is `s` pixels.
struct DiagramMetrics {
  int titleSize, labelSize, tickSize, pad, gap, tickLen, frame;
  explicit DiagramMetrics(int s)
      : titleSize(std::max(11, s / 30)),
        labelSize(std::max(11, s / 42)),
        tickSize(std::max(10, s / 50)),
        pad(std::max(4, s / 50)),
        gap(std::max(3, s / 130)),
        tickLen(std::max(3, s / 130)),
        frame(std::max(1, s / 400)) {}
};

}  // namespace

DiagramLayout diagramLayout(const DiagramPlot& plot, int width, int height,
                            const TextPainter& text) {
  width = std::max(1, width);
  height = std::max(1, height);
  const DiagramMetrics m(std::min(width, height));
  const double xMax = plot.xMax > 0 ? plot.xMax : 1.0;
  const double yMax = plot.yMax > 0 ? plot.yMax : 1.0;
  const bool xSecondary = plot.xSecondaryScale > 0.0;
  const bool ySecondary = plot.ySecondaryScale > 0.0;
  DiagramLayout out;
  // vertical layout first: the y ticks depend on the plot height, the left margin on them
  int top = m.pad + (plot.title.empty() ? textLineHeight(m.tickSize) / 2
                                        : textLineHeight(m.titleSize) + m.gap);
  if (xSecondary)
    top += (plot.xSecondaryLabel.empty() ? 0 : textLineHeight(m.labelSize) + m.gap) +
           textLineHeight(m.tickSize) + m.gap + m.tickLen;
  const int bottom = m.tickLen + m.gap + textLineHeight(m.tickSize) +
                     (plot.xLabel.empty() ? 0 : m.gap + textLineHeight(m.labelSize)) + m.pad;
  const int plotH = std::max(1, height - top - bottom);
  const int yCount = std::clamp(plotH / (m.tickSize * 3), 2, 10);
  const double yStep = niceStep(yMax, yCount);
  int yTickWidth = 0;
  for (const double v : ticksBetween(0.0, yMax, yStep))
    yTickWidth = std::max(yTickWidth, text.measure(tickLabel(v, yStep), m.tickSize));
  const int left = m.pad + (plot.yLabel.empty() ? 0 : textLineHeight(m.labelSize) + m.gap) +
                   yTickWidth + m.gap + m.tickLen;
  const double y2Max = yMax * plot.ySecondaryScale;
  const double y2Step = ySecondary ? niceStep(y2Max, yCount) : 1.0;
  int y2TickWidth = 0;
  if (ySecondary)
    for (const double v : ticksBetween(0.0, y2Max, y2Step))
      y2TickWidth = std::max(y2TickWidth, text.measure(tickLabel(v, y2Step), m.tickSize));
  const int provisionalW = std::max(1, width - left - m.pad);
  const int xCount = std::clamp(provisionalW / (m.tickSize * 4), 2, 10);
  const double xStep = niceStep(xMax, xCount);
  const std::vector<double> xTicks = ticksBetween(0.0, xMax, xStep);
  const int lastHalf = text.measure(tickLabel(xTicks.back(), xStep), m.tickSize) / 2;
  int right = std::max(m.pad, lastHalf + m.gap);
  if (ySecondary)
    right = std::max(
        right, m.pad + (plot.ySecondaryLabel.empty() ? 0 : textLineHeight(m.labelSize) + m.gap) +
                   y2TickWidth + m.gap + m.tickLen);
  const int plotW = std::max(1, width - left - right);
  out.left = left;
  out.top = top;
  out.plotWidth = plotW;
  out.plotHeight = plotH;
  const auto mapX = [&](double x) { return left + x / xMax * plotW; };
  const auto mapY = [&](double y) { return top + plotH - y / yMax * plotH; };
  for (const double v : xTicks) out.x.push_back({v, tickLabel(v, xStep), mapX(v)});
  for (const double v : ticksBetween(0.0, yMax, yStep))
    out.y.push_back({v, tickLabel(v, yStep), mapY(v)});
  if (xSecondary) {
    const double x2Max = xMax * plot.xSecondaryScale;
    const double x2Step = niceStep(x2Max, xCount);
    for (const double v : ticksBetween(0.0, x2Max, x2Step))
      out.xSecondary.push_back({v, tickLabel(v, x2Step), mapX(v / plot.xSecondaryScale)});
  }
  if (ySecondary)
    for (const double v : ticksBetween(0.0, y2Max, y2Step))
      out.ySecondary.push_back({v, tickLabel(v, y2Step), mapY(v / plot.ySecondaryScale)});
  return out;
}

Image plotDiagram(const DiagramPlot& plot, int width, int height, const TextPainter& text) {
  Image image = Image::filled(std::max(1, width), std::max(1, height), 255, 255, 255);
  width = image.width;
  height = image.height;
  const int s = std::min(width, height);
  const DiagramMetrics metrics(s);
  const int titleSize = metrics.titleSize;
  const int labelSize = metrics.labelSize;
  const int tickSize = metrics.tickSize;
  const int pad = metrics.pad;
  const int gap = metrics.gap;
  const int tickLen = metrics.tickLen;
  const int frame = metrics.frame;
  const double xMax = plot.xMax > 0 ? plot.xMax : 1.0;
  const double yMax = plot.yMax > 0 ? plot.yMax : 1.0;
  const DiagramLayout layout = diagramLayout(plot, width, height, text);
  const int left = layout.left;
  const int top = layout.top;
  const int plotW = layout.plotWidth;
  const int plotH = layout.plotHeight;

  auto mapX = [&](double x) { return left + x / xMax * plotW; };
  auto mapY = [&](double y) { return top + plotH - y / yMax * plotH; };

  // grid under everything, snapped to whole pixels so it stays crisp
  for (const DiagramTick& t : layout.x) {
    const int c = static_cast<int>(std::floor(t.pixel));
    if (c > left && c < left + plotW) fillRect(image, c, top, c + 1, top + plotH, kGrid);
  }
  for (const DiagramTick& t : layout.y) {
    const int r = static_cast<int>(std::floor(t.pixel));
    if (r > top && r < top + plotH) fillRect(image, left, r, left + plotW, r + 1, kGrid);
  }

  // collision region: area coverage of every raster cell, then one blend
  const Grid<std::uint8_t>& grid = plot.collision;
  Mask region(width, height);
  if (grid.width() > 0 && grid.height() > 0) {
    const double cw = static_cast<double>(plotW) / grid.width();
    const double ch = static_cast<double>(plotH) / grid.height();
    for (int j = 0; j < grid.height(); ++j) {
      for (int i = 0; i < grid.width(); ++i) {
        if (grid.at(i, j) == 0) continue;
        const double x0 = left + i * cw, x1 = left + (i + 1) * cw;
        const double y1 = top + plotH - j * ch, y0 = top + plotH - (j + 1) * ch;
        for (int py = static_cast<int>(std::floor(y0)); py < std::ceil(y1); ++py) {
          if (py < 0 || py >= height) continue;
          const double oy = overlap(py, y0, y1);
          for (int px = static_cast<int>(std::floor(x0)); px < std::ceil(x1); ++px) {
            if (px >= 0 && px < width)
              region.at(px, py) += static_cast<float>(oy * overlap(px, x0, x1));
          }
        }
      }
    }
    region.apply(image, kCollision);
    // a thin darker outline where a collision cell meets a free one
    const double e = std::max(1.0, s / 500.0);
    auto blocked = [&](int i, int j) { return grid.contains(i, j) && grid.at(i, j) != 0; };
    for (int j = 0; j < grid.height(); ++j) {
      for (int i = 0; i < grid.width(); ++i) {
        if (!blocked(i, j)) continue;
        const double x0 = left + i * cw, x1 = left + (i + 1) * cw;
        const double y1 = top + plotH - j * ch, y0 = top + plotH - (j + 1) * ch;
        if (!blocked(i - 1, j)) fillRect(image, x0, y0, x0 + e, y1, kCollisionEdge);
        if (!blocked(i + 1, j)) fillRect(image, x1 - e, y0, x1, y1, kCollisionEdge);
        if (!blocked(i, j - 1)) fillRect(image, x0, y1 - e, x1, y1, kCollisionEdge);
        if (!blocked(i, j + 1)) fillRect(image, x0, y0, x1, y0 + e, kCollisionEdge);
      }
    }
  }

  // frame just outside the plot area, ticks and their numbers
  fillRect(image, left - frame, top - frame, left + plotW + frame, top, kFrame);
  fillRect(image, left - frame, top + plotH, left + plotW + frame, top + plotH + frame, kFrame);
  fillRect(image, left - frame, top, left, top + plotH, kFrame);
  fillRect(image, left + plotW, top, left + plotW + frame, top + plotH, kFrame);
  for (const DiagramTick& t : layout.x) {
    int c = static_cast<int>(std::floor(t.pixel));
    if (c <= left) c = left - frame;  // the 0 tick continues the frame line
    const int y0 = top + plotH + frame;
    fillRect(image, c, y0, c + frame, y0 + tickLen, kFrame);
    text.draw(image, t.label, c - text.measure(t.label, tickSize) / 2,
              y0 + tickLen + gap + textAscent(tickSize), tickSize, kInk);
  }
  for (const DiagramTick& t : layout.y) {
    int r = static_cast<int>(std::floor(t.pixel));
    if (r <= top) r = top - frame;  // the top tick continues the frame line
    const int x1 = left - frame;
    fillRect(image, x1 - tickLen, r, x1, r + frame, kFrame);
    text.draw(image, t.label, x1 - tickLen - gap - text.measure(t.label, tickSize),
              r + textAscent(tickSize) / 2, tickSize, kInk);
  }
  // secondary scales: outward ticks on the top and right edges
  for (const DiagramTick& t : layout.xSecondary) {
    int c = static_cast<int>(std::floor(t.pixel));
    if (c <= left) c = left - frame;
    const int y1 = top - frame;
    fillRect(image, c, y1 - tickLen, c + frame, y1, kFrame);
    text.draw(image, t.label, c - text.measure(t.label, tickSize) / 2,
              y1 - tickLen - gap - (textLineHeight(tickSize) - textAscent(tickSize)), tickSize,
              kInk);
  }
  int y2Width = 0;
  for (const DiagramTick& t : layout.ySecondary) {
    int r = static_cast<int>(std::floor(t.pixel));
    if (r <= top) r = top - frame;
    const int x0 = left + plotW + frame;
    fillRect(image, x0, r, x0 + tickLen, r + frame, kFrame);
    text.draw(image, t.label, x0 + tickLen + gap, r + textAscent(tickSize) / 2, tickSize, kInk);
    y2Width = std::max(y2Width, text.measure(t.label, tickSize));
  }

  // schedule: thick anti-aliased polyline with dots at both ends
  const double halfWidth = std::max(1.25, s / 400.0);
  Mask stroke(width, height);
  std::vector<Eigen::Vector2d> pts;
  for (const Eigen::Vector2d& p : plot.schedule) pts.emplace_back(mapX(p.x()), mapY(p.y()));
  for (std::size_t k = 1; k < pts.size(); ++k) strokeSegment(stroke, pts[k - 1], pts[k], halfWidth);
  if (!pts.empty()) {
    const double dot = 2.4 * halfWidth;
    strokeSegment(stroke, pts.front(), pts.front(), dot);
    strokeSegment(stroke, pts.back(), pts.back(), dot);
  }
  stroke.apply(image, kSchedule);

  // legend in the plot corner that hides the least of the region and the schedule
  const int legendSize = tickSize;
  const int lineH = static_cast<int>(std::lround(1.35 * legendSize));
  const int swatch = static_cast<int>(std::lround(1.6 * legendSize));
  const int inner = std::max(3, legendSize / 2);
  const int legendW =
      inner * 3 + swatch +
      std::max(text.measure("collision", legendSize), text.measure("schedule", legendSize));
  const int legendH = inner * 2 + 2 * lineH;
  const int off = std::max(4, s / 80);
  const std::array<std::pair<int, int>, 4> corners{{
      {left + off, top + off},                                      // top-left
      {left + plotW - off - legendW, top + off},                    // top-right
      {left + plotW - off - legendW, top + plotH - off - legendH},  // bottom-right
      {left + off, top + plotH - off - legendH},                    // bottom-left
  }};
  int lx = corners[0].first, ly = corners[0].second;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [cx, cy] : corners) {
    double cost = 0;
    for (int y = std::max(0, cy); y < std::min(height, cy + legendH); ++y) {
      for (int x = std::max(0, cx); x < std::min(width, cx + legendW); ++x) {
        cost += std::min(1.0f, region.at(x, y)) + 50.0 * stroke.at(x, y);
      }
    }
    if (cost < best) best = cost, lx = cx, ly = cy;
  }
  if (legendW < plotW && legendH < plotH) {
    fillRect(image, lx, ly, lx + legendW, ly + legendH, kLegendBox);
    fillRect(image, lx, ly, lx + legendW, ly + 1, kLegendEdge);
    fillRect(image, lx, ly + legendH - 1, lx + legendW, ly + legendH, kLegendEdge);
    fillRect(image, lx, ly, lx + 1, ly + legendH, kLegendEdge);
    fillRect(image, lx + legendW - 1, ly, lx + legendW, ly + legendH, kLegendEdge);
    const int sx = lx + inner;
    const int tx = sx + swatch + inner;
    const int row0 = ly + inner;
    const int row1 = row0 + lineH;
    const int boxH = std::max(4, legendSize * 2 / 3);
    fillRect(image, sx, row0 + (lineH - boxH) / 2.0, sx + swatch, row0 + (lineH + boxH) / 2.0,
             kCollision);
    Mask sample(width, height);
    strokeSegment(sample, {sx + halfWidth, row1 + lineH / 2.0},
                  {sx + swatch - halfWidth, row1 + lineH / 2.0}, halfWidth);
    sample.apply(image, kSchedule);
    const int base = (lineH + textAscent(legendSize)) / 2 - 1;
    text.draw(image, "collision", tx, row0 + base, legendSize, kInk);
    text.draw(image, "schedule", tx, row1 + base, legendSize, kInk);
  }

  // title, axis labels
  if (!plot.title.empty()) {
    const int tw = text.measure(plot.title, titleSize);
    text.draw(image, plot.title, left + (plotW - tw) / 2, pad + textAscent(titleSize), titleSize,
              kInk);
  }
  if (!plot.xLabel.empty()) {
    const int tw = text.measure(plot.xLabel, labelSize);
    const int base = top + plotH + frame + tickLen + gap + textLineHeight(tickSize) + gap +
                     textAscent(labelSize);
    text.draw(image, plot.xLabel, left + (plotW - tw) / 2, base, labelSize, kInk);
  }
  if (!plot.yLabel.empty()) {
    plot::drawVertical(image, plot.yLabel, pad, top + plotH / 2, labelSize, text, kInk);
  }
  if (!layout.xSecondary.empty() && !plot.xSecondaryLabel.empty()) {
    const int tw = text.measure(plot.xSecondaryLabel, labelSize);
    const int base = top - frame - tickLen - gap - textLineHeight(tickSize) - gap -
                     (textLineHeight(labelSize) - textAscent(labelSize));
    text.draw(image, plot.xSecondaryLabel, left + (plotW - tw) / 2, base, labelSize, kInk);
  }
  if (!layout.ySecondary.empty() && !plot.ySecondaryLabel.empty()) {
    plot::drawVertical(image, plot.ySecondaryLabel,
                       left + plotW + frame + tickLen + gap + y2Width + gap, top + plotH / 2,
                       labelSize, text, kInk);
  }
  return image;
}

Image plotDiagrams(const std::vector<DiagramPlot>& plots, int tileSize, const TextPainter& text) {
  tileSize = std::max(1, tileSize);
  if (plots.empty()) {
    Image image = Image::filled(tileSize, tileSize, 255, 255, 255);
    const int size = std::max(11, tileSize / 40);
    const std::string msg = "no coordination diagram";
    text.draw(image, msg, (tileSize - text.measure(msg, size)) / 2, tileSize / 2, size,
              Rgba{0.45f, 0.45f, 0.48f, 1.0f});
    return image;
  }
  // as square as possible: ceil(sqrt(n)) columns, each tile tileSize square; tiles carry their
  // own white margins, which form the gutters
  const int n = static_cast<int>(plots.size());
  int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  while (cols * cols < n) ++cols;
  const int rows = (n + cols - 1) / cols;
  Image image = Image::filled(cols * tileSize, rows * tileSize, 255, 255, 255);
  for (int k = 0; k < n; ++k) {
    const Image tile = plotDiagram(plots[static_cast<std::size_t>(k)], tileSize, tileSize, text);
    const int ox = (k % cols) * tileSize;
    const int oy = (k / cols) * tileSize;
    for (int y = 0; y < tileSize; ++y) {
      std::copy(tile.at(0, y), tile.at(0, y) + static_cast<std::size_t>(tileSize) * 4,
                image.at(ox, oy + y));
    }
  }
  return image;
}

}  // namespace fleet
