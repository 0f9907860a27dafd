#include "fleet/render/plot_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fleet::plot {

void blend(Image& image, int x, int y, const Rgba& color, float coverage) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  blendPixel(image.at(x, y), color, coverage);
}

double overlap(int i, double a, double b) {
  return std::max(0.0, std::min(b, i + 1.0) - std::max(a, static_cast<double>(i)));
}

void fillRect(Image& image, double x0, double y0, double x1, double y1, const Rgba& color) {
  const int i0 = std::max(0, static_cast<int>(std::floor(x0)));
  const int i1 = std::min(image.width, static_cast<int>(std::ceil(x1)));
  const int j0 = std::max(0, static_cast<int>(std::floor(y0)));
  const int j1 = std::min(image.height, static_cast<int>(std::ceil(y1)));
  for (int j = j0; j < j1; ++j) {
    const double cy = overlap(j, y0, y1);
    for (int i = i0; i < i1; ++i) {
      blend(image, i, j, color, static_cast<float>(cy * overlap(i, x0, x1)));
    }
  }
}

double niceStep(double range, int target) {
  const double raw = range / std::max(1, target);
  if (!(raw > 0) || !std::isfinite(raw)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw * (1 - 1e-9)) return m * p;
  }
  return 10.0 * p;
}

std::vector<double> ticksBetween(double lo, double hi, double step) {
  std::vector<double> out;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; k += 1)
    out.push_back(k * step + 0.0);  // + 0.0: -0 (k = -0 when lo = 0) becomes +0
  return out;
}

std::string tickLabel(double value, double step) {
  const int decimals = std::clamp(-static_cast<int>(std::floor(std::log10(step) + 1e-9)), 0, 12);
  if (std::fabs(value) < step * 1e-9) value = 0.0;  // no "-0.0"
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

void strokeSegment(Image& image, double ax, double ay, double bx, double by, double hw,
                   const Rgba& c) {
  forSegmentCoverage(ax, ay, bx, by, hw,
                     [&](int x, int y, float coverage) { blend(image, x, y, c, coverage); });
}

void ring(Image& image, double cx, double cy, double r, double hw, const Rgba& c) {
  for (int y = static_cast<int>(cy - r - hw - 1); y <= static_cast<int>(cy + r + hw + 1); ++y)
    for (int x = static_cast<int>(cx - r - hw - 1); x <= static_cast<int>(cx + r + hw + 1); ++x) {
      const double d = std::fabs(std::hypot(x + 0.5 - cx, y + 0.5 - cy) - r);
      blend(image, x, y, c, static_cast<float>(std::clamp(hw + 0.5 - d, 0.0, 1.0)));
    }
}

void drawVertical(Image& image, const std::string& s, int x, int cy, int size,
                  const TextPainter& text, const Rgba& color) {
  const int w = text.measure(s, size) + 2;
  const int h = textLineHeight(size) + 1;
  Image tmp = Image::filled(w, h, 0, 0, 0, 0);
  text.draw(tmp, s, 1, textAscent(size), size, Rgba{1, 1, 1, 1});
  for (int ty = 0; ty < h; ++ty)
    for (int tx = 0; tx < w; ++tx) {
      const float a = tmp.at(tx, ty)[3] / 255.0f;
      if (a > 0) blend(image, x + ty, cy + w / 2 - 1 - tx, color, a);
    }
}

}  // namespace fleet::plot
