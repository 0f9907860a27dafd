#include "fleet/views/scaling_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "fleet/render/plot_canvas.hpp"

namespace fleet {
namespace {

using plot::blend;
using plot::drawVertical;
using plot::fillRect;
using plot::strokeSegment;
using plot::textAscent;
using plot::textLineHeight;

using plot::kFrame;
using plot::kInk;
using plot::kLegendBox;
using plot::kLegendEdge;
const Rgba kLogGrid{0.92f, 0.92f, 0.93f, 1.0f};  // lighter than the linear plots' grid
const Rgba kDecadeGrid{0.80f, 0.80f, 0.82f, 1.0f};
const Rgba kReference{0.45f, 0.45f, 0.48f, 1.0f};
const Rgba kWhite{1.0f, 1.0f, 1.0f, 1.0f};
const std::array<Rgba, 6> kPalette{{{0.12f, 0.47f, 0.71f, 1.0f},
                                    {0.90f, 0.43f, 0.05f, 1.0f},
                                    {0.17f, 0.58f, 0.17f, 1.0f},
                                    {0.80f, 0.15f, 0.16f, 1.0f},
                                    {0.52f, 0.36f, 0.70f, 1.0f},
                                    {0.55f, 0.34f, 0.29f, 1.0f}}};

enum class Shape { Circle, Square, Diamond };

Shape shapeOf(std::size_t series) {
  return static_cast<Shape>(series % 3);
}
const Rgba& colourOf(std::size_t series) {
  return kPalette[series % kPalette.size()];
}

// sizes relative to the image, as the sweep plots have them
struct ScalingMetrics {
  int s, titleSize, labelSize, tickSize, pad, gap, tickLen, frame;
};

ScalingMetrics metricsFor(int width, int height) {
  const int s = std::min(width, height);
  return {s,
          std::max(12, s / 28),
          std::max(11, s / 40),
          std::max(10, s / 48),
          std::max(6, s / 45),
          std::max(3, s / 120),
          std::max(3, s / 130),
          std::max(1, s / 400)};
}

std::string pointName(const LogLogSeries& series, std::size_t i) {
  return "series \"" + series.name + "\", point " + std::to_string(i + 1);
}

void checkPositive(double v, const std::string& what) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    throw std::invalid_argument(what + " is " + buf + ": a log-log plot needs positive values");
  }
}

// log10 of the smallest and largest value, over every point (and reference for y)
struct LogRange {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, std::log10(v));
    hi = std::max(hi, std::log10(v));
  }
};

// at least one decade wide, with a margin so that no marker sits on the frame
std::pair<double, double> padded(const LogRange& r) {
  double lo = r.lo, hi = r.hi;
  if (!std::isfinite(lo)) return {0.0, 1.0};  // nothing to show: 1..10
  if (hi - lo < 1.0) {
    const double mid = (lo + hi) / 2;
    lo = mid - 0.5;
    hi = mid + 0.5;
  }
  const double margin = 0.06 * (hi - lo);
  return {lo - margin, hi + margin};
}

// the text of m * 10^k: plain digits for 10^-4 .. 10^5, `me k` outside
std::string tickText(int m, int k) {
  char buf[48];
  if (k >= 0 && k <= 5)
    std::snprintf(buf, sizeof buf, "%.0f", m * std::pow(10.0, k));
  else if (k < 0 && k >= -4)
    std::snprintf(buf, sizeof buf, "%.*f", -k, m * std::pow(10.0, k));
  else
    std::snprintf(buf, sizeof buf, "%de%d", m, k);
  return buf;
}

// every 1..9 x 10^k inside the axis; decades labelled, 2 and 5 too when `labelTwoFive`
std::vector<LogTick> ticksOf(const LogAxis& axis, bool labelTwoFive) {
  std::vector<LogTick> out;
  for (int k = static_cast<int>(std::floor(axis.lowLog)) - 1;
       k <= static_cast<int>(std::ceil(axis.highLog)); ++k) {
    for (int m = 1; m <= 9; ++m) {
      const double lv = std::log10(static_cast<double>(m)) + k;
      if (lv < axis.lowLog - 1e-9 || lv > axis.highLog + 1e-9) continue;
      LogTick t;
      t.value = m * std::pow(10.0, k);
      t.decade = m == 1;
      if (m == 1 || (labelTwoFive && (m == 2 || m == 5))) t.label = tickText(m, k);
      t.pixel =
          axis.low + (lv - axis.lowLog) / (axis.highLog - axis.lowLog) * (axis.high - axis.low);
      out.push_back(t);
    }
  }
  return out;
}

