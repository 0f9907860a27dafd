// readGrayPng / encodeGrayPng: 8- and 16-bit round trips, and every file the heightmap
// reader must refuse with a message (never a crash); the same refusals through loadWorld are
// tests/world/heightmap_test.cpp's.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "fleet/core/diagnostic.hpp"
#include "fleet/render/image.hpp"
#include "support/thrown_error.hpp"

namespace fleet {
namespace {

class GrayPng : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("fleet_gray_png_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::vector<std::uint8_t>& bytes) const {
    std::ofstream out(path(name), std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    return path(name);
  }
  // the message readGrayPng throws for `file`, or a marker
  static std::string errorOf(const std::string& file) {
    return testing::thrownError<std::runtime_error>([&] { readGrayPng(file); });
  }

  const GrayImage sixteen{3, 2, 16, {0, 1, 256, 40000, 65534, 65535}};

 private:
  std::filesystem::path dir_;
};

TEST_F(GrayPng, SixteenBitRoundTripKeepsEverySampleAndTheTopRowFirst) {
  const GrayImage back = readGrayPng(write("h.png", encodeGrayPng(sixteen)));
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.bitDepth, 16);
  EXPECT_EQ(back.samples, sixteen.samples);
  const PngInfo info = readPng(path("h.png"));  // an ordinary decoder agrees on the layout
  EXPECT_EQ(info.colorType, 0);
  EXPECT_EQ(info.bitDepth, 16);
  EXPECT_EQ(info.image.at(2, 1)[0], 255);  // 65535 at the bottom right
  EXPECT_EQ(info.image.at(0, 0)[0], 0);
}

TEST_F(GrayPng, EightBitRoundTrip) {
  const GrayImage eight{2, 2, 8, {0, 7, 128, 255}};
  const GrayImage back = readGrayPng(write("h.png", encodeGrayPng(eight)));
  EXPECT_EQ(back.bitDepth, 8);
  EXPECT_EQ(back.samples, eight.samples);
  EXPECT_THROW(encodeGrayPng(GrayImage{1, 1, 8, {256}}), std::invalid_argument);
}

TEST_F(GrayPng, RefusesWhatIsNotAPlainGrayscalePng) {
  EXPECT_EQ(errorOf(path("none.png")),
            "cannot open PNG " + path("none.png") + ": No such file or directory");
  EXPECT_EQ(errorOf(write("text.png", {'h', 'e', 'l', 'l', 'o'})),
            "not a PNG file: " + path("text.png"));
  writePng(Image::filled(3, 2, 10, 20, 30), path("rgb.png"));
  EXPECT_EQ(errorOf(path("rgb.png")),
            "PNG " + path("rgb.png") + ": it is an RGB image, expected grayscale without alpha");
}

TEST_F(GrayPng, TruncatedAndCorruptFilesGiveMessages) {
  const std::vector<std::uint8_t> good = encodeGrayPng(sixteen);
  for (std::size_t keep : {std::size_t{8}, std::size_t{20}, std::size_t{40}, good.size() - 13}) {
    SCOPED_TRACE(keep);
    const std::string file =
        write("cut.png", std::vector<std::uint8_t>(good.begin(), good.begin() + keep));
    const std::string message = errorOf(file);
    EXPECT_EQ(message, "cannot read PNG " + file + ": the file ends too early (Read Error)");
  }
  // every byte after the signature flipped in turn: a clean refusal or (ancillary bits) a
  // decode, never a crash
  int refused = 0;
  for (std::size_t i = 8; i < good.size(); ++i) {
    std::vector<std::uint8_t> bad = good;
    bad[i] ^= 0x5a;
    const std::string message = errorOf(write("bad.png", bad));
    if (message != "no error") ++refused;
  }
  EXPECT_GT(refused, static_cast<int>(good.size()) / 2);
  std::vector<std::uint8_t> crc = good;
  crc[good.size() - 20] ^= 0xff;  // inside IDAT's data or CRC
  EXPECT_NE(errorOf(write("crc.png", crc)), "no error");
}

}  // namespace
}  // namespace fleet
