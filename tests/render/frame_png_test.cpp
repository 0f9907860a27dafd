#include "fleet/render/frame_png.hpp"

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "fleet/render/image.hpp"

namespace fleet {
namespace {

std::filesystem::path framePngScratchDir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fleet_frame_png_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// Mostly flat (like a frame: long runs compress) with a pattern that changes every channel.
Image frameLike(int width, int height, int seed) {
  Image image = Image::filled(width, height, 200, 201, 202);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; x += 3) {
      std::uint8_t* p = image.at(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7 + y + seed);
      p[1] = static_cast<std::uint8_t>(y * 13 + x * 3);
      p[2] = static_cast<std::uint8_t>((x ^ y) * 5);
      p[3] = static_cast<std::uint8_t>(x + y);  // dropped: RGB files
    }
  }
  return image;
}

// Decodes with libpng (readPng) and checks every RGB value; alpha reads back 255.
void expectDecodesTo(const std::vector<std::uint8_t>& png, const Image& image,
                     const std::string& name) {
  const auto path = framePngScratchDir() / name;
  writePngBytes(png, path.string());
  const PngInfo info = readPng(path.string());
  EXPECT_EQ(info.colorType, PNG_COLOR_TYPE_RGB);
  EXPECT_EQ(info.bitDepth, 8);
  ASSERT_EQ(info.image.width, image.width);
  ASSERT_EQ(info.image.height, image.height);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(info.image.at(x, y)[c], image.at(x, y)[c]) << x << "," << y << " c" << c;
      }
      ASSERT_EQ(info.image.at(x, y)[3], 255);
    }
  }
}

TEST(FramePng, DecodesToTheSamePixelsAsEncodePng) {
  // 37 rows: two whole bands and a short one
  const Image image = frameLike(45, 37, 0);
  FramePngEncoder encoder;
  const std::vector<std::uint8_t> png = encoder.encode(image);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png_sig_cmp(png.data(), 0, 8), 0);
  expectDecodesTo(png, image, "single.png");
  EXPECT_EQ(encoder.bandsCompressed(), 3u);
}

TEST(FramePng, OnlyBandsWithChangedRowsAreCompressedAgain) {
  const int bands = 5;
  Image image = frameLike(40, FramePngEncoder::kBandRows * bands, 1);
  FramePngEncoder encoder;
  encoder.encode(image);
  EXPECT_EQ(encoder.bandsCompressed(), 5u);
  encoder.encode(image);  // the same image: nothing compressed
  EXPECT_EQ(encoder.bandsCompressed(), 5u);

  // a row inside band 1: that band alone
  image.at(3, FramePngEncoder::kBandRows + 4)[1] ^= 0x55;
  std::vector<std::uint8_t> png = encoder.encode(image);
  EXPECT_EQ(encoder.bandsCompressed(), 6u);
  expectDecodesTo(png, image, "inner_row.png");

  // the last row of band 2: band 2 alone (rows are not filtered against the row above)
  image.at(0, 3 * FramePngEncoder::kBandRows - 1)[2] ^= 0x0f;
  png = encoder.encode(image);
  EXPECT_EQ(encoder.bandsCompressed(), 7u);
  expectDecodesTo(png, image, "band_edge.png");

  // alpha alone changed: compressed again (rows are compared whole), same PNG bytes
  image.at(5, 0)[3] ^= 0xff;
  const std::vector<std::uint8_t> before = png;
  png = encoder.encode(image);
  EXPECT_EQ(encoder.bandsCompressed(), 8u);
  EXPECT_EQ(png, before);
}

TEST(FramePng, BytesDependOnlyOnThePixels) {
  const Image first = frameLike(64, 50, 2);
  Image second = first;
  for (int x = 10; x < 30; ++x) second.at(x, 20)[0] = 7;  // one row differs
  Image third = frameLike(64, 50, 9);                     // every row differs

  FramePngEncoder sequence;  // sees first, second, third, then first again
  const auto s1 = sequence.encode(first);
  const auto s2 = sequence.encode(second);
  const auto s3 = sequence.encode(third);
  const auto s4 = sequence.encode(first);
  EXPECT_NE(s1, s2);
  EXPECT_EQ(s4, s1);
  FramePngEncoder fresh2;
  EXPECT_EQ(fresh2.encode(second), s2);
  FramePngEncoder fresh3;
  EXPECT_EQ(fresh3.encode(third), s3);
  expectDecodesTo(s2, second, "second.png");
  expectDecodesTo(s3, third, "third.png");
}

TEST(FramePng, ANewSizeStartsAfresh) {
  FramePngEncoder encoder;
  encoder.encode(frameLike(30, 20, 0));
  const Image other = frameLike(20, 30, 0);
  const std::vector<std::uint8_t> png = encoder.encode(other);
  expectDecodesTo(png, other, "resized.png");
  FramePngEncoder fresh;
  EXPECT_EQ(fresh.encode(other), png);
}

TEST(FramePng, WriteReplacesTheFileWhole) {
  const Image image = frameLike(16, 16, 3);
  const auto path = framePngScratchDir() / "written.png";
  FramePngEncoder encoder;
  encoder.write(Image::filled(16, 16, 1, 2, 3), path.string());
  encoder.write(image, path.string());
  const PngInfo info = readPng(path.string());
  EXPECT_EQ(info.image.rgba[0], image.rgba[0]);
  EXPECT_EQ(info.image.at(15, 15)[2], image.at(15, 15)[2]);
  EXPECT_THROW(encoder.write(image, (framePngScratchDir() / "missing" / "x.png").string()),
               std::runtime_error);
}

TEST(FramePng, RejectsAnEmptyOrInconsistentImage) {
  FramePngEncoder encoder;
  EXPECT_THROW(encoder.encode(Image{}), std::invalid_argument);
  Image bad = Image::filled(4, 4, 0, 0, 0);
  bad.rgba.pop_back();
  EXPECT_THROW(encoder.encode(bad), std::invalid_argument);
}

}  // namespace
}  // namespace fleet
