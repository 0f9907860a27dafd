#pragma once

// Text on images with FreeType and DejaVu Sans (fonts-dejavu-core).

#include <memory>
#include <string>
#include <vector>

#include "fleet/render/image.hpp"
#include "fleet/render/scene.hpp"

namespace fleet {

// The metrics of the font (DejaVu Sans: ascender 0.93 em, descender 0.24 em) in pixels at
// `size`, rounded up: what everything that lays out text (HUD, plots) places lines by.
/// Pixels from the top of a line of text of `size` to its baseline.
int textAscent(int size);
/// Pixels from the baseline of a line of text of `size` to its bottom.
int textDescent(int size);
/// Pixels a line of text of `size` takes (1.17 em).
int textLineHeight(int size);

/// Renders UTF-8 text onto images; loads the font once. Not thread-safe; one per thread.
class TextPainter {
 public:
  /// Loads DejaVu Sans (or `fontPath` if given); throws std::runtime_error naming the file
  /// if it cannot.
  explicit TextPainter(const std::string& fontPath = "");
  ~TextPainter();
  TextPainter(const TextPainter&) = delete;
  TextPainter& operator=(const TextPainter&) = delete;

  /// Draws `text` with its baseline starting at (x, y) pixels (y from the top), `pixelSize`
  /// high, blended over the image with the glyphs' coverage (anti-aliased). A character the
  /// font lacks (DejaVu Sans has Latin, Greek, Cyrillic, not CJK) is drawn as a hollow box and
  /// its code point reported once per process on stderr.
  void draw(Image& image, const std::string& text, int x, int baseline, int pixelSize,
            const Rgba& color) const;
  /// True when the font has a glyph for every character of `text`.
  bool covers(const std::string& text) const;
  /// Width in pixels `text` takes at `pixelSize`.
  int measure(const std::string& text, int pixelSize) const;

  /// The default font file (DejaVu Sans), for messages.
  static std::string defaultFontPath();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Draws text lines in the top-left corner over a translucent dark panel (first line larger),
/// sized relative to the image height (a caption; frames use the HUD of fleet/render/hud.hpp).
void drawHud(Image& image, const std::vector<std::string>& lines, const TextPainter& text);

}  // namespace fleet
