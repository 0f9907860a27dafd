#pragma once

// Drawing helpers shared by the CPU-drawn plots (coordination diagrams, sweep plots, the
// scaling plot): pixel blending, anti-aliased rectangles, segments and rings, axis ticks,
// vertical text and the text metrics of the HUD font.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "fleet/render/image.hpp"
#include "fleet/render/pixel.hpp"
#include "fleet/render/text.hpp"

namespace fleet::plot {

/// Text and tick colour of every plot.
inline constexpr Rgba kInk{0.13f, 0.13f, 0.15f, 1.0f};
/// The plot area's frame.
inline constexpr Rgba kFrame{0.25f, 0.25f, 0.25f, 1.0f};
/// Grid lines of the linear plots (diagrams, sweeps).
inline constexpr Rgba kGrid{0.89f, 0.89f, 0.90f, 1.0f};
/// A legend's background and edge.
inline constexpr Rgba kLegendBox{1.0f, 1.0f, 1.0f, 0.92f};
inline constexpr Rgba kLegendEdge{0.75f, 0.75f, 0.77f, 1.0f};  ///< a legend's edge

/// Source-over blend of `color` with opacity color.a * coverage onto pixel (x, y), if inside.
void blend(Image& image, int x, int y, const Rgba& color, float coverage);
/// Overlap of the pixel span [i, i+1) with [a, b) (0 when they do not meet).
double overlap(int i, double a, double b);
/// Fills the real rectangle [x0, x1) x [y0, y1) with area coverage at its edges.
void fillRect(Image& image, double x0, double y0, double x1, double y1, const Rgba& color);
/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `target` intervals.
double niceStep(double range, int target);
/// The multiples of `step` in [lo, hi] (with a relative slack of 1e-9 at both ends), in
/// increasing order; 0 is +0.
std::vector<double> ticksBetween(double lo, double hi, double step);
/// A tick's text with as many decimals as `step` needs (never "-0").
std::string tickLabel(double value, double step);
using fleet::textAscent;      // the font's metrics (text.hpp), as the plots name them
using fleet::textLineHeight;  ///< the font's line height (text.hpp)
/// Calls f(x, y, coverage) for every pixel near the segment from (ax, ay) to (bx, by) of half
/// width `hw` with round caps: coverage in [0, 1] from the distance of the pixel's centre to
/// the segment (1 within hw - 0.5, 0 beyond hw + 0.5). Pixels outside any image included.
template <class F>
void forSegmentCoverage(double ax, double ay, double bx, double by, double hw, F&& f) {
  const double reach = hw + 1.0;
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  for (int y = static_cast<int>(std::floor(std::min(ay, by) - reach));
       y <= static_cast<int>(std::ceil(std::max(ay, by) + reach)); ++y) {
    for (int x = static_cast<int>(std::floor(std::min(ax, bx) - reach));
         x <= static_cast<int>(std::ceil(std::max(ax, bx) + reach)); ++x) {
      const double px = x + 0.5 - ax, py = y + 0.5 - ay;
      const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
      const double d = std::hypot(px - t * dx, py - t * dy);
      f(x, y, static_cast<float>(std::clamp(hw + 0.5 - d, 0.0, 1.0)));
    }
  }
}
/// An anti-aliased segment from (ax, ay) to (bx, by) of half width `hw` with round caps
/// (a dot when both ends coincide).
void strokeSegment(Image& image, double ax, double ay, double bx, double by, double hw,
                   const Rgba& c);
/// An anti-aliased circle of radius `r` around (cx, cy), its line `hw` half wide.
void ring(Image& image, double cx, double cy, double r, double hw, const Rgba& c);
/// Text rotated 90 degrees counter-clockwise, centred vertically on `cy`, left edge at `x`.
void drawVertical(Image& image, const std::string& s, int x, int cy, int size,
                  const TextPainter& text, const Rgba& color);

}  // namespace fleet::plot
