#include "fleet/views/sweep_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "fleet/render/plot_canvas.hpp"

namespace fleet {
namespace {

using plot::blend;
using plot::drawVertical;
using plot::fillRect;
using plot::niceStep;
using plot::ring;
using plot::strokeSegment;
using plot::textAscent;
using plot::textLineHeight;
using plot::tickLabel;
using plot::ticksBetween;

using plot::kFrame;
using plot::kGrid;
using plot::kInk;
const Rgba kLine{0.10f, 0.36f, 0.78f, 1.0f};
const Rgba kIneligible{0.55f, 0.55f, 0.58f, 1.0f};
const Rgba kBest{0.85f, 0.33f, 0.10f, 1.0f};
const Rgba kHatchBack{0.80f, 0.80f, 0.82f, 1.0f};

bool asNumber(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size() && std::isfinite(v);
}

// the value range of the finite entries, widened when flat
std::pair<double, double> valueRange(const std::vector<double>& values, bool pad) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const double v : values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(lo)) return {0.0, 1.0};
  if (hi - lo < 1e-12 * std::max(1.0, std::fabs(hi))) {
    const double d = std::max(0.5, std::fabs(hi) * 0.05);
    return {lo - d, hi + d};
  }
  if (pad) {
    const double d = (hi - lo) * 0.06;
    return {lo - d, hi + d};
  }
  return {lo, hi};
}

// viridis-like: dark blue (0) -> teal -> green -> yellow (1)
Rgba colourMap(double t) {
  static const std::array<std::array<float, 3>, 5> stops{{{0.267f, 0.005f, 0.329f},
                                                          {0.231f, 0.322f, 0.545f},
                                                          {0.129f, 0.569f, 0.549f},
                                                          {0.369f, 0.788f, 0.384f},
                                                          {0.992f, 0.906f, 0.145f}}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const float f = static_cast<float>(t - i);
  const auto& a = stops[static_cast<std::size_t>(i)];
  const auto& b = stops[static_cast<std::size_t>(i + 1)];
  return {a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f, 1.0f};
}

struct Frame {  // the plot area in pixels
  int left, top, width, height;
};

void drawFrame(Image& image, const Frame& f, int t) {
  fillRect(image, f.left - t, f.top - t, f.left + f.width + t, f.top, kFrame);
  fillRect(image, f.left - t, f.top + f.height, f.left + f.width + t, f.top + f.height + t, kFrame);
  fillRect(image, f.left - t, f.top, f.left, f.top + f.height, kFrame);
  fillRect(image, f.left + f.width, f.top, f.left + f.width + t, f.top + f.height, kFrame);
}

void drawTitleAndLabels(Image& image, const SweepPlot& plot, const Frame& f, int titleSize,
                        int labelSize, int xLabelBaseline, int pad, const TextPainter& text) {
  const int tw = text.measure(plot.title, titleSize);
  text.draw(image, plot.title, f.left + (f.width - tw) / 2, pad + textAscent(titleSize), titleSize,
            kInk);
  const int xw = text.measure(plot.xLabel, labelSize);
  text.draw(image, plot.xLabel, f.left + (f.width - xw) / 2, xLabelBaseline, labelSize, kInk);
  drawVertical(image, plot.yLabel, pad, f.top + f.height / 2, labelSize, text, kInk);
}

// column labels under a categorical axis, thinned so they do not overlap
void categoryLabels(Image& image, const std::vector<std::string>& labels,
                    const std::vector<double>& centres, int baseline, int size,
                    const TextPainter& text) {
  int widest = 0;
  for (const std::string& s : labels) widest = std::max(widest, text.measure(s, size));
  const double spacing = centres.size() > 1 ? std::fabs(centres[1] - centres[0]) : 1e9;
  const int every =
      std::max(1, static_cast<int>(std::ceil((widest + size) / std::max(1.0, spacing))));
  for (std::size_t i = 0; i < labels.size(); i += static_cast<std::size_t>(every))
    text.draw(image, labels[i], static_cast<int>(centres[i]) - text.measure(labels[i], size) / 2,
              baseline, size, kInk);
}

}  // namespace

