#include "fleet/render/text.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

namespace fleet {
namespace {

const Rgba kBlack{0, 0, 0, 1};

int changedPixels(const Image& a, const Image& b) {
  int n = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t* p = a.at(x, y);
      const std::uint8_t* q = b.at(x, y);
      if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2] || p[3] != q[3]) ++n;
    }
  }
  return n;
}

TEST(TextPainter, DrawingChangesPixels) {
  const TextPainter text;
  const Image blank = Image::filled(200, 60, 255, 255, 255);
  Image image = blank;
  text.draw(image, "Fleet", 10, 40, 24, kBlack);
  const int changed = changedPixels(blank, image);
  EXPECT_GT(changed, 50);
  // anti-aliased: some pixels are neither white nor black
  bool grey = false;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    if (image.rgba[i] > 20 && image.rgba[i] < 235) grey = true;
  }
  EXPECT_TRUE(grey);
  // nothing above the ascender or left of the pen
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < image.width; ++x) EXPECT_EQ(image.at(x, y)[0], 255);
  }
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < 9; ++x) EXPECT_EQ(image.at(x, y)[0], 255);
  }
}

TEST(TextPainter, MeasureGrowsWithText) {
  const TextPainter text;
  const int w = text.measure("W", 20);
  EXPECT_GT(w, 0);
  EXPECT_GT(text.measure("WW", 20), w);
  EXPECT_GT(text.measure("W", 40), w);
  EXPECT_EQ(text.measure("", 20), 0);
  // the drawn ink lies within [x, x + measure] (plus a pixel of overhang)
  Image image = Image::filled(300, 60, 255, 255, 255);
  const int x = 20;
  const int width = text.measure("Fleet run", 24);
  text.draw(image, "Fleet run", x, 40, 24, kBlack);
  int minX = image.width, maxX = -1;
  for (int yy = 0; yy < image.height; ++yy) {
    for (int xx = 0; xx < image.width; ++xx) {
      if (image.at(xx, yy)[0] != 255) minX = std::min(minX, xx), maxX = std::max(maxX, xx);
    }
  }
  EXPECT_GE(minX, x - 1);
  EXPECT_LE(maxX, x + width + 1);
}

TEST(TextPainter, DecodesUtf8Symbols) {
  const TextPainter text;
  // ×, →, Δ, ° and Latin-1 letters each take space and draw something
  for (const char* s : {"\xC3\x97", "\xE2\x86\x92", "\xCE\x94", "\xC2\xB0", "\xC3\xA9"}) {
    EXPECT_GT(text.measure(s, 20), 0) << s;
    const Image blank = Image::filled(40, 40, 255, 255, 255);
    Image image = blank;
    text.draw(image, s, 5, 28, 20, kBlack);
    EXPECT_GT(changedPixels(blank, image), 5) << s;
  }
  // a two-byte character is one glyph, not two
  EXPECT_LT(text.measure("\xC3\xA9", 20), text.measure("ee", 20));
  // malformed UTF-8 neither crashes nor hangs
  Image image = Image::filled(60, 40, 255, 255, 255);
  text.draw(image, "a\xC3\xFF\xE2\x86", 5, 28, 20, kBlack);
  EXPECT_GT(text.measure("\xF0\x9F", 20), 0);
}

TEST(TextPainter, NeverWritesOutsideTheImage) {
  const TextPainter text;
  // text hanging over every edge: no crash, and the clip region stays untouched
  Image image = Image::filled(64, 32, 255, 255, 255);
  text.draw(image, "Fleet Fleet", 50, 20, 24, kBlack);
  text.draw(image, "Fleet", -30, 10, 24, kBlack);
  text.draw(image, "Fleet", 10, 40, 24, kBlack);
  text.draw(image, "Fleet", 10, 2, 24, kBlack);
  text.draw(image, "Fleet", 1000, -1000, 24, kBlack);
  EXPECT_EQ(image.rgba.size(), 64u * 32u * 4u);

  // text starting near the right edge: clipped there, nothing wraps into other columns
  Image wide = Image::filled(100, 40, 255, 255, 255);
  text.draw(wide, "WWWW", 90, 30, 24, kBlack);
  for (int y = 0; y < wide.height; ++y) {
    for (int x = 0; x < 89; ++x) ASSERT_EQ(wide.at(x, y)[0], 255) << x << "," << y;
  }
  bool inkAtRightEdge = false;
  for (int y = 0; y < wide.height; ++y) inkAtRightEdge |= wide.at(99, y)[0] != 255;
  EXPECT_TRUE(inkAtRightEdge);
}

TEST(TextPainter, Deterministic) {
  const TextPainter a;
  const TextPainter b;
  Image one = Image::filled(220, 60, 30, 40, 50);
  Image two = one;
  Image three = one;
  a.draw(one, "Jay \xE2\x86\x92 (20, 20)", 4, 40, 22, Rgba{1, 0.5f, 0.2f, 0.8f});
  a.draw(two, "Jay \xE2\x86\x92 (20, 20)", 4, 40, 22, Rgba{1, 0.5f, 0.2f, 0.8f});
  b.draw(three, "Jay \xE2\x86\x92 (20, 20)", 4, 40, 22, Rgba{1, 0.5f, 0.2f, 0.8f});
  EXPECT_EQ(one.rgba, two.rgba);
  EXPECT_EQ(one.rgba, three.rgba);
}

TEST(TextPainter, MissingFontThrowsNamingThePath) {
  const std::string path = "/nonexistent/fonts/NoSuchFont.ttf";
  try {
    const TextPainter text(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("fonts-dejavu-core"), std::string::npos) << what;
  }
}

TEST(Hud, DarkensTopLeftAndLeavesTheRestAlone) {
  const TextPainter text;
  for (const int size : {800, 256}) {
    const Image blank = Image::filled(size, size, 220, 220, 220);
    Image image = blank;
    drawHud(image, {"crossing", "t = 9.5 s", "Jay: moving", "Stella: halted"}, text);
    // the panel: the pixel just inside the top-left corner is darker
    const int p = size / 50;
    EXPECT_LT(image.at(p, p)[0], 150) << size;
    // white text on it
    int light = 0;
    for (int y = 0; y < size / 4; ++y) {
      for (int x = 0; x < size / 2; ++x) light += image.at(x, y)[0] > 200;
    }
    EXPECT_GT(light, 20) << size;
    // the bottom-right quarter is untouched
    for (int y = size / 2; y < size; ++y) {
      for (int x = size / 2; x < size; ++x) ASSERT_EQ(image.at(x, y)[0], 220) << size;
    }
  }
}

TEST(Hud, EmptyLinesDrawNothing) {
  const TextPainter text;
  const Image blank = Image::filled(100, 100, 10, 20, 30);
  Image image = blank;
  drawHud(image, std::vector<std::string>{}, text);
  EXPECT_EQ(image.rgba, blank.rgba);
}

}  // namespace
}  // namespace fleet