int widestLabel(const std::vector<LogTick>& ticks, int size, const TextPainter& text) {
  int w = 0;
  for (const LogTick& t : ticks) w = std::max(w, text.measure(t.label, size));
  return w;
}

// a marker's signed distance (negative inside) at offset (dx, dy) from its centre
double markerDistance(Shape shape, double dx, double dy, double r) {
  switch (shape) {
    case Shape::Square:
      return std::max(std::fabs(dx), std::fabs(dy)) - r * 0.86;
    case Shape::Diamond:
      return (std::fabs(dx) + std::fabs(dy) - r * 1.25) / std::sqrt(2.0);
    case Shape::Circle:
      break;
  }
  return std::hypot(dx, dy) - r;
}

void drawMarker(Image& image, double cx, double cy, double r, double hw, Shape shape,
                const Rgba& colour, bool filled) {
  const double reach = r * 1.3 + hw + 1.0;
  for (int y = static_cast<int>(std::floor(cy - reach));
       y <= static_cast<int>(std::ceil(cy + reach)); ++y)
    for (int x = static_cast<int>(std::floor(cx - reach));
         x <= static_cast<int>(std::ceil(cx + reach)); ++x) {
      const double d = markerDistance(shape, x + 0.5 - cx, y + 0.5 - cy, r);
      if (filled) {
        blend(image, x, y, colour, static_cast<float>(std::clamp(0.5 - d, 0.0, 1.0)));
      } else {
        blend(image, x, y, kWhite, static_cast<float>(std::clamp(0.5 - d, 0.0, 1.0)));
        blend(image, x, y, colour,
              static_cast<float>(std::clamp(hw + 0.5 - std::fabs(d), 0.0, 1.0)));
      }
    }
}

void drawDashed(Image& image, double x0, double x1, double y, double hw, const Rgba& c, double dash,
                double space) {
  for (double x = x0; x < x1; x += dash + space)
    strokeSegment(image, x, y, std::min(x + dash, x1), y, hw, c);
}

bool isFilled(const LogLogSeries& s, std::size_t i) {
  return s.filled.empty() || (i < s.filled.size() && s.filled[i]);
}

// the points of a series in x order, in pixels
std::vector<std::pair<double, double>> pixelsOf(const LogLogSeries& s, const LogLogLayout& l) {
  std::vector<std::size_t> order(s.x.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
  std::vector<std::pair<double, double>> out;
  for (const std::size_t i : order) out.emplace_back(l.x.pixel(s.x[i]), l.y.pixel(s.y[i]));
  return out;
}

struct PixelBox {
  double x0, y0, x1, y1;
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

// how much of the data (points and samples along the lines) lies in `box`
int inkIn(const PixelBox& box, const LogLogPlot& plot, const LogLogLayout& l) {
  int n = 0;
  for (const LogLogSeries& s : plot.series) {
    const auto points = pixelsOf(s, l);
    for (std::size_t i = 0; i < points.size(); ++i) {
      n += box.contains(points[i].first, points[i].second) ? 8 : 0;
      if (i == 0) continue;
      for (int k = 1; k < 32; ++k) {
        const double t = k / 32.0;
        n += box.contains(points[i - 1].first + t * (points[i].first - points[i - 1].first),
                          points[i - 1].second + t * (points[i].second - points[i - 1].second))
                 ? 1
                 : 0;
      }
    }
  }
  for (const LogLogReference& r : plot.references) {
    const double y = l.y.pixel(r.y);
    if (y >= box.y0 && y <= box.y1) n += 4;
  }
  return n;
}

}  // namespace

double LogAxis::pixel(double value) const {
  return low + (std::log10(value) - lowLog) / (highLog - lowLog) * (high - low);
}

LogLogLayout logLogLayout(const LogLogPlot& plot, int width, int height, const TextPainter& text) {
  LogRange xr, yr;
  for (const LogLogSeries& s : plot.series) {
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("series \"" + s.name + "\" has " + std::to_string(s.x.size()) +
                                  " x values and " + std::to_string(s.y.size()) + " y values");
    if (!s.filled.empty() && s.filled.size() != s.x.size())
      throw std::invalid_argument("series \"" + s.name + "\" has " + std::to_string(s.x.size()) +
                                  " points and " + std::to_string(s.filled.size()) +
                                  " filled flags");
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      checkPositive(s.x[i], pointName(s, i) + ": x");
      checkPositive(s.y[i], pointName(s, i) + ": y");
      xr.add(s.x[i]);
      yr.add(s.y[i]);
    }
  }
  for (const LogLogReference& r : plot.references) {
    checkPositive(r.y, "reference \"" + r.label + "\": y");
    yr.add(r.y);
  }
  const ScalingMetrics m = metricsFor(std::max(64, width), std::max(64, height));
  LogLogLayout l;
  l.top = m.pad + textLineHeight(m.titleSize) + m.gap * 2;
  l.plotHeight = std::max(1, std::max(64, height) - l.top -
                                 (m.frame + m.tickLen + m.gap + textLineHeight(m.tickSize) + m.gap +
                                  textLineHeight(m.labelSize) + m.pad));
  std::tie(l.y.lowLog, l.y.highLog) = padded(yr);
  l.y.low = l.top + l.plotHeight;
  l.y.high = l.top;
  const double yDecade = l.plotHeight / (l.y.highLog - l.y.lowLog);
  l.yTicks = ticksOf(l.y, yDecade * std::log10(2.0) >= 3.0 * textLineHeight(m.tickSize));
  const int yTickW = widestLabel(l.yTicks, m.tickSize, text);
  l.left = m.pad + textLineHeight(m.labelSize) + m.gap + yTickW + m.gap + m.tickLen + m.frame;
  std::tie(l.x.lowLog, l.x.highLog) = padded(xr);
  // room on the right for half the last tick label
  const int right =
      m.pad * 2 +
      text.measure(tickText(1, static_cast<int>(std::ceil(l.x.highLog))), m.tickSize) / 2;
  l.plotWidth = std::max(1, std::max(64, width) - l.left - right);
  l.x.low = l.left;
  l.x.high = l.left + l.plotWidth;
  const double xDecade = l.plotWidth / (l.x.highLog - l.x.lowLog);
  const std::vector<LogTick> decadesOnly = ticksOf(l.x, false);
  const int xLabelW =
      std::max(widestLabel(decadesOnly, m.tickSize, text),
               text.measure(tickText(5, static_cast<int>(std::ceil(l.x.highLog))), m.tickSize));
  // 5 to 10 is the narrowest labelled gap (0.3 of a decade)
  l.xTicks = ticksOf(l.x, xDecade * std::log10(2.0) >= xLabelW + 2 * m.tickSize);
  return l;
}

