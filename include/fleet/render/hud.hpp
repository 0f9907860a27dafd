#pragma once

// A frame's HUD: a panel beside the map view (never over it) with the world, the time and the
// robots (a colour swatch, the name, the state; a summary line for those that do not fit),
// and small name labels beside the robots that never cover a robot or a goal. Laid out
// without GL (testable), drawn onto the rendered image.

#include <cstddef>
#include <string>
#include <vector>

#include "fleet/render/image.hpp"
#include "fleet/render/scene.hpp"
#include "fleet/render/text.hpp"

namespace fleet {

/// Text sizes and spacing of the HUD in an image `imageHeight` pixels high.
struct HudMetrics {
  int titleSize = 0;  ///< the world's name, pixels
  int textSize = 0;   ///< time and robot rows, pixels
  int labelSize = 0;  ///< labels beside robots, pixels
  int pad = 0;        ///< inner margin of the panel, pixels
  int lineStep = 0;   ///< baseline to baseline of rows, pixels
  int swatch = 0;     ///< side of a colour swatch, pixels
};

/// The HUD's sizes for an image `imageHeight` pixels high.
HudMetrics hudMetrics(int imageHeight);

/// How a frame is split between the map view and the HUD panel.
struct FrameLayout {
  PixelRect view;   ///< the map view
  PixelRect panel;  ///< the HUD: a side panel on the right or a strip along the bottom
};

/// Splits a width x height image into the map view and the HUD panel: a side panel on the
/// right or a strip along the bottom (tall enough for `robots` rows in columns, within 30% of
/// the height), whichever leaves the map larger when the view must show `mapWidth` x
/// `mapHeight` (top-down, cells); for 0 x 0 (perspective) a side panel unless the image is
/// clearly taller than wide.
FrameLayout frameLayout(int width, int height, double mapWidth = 0.0, double mapHeight = 0.0,
                        std::size_t robots = 0);

/// `text` shortened with "…" at the end so it is at most `maxWidth` pixels wide at `size`
/// (unchanged when it fits; whole UTF-8 characters are dropped; empty if not even "…" fits).
std::string elide(const std::string& text, int maxWidth, int size, const TextPainter& painter);
/// A robot's name shortened the same way but with "…" in the middle, keeping its start and as
/// much of its end (where team names differ: robot_17, robot_18): about half of what fits each.
std::string elideName(const std::string& name, int maxWidth, int size, const TextPainter& painter);

/// The summary of robots [from, end): "+ 37 more: 30 moving, 7 halted" (states counted in the
/// order moving, replanning, halted, arrived, unreachable, deadlocked, then any others).
std::string hudSummary(const std::vector<HudRobot>& robots, std::size_t from);

/// One piece of text in the HUD panel.
struct HudItem {
  /// What it shows.
  enum class Kind { Title, Time, Robot, Summary };
  Kind kind = Kind::Title;  ///< what it shows
  std::string text;         ///< as drawn (elided to fit)
  int x = 0;                ///< left end of the text, pixels
  int baseline = 0;         ///< pixels from the top
  int size = 0;             ///< pixel size
  int robot = -1;           ///< index into SceneHud::robots (Robot rows)
  PixelRect swatch;         ///< the colour key left of the name (Robot rows)
};

/// The panel's content laid out: title, time, as many robots as fit (id order), then the
/// summary of the rest (wrapped onto more rows when it is wider than a column).
struct HudLayout {
  std::vector<HudItem> items;  ///< in drawing order
  int listed = 0;              ///< robots with a row of their own
  int more = 0;                ///< robots only counted in the summary
};

/// Lays out `hud` in hud.panel for an image `imageHeight` pixels high.
HudLayout layoutHud(const SceneHud& hud, int imageHeight, const TextPainter& text);

/// A robot's name beside it in the map view.
struct HudLabel {
  int robot = -1;    ///< index into SceneHud::robots
  std::string text;  ///< the name, elided to at most 8 label heights
  PixelRect box;     ///< its backing rectangle
  int x = 0;         ///< text start, pixels
  int baseline = 0;  ///< pixels from the top
};

/// Places a label beside each robot (when hud.labels): right, left, above, below or at a
/// corner of its footprint, the first spot inside hud.mapView that touches no robot, goal
/// (hud.keepClear) or other label; a robot without such a spot goes unlabelled.
std::vector<HudLabel> placeLabels(const SceneHud& hud, int imageHeight, const TextPainter& text);

/// Draws the HUD onto a rendered frame: the opaque panel with its layout and the labels.
/// Draws nothing outside hud.panel except the labels.
void drawHud(Image& image, const SceneHud& hud, const TextPainter& text);

}  // namespace fleet