Image plotSweepLine(const SweepPlot& plot, int width, int height, const TextPainter& text) {
  Image image = Image::filled(std::max(64, width), std::max(64, height), 255, 255, 255);
  const int s = std::min(image.width, image.height);
  const int titleSize = std::max(12, s / 28), labelSize = std::max(11, s / 40);
  const int tickSize = std::max(10, s / 48), pad = std::max(6, s / 45), gap = std::max(3, s / 120);
  const int tickLen = std::max(3, s / 130), frame = std::max(1, s / 400);
  const std::size_t n = plot.xValues.size();
  bool numeric = n > 0;
  std::vector<double> xs(n);
  for (std::size_t i = 0; i < n; ++i) numeric = numeric && asNumber(plot.xValues[i], xs[i]);
  if (!numeric)
    for (std::size_t i = 0; i < n; ++i) xs[i] = static_cast<double>(i);
  // plain names, not a structured binding: lambdas below capture them (clang < 16 cannot)
  const auto yRange = valueRange(plot.values, true);
  const double yLo = yRange.first;
  const double yHi = yRange.second;
  const double yStep = niceStep(yHi - yLo, 6);
  const std::vector<double> yTicks = ticksBetween(yLo, yHi, yStep);
  int yTickW = 0;
  for (const double v : yTicks)
    yTickW = std::max(yTickW, text.measure(tickLabel(v, yStep), tickSize));
  Frame f{};
  f.left = pad + textLineHeight(labelSize) + gap + yTickW + gap + tickLen;
  f.top = pad + textLineHeight(titleSize) + gap + textLineHeight(tickSize) + gap;  // title, legend
  f.width = std::max(1, image.width - f.left - 2 * pad);
  f.height = std::max(
      1, image.height - f.top -
             (tickLen + gap + textLineHeight(tickSize) + gap + textLineHeight(labelSize) + pad));
  auto [xLo, xHi] = valueRange(xs, false);
  if (!numeric || n == 1) {
    xLo -= 0.5;
    xHi += 0.5;
  } else {
    const double d = (xHi - xLo) * 0.04;
    xLo -= d;
    xHi += d;
  }
  auto mapX = [&, xLo = xLo, xHi = xHi](double x) {
    return f.left + (x - xLo) / (xHi - xLo) * f.width;
  };
  auto mapY = [&](double y) { return f.top + f.height - (y - yLo) / (yHi - yLo) * f.height; };
  const int tickBaseline = f.top + f.height + frame + tickLen + gap + textAscent(tickSize);
  for (const double v : yTicks) {
    const double r = std::floor(mapY(v));
    fillRect(image, f.left, r, f.left + f.width, r + 1, kGrid);
    fillRect(image, f.left - frame - tickLen, r, f.left - frame, r + frame, kFrame);
    const std::string label = tickLabel(v, yStep);
    text.draw(image, label, f.left - frame - tickLen - gap - text.measure(label, tickSize),
              static_cast<int>(r) + textAscent(tickSize) / 2, tickSize, kInk);
  }
  if (numeric) {
    const double xStep = niceStep(xHi - xLo, std::clamp(f.width / (tickSize * 5), 2, 10));
    for (const double v : ticksBetween(xLo, xHi, xStep)) {
      const double c = std::floor(mapX(v));
      fillRect(image, c, f.top, c + 1, f.top + f.height, kGrid);
      fillRect(image, c, f.top + f.height + frame, c + frame, f.top + f.height + frame + tickLen,
               kFrame);
      const std::string label = tickLabel(v, xStep);
      text.draw(image, label, static_cast<int>(c) - text.measure(label, tickSize) / 2, tickBaseline,
                tickSize, kInk);
    }
  } else {
    std::vector<double> centres;
    for (const double x : xs) centres.push_back(mapX(x));
    categoryLabels(image, plot.xValues, centres, tickBaseline, tickSize, text);
  }
  drawFrame(image, f, frame);
  const double hw = std::max(1.2, s / 450.0), dot = std::max(3.0, s / 140.0);
  // the line joins eligible runs in x order
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return xs[a] < xs[b]; });
  int previous = -1;
  for (const std::size_t i : order) {
    if (i >= plot.values.size() || !std::isfinite(plot.values[i]) || !plot.eligible[i]) continue;
    if (previous >= 0)
      strokeSegment(image, mapX(xs[static_cast<std::size_t>(previous)]),
                    mapY(plot.values[static_cast<std::size_t>(previous)]), mapX(xs[i]),
                    mapY(plot.values[i]), hw, kLine);
    previous = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < n && i < plot.values.size(); ++i) {
    if (!std::isfinite(plot.values[i])) continue;
    const double x = mapX(xs[i]), y = mapY(plot.values[i]);
    if (plot.eligible[i])
      strokeSegment(image, x, y, x, y, dot, kLine);
    else
      ring(image, x, y, dot, hw, kIneligible);
    if (static_cast<int>(i) == plot.best) ring(image, x, y, dot * 2.0, hw * 1.4, kBest);
  }
  // legend line under the title
  const std::string legend = "filled: ok, no contact   hollow: not eligible   ring: best";
  text.draw(image, legend, f.left + f.width - text.measure(legend, tickSize), f.top - gap, tickSize,
            kIneligible);
  drawTitleAndLabels(
      image, plot, f, titleSize, labelSize,
      tickBaseline + gap + textLineHeight(tickSize) - textAscent(tickSize) + textAscent(labelSize),
      pad, text);
  return image;
}