Image plotLogLog(const LogLogPlot& plot, int width, int height, const TextPainter& text) {
  const LogLogLayout l = logLogLayout(plot, width, height, text);
  Image image = Image::filled(std::max(64, width), std::max(64, height), 255, 255, 255);
  const ScalingMetrics m = metricsFor(image.width, image.height);
  const int right = l.left + l.plotWidth, bottom = l.top + l.plotHeight;
  // grid and ticks
  for (const LogTick& t : l.yTicks) {
    const double r = std::floor(t.pixel);
    fillRect(image, l.left, r, right, r + 1, t.decade ? kDecadeGrid : kLogGrid);
    const int len = t.decade || !t.label.empty() ? m.tickLen : (m.tickLen + 1) / 2;
    fillRect(image, l.left - m.frame - len, r, l.left - m.frame, r + m.frame, kFrame);
    if (t.label.empty()) continue;
    text.draw(image, t.label,
              l.left - m.frame - m.tickLen - m.gap - text.measure(t.label, m.tickSize),
              static_cast<int>(r) + textAscent(m.tickSize) / 2, m.tickSize, kInk);
  }
  const int tickBaseline = bottom + m.frame + m.tickLen + m.gap + textAscent(m.tickSize);
  for (const LogTick& t : l.xTicks) {
    const double c = std::floor(t.pixel);
    fillRect(image, c, l.top, c + 1, bottom, t.decade ? kDecadeGrid : kLogGrid);
    const int len = t.decade || !t.label.empty() ? m.tickLen : (m.tickLen + 1) / 2;
    fillRect(image, c, bottom + m.frame, c + m.frame, bottom + m.frame + len, kFrame);
    if (t.label.empty()) continue;
    text.draw(image, t.label, static_cast<int>(c) - text.measure(t.label, m.tickSize) / 2,
              tickBaseline, m.tickSize, kInk);
  }
  // frame
  const int f = m.frame;
  fillRect(image, l.left - f, l.top - f, right + f, l.top, kFrame);
  fillRect(image, l.left - f, bottom, right + f, bottom + f, kFrame);
  fillRect(image, l.left - f, l.top, l.left, bottom, kFrame);
  fillRect(image, right, l.top, right + f, bottom, kFrame);
  // references: dashed, labelled above their right end
  const double hw = std::max(1.2, m.s / 420.0), dot = std::max(4.0, m.s / 110.0);
  for (const LogLogReference& r : plot.references) {
    const double y = l.y.pixel(r.y);
    drawDashed(image, l.left, right, y, hw * 0.75, kReference, m.tickSize * 0.7, m.tickSize * 0.45);
    text.draw(image, r.label, right - m.gap - text.measure(r.label, m.tickSize),
              static_cast<int>(y) - m.gap - 1, m.tickSize, kReference);
  }
  // series: lines first, then every marker over them
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const auto points = pixelsOf(plot.series[k], l);
    for (std::size_t i = 1; i < points.size(); ++i)
      strokeSegment(image, points[i - 1].first, points[i - 1].second, points[i].first,
                    points[i].second, hw, colourOf(k));
  }
  bool anyHollow = false;
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const LogLogSeries& s = plot.series[k];
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      anyHollow = anyHollow || !isFilled(s, i);
      drawMarker(image, l.x.pixel(s.x[i]), l.y.pixel(s.y[i]), dot, hw, shapeOf(k), colourOf(k),
                 isFilled(s, i));
    }
  }
  // legend: one row per series (line and marker, name), and what hollow means
  std::vector<std::string> rows;
  for (const LogLogSeries& s : plot.series) rows.push_back(s.name);
  if (anyHollow && !plot.hollowMeaning.empty()) rows.push_back(plot.hollowMeaning);
  if (!rows.empty()) {
    const int sample = m.tickSize * 3, rowH = textLineHeight(m.tickSize) + m.gap;
    int textW = 0;
    for (const std::string& r : rows) textW = std::max(textW, text.measure(r, m.tickSize));
    const double bw = m.gap * 3 + sample + m.gap * 2 + textW + m.gap * 3;
    const double bh = m.gap * 2 + rowH * static_cast<double>(rows.size());
    const double inset = m.gap * 3;
    // top right, top left, bottom right, bottom left: the first with the least data in it
    const std::array<PixelBox, 4> corners{
        {{right - inset - bw, l.top + inset, right - inset, l.top + inset + bh},
         {l.left + inset, l.top + inset, l.left + inset + bw, l.top + inset + bh},
         {right - inset - bw, bottom - inset - bh, right - inset, bottom - inset},
         {l.left + inset, bottom - inset - bh, l.left + inset + bw, bottom - inset}}};
    PixelBox best = corners[0];
    int bestInk = std::numeric_limits<int>::max();
    for (const PixelBox& b : corners) {
      const PixelBox grown{b.x0 - dot, b.y0 - dot, b.x1 + dot, b.y1 + dot};
      const int ink = inkIn(grown, plot, l);
      if (ink < bestInk) best = b, bestInk = ink;
    }
    fillRect(image, best.x0, best.y0, best.x1, best.y1, kLegendBox);
    fillRect(image, best.x0, best.y0, best.x1, best.y0 + 1, kLegendEdge);
    fillRect(image, best.x0, best.y1 - 1, best.x1, best.y1, kLegendEdge);
    fillRect(image, best.x0, best.y0, best.x0 + 1, best.y1, kLegendEdge);
    fillRect(image, best.x1 - 1, best.y0, best.x1, best.y1, kLegendEdge);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const double cy = best.y0 + m.gap + rowH * (static_cast<double>(i) + 0.5);
      const double sx0 = best.x0 + m.gap * 3, sx1 = sx0 + sample;
      if (i < plot.series.size()) {
        strokeSegment(image, sx0, cy, sx1, cy, hw, colourOf(i));
        drawMarker(image, (sx0 + sx1) / 2, cy, dot, hw, shapeOf(i), colourOf(i), true);
      } else {
        drawMarker(image, (sx0 + sx1) / 2, cy, dot, hw, Shape::Circle, kReference, false);
      }
      text.draw(image, rows[i], static_cast<int>(sx1) + m.gap * 2,
                static_cast<int>(cy) + textAscent(m.tickSize) / 2 - 1, m.tickSize, kInk);
    }
  }
  // title, axis labels
  const int tw = text.measure(plot.title, m.titleSize);
  text.draw(image, plot.title, l.left + (l.plotWidth - tw) / 2, m.pad + textAscent(m.titleSize),
            m.titleSize, kInk);
  const int xw = text.measure(plot.xLabel, m.labelSize);
  text.draw(image, plot.xLabel, l.left + (l.plotWidth - xw) / 2,
            tickBaseline + m.gap + textLineHeight(m.tickSize) - textAscent(m.tickSize) +
                textAscent(m.labelSize),
            m.labelSize, kInk);
  drawVertical(image, plot.yLabel, m.pad, l.top + l.plotHeight / 2, m.labelSize, text, kInk);
  return image;
}

}  // namespace fleet
