#include "fleet/render/image.hpp"

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace fleet {
namespace {

std::filesystem::path scratchDir() {
  const auto dir =
      std::filesystem::temp_directory_path() / ("fleet_image_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// A deterministic pattern that exercises every channel value.
Image pattern(int width, int height) {
  Image image = Image::filled(width, height, 0, 0, 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.at(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7 + y);
      p[1] = static_cast<std::uint8_t>(y * 13 + x * 3);
      p[2] = static_cast<std::uint8_t>((x ^ y) * 5);
      p[3] = static_cast<std::uint8_t>(x + y);  // dropped by encodePng
    }
  }
  return image;
}

TEST(Image, FilledSetsEveryPixel) {
  const Image image = Image::filled(3, 2, 10, 20, 30, 40);
  ASSERT_EQ(image.rgba.size(), 3u * 2u * 4u);
  EXPECT_EQ(image.at(2, 1)[0], 10);
  EXPECT_EQ(image.at(2, 1)[1], 20);
  EXPECT_EQ(image.at(2, 1)[2], 30);
  EXPECT_EQ(image.at(2, 1)[3], 40);
}

TEST(Image, PngRoundTripIsExactRgb) {
  const Image image = pattern(37, 23);
  const auto path = scratchDir() / "round_trip.png";
  writePng(image, path.string());
  const PngInfo info = readPng(path.string());
  EXPECT_EQ(info.width, 37);
  EXPECT_EQ(info.height, 23);
  EXPECT_EQ(info.colorType, PNG_COLOR_TYPE_RGB);
  EXPECT_EQ(info.bitDepth, 8);
  ASSERT_EQ(info.image.width, 37);
  ASSERT_EQ(info.image.height, 23);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(info.image.at(x, y)[c], image.at(x, y)[c]) << x << "," << y << " c" << c;
      }
      ASSERT_EQ(info.image.at(x, y)[3], 255);  // RGB files read back opaque
    }
  }
  // No temporary file is left behind.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path())) {
    if (entry.path().filename().string().rfind("round_trip", 0) == 0) ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(Image, EncodeStartsWithThePngSignature) {
  const auto bytes = encodePng(Image::filled(4, 4, 1, 2, 3));
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(png_sig_cmp(bytes.data(), 0, 8), 0);
}

TEST(Image, EncodeRejectsAnInconsistentImage) {
  Image image = Image::filled(4, 4, 0, 0, 0);
  image.rgba.pop_back();
  EXPECT_THROW(encodePng(image), std::runtime_error);
  EXPECT_THROW(encodePng(Image{}), std::runtime_error);
}

TEST(Image, WritePngToAnUnwritableDirectoryNamesThePath) {
  const std::string path = "/nonexistent_fleet_dir/sub/frame.png";
  try {
    writePng(Image::filled(2, 2, 0, 0, 0), path);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("No such file"), std::string::npos) << message;
  }
}

TEST(Image, ReadPngOfANonPngThrows) {
  const auto path = scratchDir() / "not_a_png.png";
  std::ofstream(path) << "this is not a PNG file, just text\n";
  try {
    readPng(path.string());
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(readPng((scratchDir() / "missing.png").string()), std::runtime_error);
}

TEST(Image, ReadPngOfATruncatedFileThrows) {
  const auto bytes = encodePng(pattern(64, 64));
  const auto path = scratchDir() / "truncated.png";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size() / 2));
  EXPECT_THROW(readPng(path.string()), std::runtime_error);
}

}  // namespace
}  // namespace fleet
