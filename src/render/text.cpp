#include "fleet/render/text.hpp"

#include "fleet/render/pixel.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace fleet {

namespace {

// One rendered glyph: 8-bit coverage, its offset from the pen and its advance (26.6).
struct Glyph {
  unsigned index = 0;  // glyph index in the face (for kerning)
  int width = 0;
  int rows = 0;
  int left = 0;  // pen x to the bitmap's left edge
  int top = 0;   // baseline to the bitmap's top row (up is positive)
  long advance = 0;
  std::vector<std::uint8_t> coverage;  // width * rows, rows top-down
};

// Decodes UTF-8; malformed bytes become U+FFFD so bad input never stops the text.
std::vector<char32_t> decodeUtf8(const std::string& text) {
  std::vector<char32_t> out;
  out.reserve(text.size());
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = s[i];
    int extra = 0;
    char32_t cp = 0;
    char32_t minimum = 0;
    if (c < 0x80) {
      cp = c;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1, cp = c & 0x1F, minimum = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2, cp = c & 0x0F, minimum = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3, cp = c & 0x07, minimum = 0x10000;
    } else {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    bool ok = i + static_cast<std::size_t>(extra) < n;
    for (int k = 1; ok && k <= extra; ++k) {
      const unsigned char cc = s[i + static_cast<std::size_t>(k)];
      if ((cc & 0xC0) != 0x80) {
        ok = false;
      } else {
        cp = (cp << 6) | (cc & 0x3F);
      }
    }
    if (!ok || cp < minimum || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
      out.push_back(0xFFFD);
      ++i;  // resynchronise on the next byte
      continue;
    }
    out.push_back(cp);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

// A hollow box standing in for a character the font lacks (`size` pixels high text).
Glyph boxGlyph(int size) {
  Glyph g;
  g.width = std::max(3, static_cast<int>(std::lround(0.55 * size)));
  g.rows = std::max(4, static_cast<int>(std::lround(0.72 * size)));
  g.left = std::max(1, static_cast<int>(std::lround(0.08 * size)));
  g.top = g.rows;
  g.advance = static_cast<long>(g.width + 2 * g.left) * 64;
  const int t = std::max(1, size / 14);  // stroke
  g.coverage.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.rows), 0);
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.width; ++c)
      if (r < t || r >= g.rows - t || c < t || c >= g.width - t)
        g.coverage[static_cast<std::size_t>(r) * static_cast<std::size_t>(g.width) +
                   static_cast<std::size_t>(c)] = 255;
  return g;
}

// Tells stderr once per process and code point that the font lacks a glyph.
void reportMissingGlyph(const std::string& font, char32_t codePoint) {
  static std::mutex mutex;
  static std::set<char32_t> reported;
  const std::lock_guard lock(mutex);
  if (!reported.insert(codePoint).second) return;
  std::fprintf(stderr, "fleet: font %s has no glyph for U+%04X; drawn as a box\n", font.c_str(),
               static_cast<unsigned>(codePoint));
}

// Fixed 26.6 to whole pixels, rounding to nearest (arithmetic shift floors negatives).
int roundPixels(long v) {
  return static_cast<int>((v + 32) >> 6);
}

}  // namespace

struct TextPainter::Impl {
  std::string path;
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  bool hasKerning = false;
  int currentSize = 0;
  std::map<std::pair<int, char32_t>, Glyph> glyphs;             // per (pixel size, code point)
  std::map<std::tuple<int, unsigned, unsigned>, long> kerning;  // per (size, left, right)

  ~Impl() {
    if (face != nullptr) FT_Done_Face(face);
    if (library != nullptr) FT_Done_FreeType(library);
  }