Image plotSweepHeatMap(const SweepPlot& plot, int width, int height, const TextPainter& text) {
  Image image = Image::filled(std::max(64, width), std::max(64, height), 255, 255, 255);
  const int s = std::min(image.width, image.height);
  const int titleSize = std::max(12, s / 28), labelSize = std::max(11, s / 40);
  const int tickSize = std::max(10, s / 48), pad = std::max(6, s / 45), gap = std::max(3, s / 120);
  const int tickLen = std::max(3, s / 130), frame = std::max(1, s / 400);
  const int nx = std::max(1, static_cast<int>(plot.xValues.size()));
  const int ny = std::max(1, static_cast<int>(plot.yValues.size()));
  std::vector<double> eligibleValues;
  for (std::size_t i = 0; i < plot.values.size(); ++i)
    if (plot.eligible[i]) eligibleValues.push_back(plot.values[i]);
  const auto [lo, hi] = valueRange(eligibleValues, false);
  const double cStep = niceStep(hi - lo, 6);
  const std::vector<double> cTicks = ticksBetween(lo, hi, cStep);
  int cTickW = 0, yTickW = 0;
  for (const double v : cTicks)
    cTickW = std::max(cTickW, text.measure(tickLabel(v, cStep), tickSize));
  for (const std::string& v : plot.yValues) yTickW = std::max(yTickW, text.measure(v, tickSize));
  const int barW = std::max(12, s / 32);
  const int barBlock =
      gap * 3 + barW + tickLen + gap + cTickW + gap + textLineHeight(labelSize) + pad;
  Frame f{};
  f.left = pad + textLineHeight(labelSize) + gap + yTickW + gap + tickLen;
  f.top = pad + textLineHeight(titleSize) + gap + textLineHeight(tickSize) + gap;  // title, legend
  f.width = std::max(1, image.width - f.left - barBlock);
  f.height = std::max(
      1, image.height - f.top -
             (tickLen + gap + textLineHeight(tickSize) + gap + textLineHeight(labelSize) + pad));
  const double cw = static_cast<double>(f.width) / nx, ch = static_cast<double>(f.height) / ny;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const auto k = static_cast<std::size_t>(j * nx + i);
      // whole pixels, so neighbouring cells leave no seam
      const double x0 = std::round(f.left + i * cw), x1 = std::round(f.left + (i + 1) * cw);
      const double y1 = std::round(f.top + f.height - j * ch);
      const double y0 = std::round(f.top + f.height - (j + 1) * ch);
      if (k >= plot.values.size() || !std::isfinite(plot.values[k])) continue;  // no run: white
      if (plot.eligible[k]) {
        fillRect(image, x0, y0, x1, y1, colourMap((plot.values[k] - lo) / (hi - lo)));
      } else {  // hatched grey
        fillRect(image, x0, y0, x1, y1, kHatchBack);
        const int step = std::max(6, s / 80);
        for (int y = static_cast<int>(std::ceil(y0)); y < static_cast<int>(y1); ++y)
          for (int x = static_cast<int>(std::ceil(x0)); x < static_cast<int>(x1); ++x)
            if ((x + y) % step < 2) blend(image, x, y, kIneligible, 1.0f);
      }
    }
  }
  if (plot.best >= 0) {
    const int i = plot.best % nx, j = plot.best / nx;
    const double x0 = f.left + i * cw, y0 = f.top + f.height - (j + 1) * ch;
    const double t = std::max(2.0, s / 200.0);
    fillRect(image, x0, y0, x0 + cw, y0 + t, kBest);
    fillRect(image, x0, y0 + ch - t, x0 + cw, y0 + ch, kBest);
    fillRect(image, x0, y0, x0 + t, y0 + ch, kBest);
    fillRect(image, x0 + cw - t, y0, x0 + cw, y0 + ch, kBest);
  }
  drawFrame(image, f, frame);
  const int tickBaseline = f.top + f.height + frame + tickLen + gap + textAscent(tickSize);
  std::vector<double> centres;
  for (int i = 0; i < nx; ++i) centres.push_back(f.left + (i + 0.5) * cw);
  categoryLabels(image, plot.xValues, centres, tickBaseline, tickSize, text);
  const int everyY =
      std::max(1, static_cast<int>(std::ceil(textLineHeight(tickSize) / std::max(1.0, ch))));
  for (int j = 0; j < static_cast<int>(plot.yValues.size()); j += everyY) {
    const int cy = static_cast<int>(f.top + f.height - (j + 0.5) * ch);
    const std::string& label = plot.yValues[static_cast<std::size_t>(j)];
    text.draw(image, label, f.left - frame - tickLen - gap - text.measure(label, tickSize),
              cy + textAscent(tickSize) / 2, tickSize, kInk);
  }
  // colour bar: low at the bottom
  const int bx = f.left + f.width + gap * 3;
  for (int y = 0; y < f.height; ++y)
    fillRect(image, bx, f.top + y, bx + barW, f.top + y + 1, colourMap(1.0 - (y + 0.5) / f.height));
  drawFrame(image, Frame{bx, f.top, barW, f.height}, frame);
  for (const double v : cTicks) {
    const double r = std::floor(f.top + f.height - (v - lo) / (hi - lo) * f.height);
    fillRect(image, bx + barW + frame, r, bx + barW + frame + tickLen, r + frame, kFrame);
    text.draw(image, tickLabel(v, cStep), bx + barW + frame + tickLen + gap,
              static_cast<int>(r) + textAscent(tickSize) / 2, tickSize, kInk);
  }
  drawVertical(image, plot.valueLabel, bx + barW + frame + tickLen + gap + cTickW + gap,
               f.top + f.height / 2, labelSize, text, kInk);
  const std::string legend = "hatched: not eligible   outlined: best";
  text.draw(image, legend, f.left + f.width - text.measure(legend, tickSize), f.top - gap, tickSize,
            kIneligible);
  drawTitleAndLabels(
      image, plot, f, titleSize, labelSize,
      tickBaseline + gap + textLineHeight(tickSize) - textAscent(tickSize) + textAscent(labelSize),
      pad, text);
  return image;
}

}  // namespace fleet