  void setSize(int pixelSize) {
    if (pixelSize == currentSize) return;
    if (FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixelSize)) != 0) {
      throw std::runtime_error("font " + path + ": cannot use pixel size " +
                               std::to_string(pixelSize));
    }
    currentSize = pixelSize;
  }

  const Glyph& glyph(char32_t codePoint, int pixelSize) {
    const auto key = std::make_pair(pixelSize, codePoint);
    if (auto it = glyphs.find(key); it != glyphs.end()) return it->second;
    setSize(pixelSize);
    Glyph g;
    g.index = FT_Get_Char_Index(face, codePoint);  // 0 when the font lacks it
    if (g.index == 0) {
      reportMissingGlyph(path, codePoint);
      g = boxGlyph(pixelSize);
    } else if (FT_Load_Glyph(face, g.index, FT_LOAD_RENDER) == 0) {
      const FT_GlyphSlot slot = face->glyph;
      const FT_Bitmap& bm = slot->bitmap;
      g.width = static_cast<int>(bm.width);
      g.rows = static_cast<int>(bm.rows);
      g.left = slot->bitmap_left;
      g.top = slot->bitmap_top;
      g.advance = slot->advance.x;
      g.coverage.resize(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.rows));
      for (int r = 0; r < g.rows; ++r) {
        // negative pitch means the rows are stored bottom-up
        const int row = bm.pitch >= 0 ? r : g.rows - 1 - r;
        const unsigned char* src = bm.buffer + static_cast<long>(row) * std::abs(bm.pitch);
        std::copy(src, src + g.width,
                  g.coverage.begin() + static_cast<long>(r) * static_cast<long>(g.width));
      }
    }
    return glyphs.emplace(key, std::move(g)).first->second;
  }

  long kern(unsigned left, unsigned right, int pixelSize) {
    if (!hasKerning || left == 0 || right == 0) return 0;
    const auto key = std::make_tuple(pixelSize, left, right);
    if (auto it = kerning.find(key); it != kerning.end()) return it->second;
    setSize(pixelSize);
    FT_Vector delta{0, 0};
    if (FT_Get_Kerning(face, left, right, FT_KERNING_DEFAULT, &delta) != 0) delta.x = 0;
    kerning.emplace(key, delta.x);
    return delta.x;
  }
};

TextPainter::TextPainter(const std::string& fontPath) : impl_(std::make_unique<Impl>()) {
  impl_->path = fontPath.empty() ? defaultFontPath() : fontPath;
  if (FT_Init_FreeType(&impl_->library) != 0) {
    impl_->library = nullptr;
    throw std::runtime_error("cannot initialise FreeType (needed for " + impl_->path + ")");
  }
  if (FT_New_Face(impl_->library, impl_->path.c_str(), 0, &impl_->face) != 0) {
    impl_->face = nullptr;
    throw std::runtime_error("cannot load font " + impl_->path +
                             " (DejaVu Sans comes with: apt-get install fonts-dejavu-core)");
  }
  impl_->hasKerning = FT_HAS_KERNING(impl_->face);
}

TextPainter::~TextPainter() = default;

std::string TextPainter::defaultFontPath() {
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

void TextPainter::draw(Image& image, const std::string& text, int x, int baseline, int pixelSize,
                       const Rgba& color) const {
  if (pixelSize <= 0 || image.width <= 0 || image.height <= 0) return;
  long pen = static_cast<long>(x) * 64;
  unsigned previous = 0;
  for (const char32_t cp : decodeUtf8(text)) {
    if (cp < 0x20 || cp == 0x7F) continue;  // control characters draw nothing
    const Glyph& g = impl_->glyph(cp, pixelSize);
    pen += impl_->kern(previous, g.index, pixelSize);
    previous = g.index;
    const int left = roundPixels(pen) + g.left;
    const int top = baseline - g.top;
    // clip the bitmap to the image
    const int c0 = std::max(0, -left);
    const int c1 = std::min(g.width, image.width - left);
    const int r0 = std::max(0, -top);
    const int r1 = std::min(g.rows, image.height - top);
    for (int r = r0; r < r1; ++r) {
      const std::uint8_t* cov = g.coverage.data() + static_cast<std::size_t>(r) * g.width;
      for (int c = c0; c < c1; ++c) {
        if (cov[c] == 0) continue;
        blendPixel(image.at(left + c, top + r), color, cov[c] / 255.0f);
      }
    }
    pen += g.advance;
  }
}

bool TextPainter::covers(const std::string& text) const {
  for (const char32_t cp : decodeUtf8(text))
    if (cp >= 0x20 && cp != 0x7F && FT_Get_Char_Index(impl_->face, cp) == 0) return false;
  return true;
}

int TextPainter::measure(const std::string& text, int pixelSize) const {
  if (pixelSize <= 0) return 0;
  long pen = 0;
  unsigned previous = 0;
  for (const char32_t cp : decodeUtf8(text)) {
    if (cp < 0x20 || cp == 0x7F) continue;
    const Glyph& g = impl_->glyph(cp, pixelSize);
    pen += impl_->kern(previous, g.index, pixelSize);
    previous = g.index;
    pen += g.advance;
  }
  return roundPixels(pen);
}

namespace {

// Coverage of pixel (px, py) by a rounded rectangle [x0, x1] x [y0, y1] with corner radius r.
float roundedRectCoverage(int px, int py, double x0, double y0, double x1, double y1, double r) {
  const double cx = (x0 + x1) / 2;
  const double cy = (y0 + y1) / 2;
  const double qx = std::abs(px + 0.5 - cx) - ((x1 - x0) / 2 - r);
  const double qy = std::abs(py + 0.5 - cy) - ((y1 - y0) / 2 - r);
  const double outside = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
  const double d = outside + std::min(std::max(qx, qy), 0.0) - r;  // signed distance
  return static_cast<float>(std::clamp(0.5 - d, 0.0, 1.0));
}

}  // namespace

int textAscent(int size) {
  return static_cast<int>(std::ceil(0.93 * size));
}

int textDescent(int size) {
  return static_cast<int>(std::ceil(0.24 * size));
}

int textLineHeight(int size) {
  return static_cast<int>(std::ceil(1.17 * size));
}

void drawHud(Image& image, const std::vector<std::string>& lines, const TextPainter& text) {
  if (lines.empty() || image.width <= 0 || image.height <= 0) return;
  const int h = image.height;
  const int bigSize = std::max(13, h / 32);
  const int smallSize = std::max(11, h / 44);
  const int margin = std::max(4, h / 100);
  const int pad = std::max(4, h / 80);
  const double radius = std::max(3, h / 160);
  // lines 1.3 em apart

  std::vector<int> baselines;
  int width = 0;
  int y = margin + pad;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int size = i == 0 ? bigSize : smallSize;
    if (i == 0) {
      y += textAscent(size);
    } else {
      y += static_cast<int>(std::lround(1.3 * size)) + (i == 1 ? smallSize / 4 : 0);
    }
    baselines.push_back(y);
    // the first line is drawn twice, one pixel apart, as a cheap bold
    width = std::max(width, text.measure(lines[i], size) + (i == 0 ? 1 : 0));
  }
  const double x0 = margin;
  const double y0 = margin;
  const double x1 = margin + 2 * pad + width;
  const double y1 = baselines.back() + textDescent(lines.size() > 1 ? smallSize : bigSize) + pad;

  const Rgba panel{0.07f, 0.08f, 0.10f, 0.62f};
  const int px1 = std::min(image.width, static_cast<int>(std::ceil(x1)));
  const int py1 = std::min(image.height, static_cast<int>(std::ceil(y1)));
  for (int py = margin; py < py1; ++py) {
    for (int px = margin; px < px1; ++px) {
      const float cov = roundedRectCoverage(px, py, x0, y0, x1, y1, radius);
      if (cov > 0.0f) blendPixel(image.at(px, py), panel, cov);
    }
  }

  const Rgba ink{0.96f, 0.96f, 0.97f, 1.0f};
  const int textX = margin + pad;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i == 0) {
      text.draw(image, lines[i], textX, baselines[i], bigSize, ink);
      if (bigSize >= 16) text.draw(image, lines[i], textX + 1, baselines[i], bigSize, ink);
    } else {
      text.draw(image, lines[i], textX, baselines[i], smallSize, ink);
    }
  }
}

}  // namespace fleet
