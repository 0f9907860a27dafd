// terrain.heightmap and terrain.max_slope: orientation, scale and offset, 8 and 16 bits, and
// every rejection, with an in-memory reader (the PNG decoder itself is tested in render/),
// and the decoder's refusals as located world errors.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fleet/core/diagnostic.hpp"
#include "fleet/render/image.hpp"
#include "fleet/world/world_loader.hpp"
#include "support/thrown_error.hpp"

namespace fleet {
namespace {

// a scratch directory with an (empty) heightmap file and a world next to it
class HeightmapWorld : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("fleet_heightmap_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "h.png") << "stand-in: the reader below does not open it";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string worldPath() const { return (dir_ / "w.yaml").string(); }
  std::string pngPath() const { return (dir_ / "h.png").string(); }

  // a 3x2 world whose terrain block is `terrain` (one line, indented by the caller)
  WorldSpec load(const std::string& terrain) const {
    const std::string yaml = "grid: {width: 3, height: 2, cell_size: 0.5}\n" + terrain +
                             "robots:\n  - {name: a, start: [0, 0], goal: [2, 1]}\n";
    return parseWorld(yaml, worldPath(), options);
  }
  std::string errorOf(const std::string& terrain) const {
    return testing::thrownError([&] { load(terrain); });
  }

  // the reader hands out `image` and remembers the path it was asked for
  GrayImage image{3, 2, 16, {100, 200, 300, 1000, 2000, 65535}};
  mutable std::string askedFor;
  WorldLoadOptions options{[this](const std::string& path) {
    askedFor = path;
    return image;
  }};

 private:
  std::filesystem::path dir_;
};

TEST_F(HeightmapWorld, TopPngRowIsTheTopGridRowAndScaleAndOffsetApply) {
  const WorldSpec w =
      load("terrain:\n  heightmap: {png: h.png, scale: 0.01, offset: -2}\n  max_slope: 0.75\n");
  EXPECT_EQ(askedFor, pngPath());  // resolved against the world's directory
  EXPECT_EQ(w.heightmapPath, pngPath());
  // PNG row 0 (100, 200, 300) is y = 1; row 1 (1000, 2000, 65535) is y = 0
  EXPECT_DOUBLE_EQ(w.elevation.at(0, 1), -2 + 0.01 * 100);
  EXPECT_DOUBLE_EQ(w.elevation.at(2, 1), -2 + 0.01 * 300);
  EXPECT_DOUBLE_EQ(w.elevation.at(0, 0), -2 + 0.01 * 1000);
  EXPECT_DOUBLE_EQ(w.elevation.at(2, 0), -2 + 0.01 * 65535);
  EXPECT_DOUBLE_EQ(w.weights.maxSlope, 0.75);
  EXPECT_DOUBLE_EQ(w.cellSize, 0.5);
}

TEST_F(HeightmapWorld, EightBitSamplesAndDefaultOffset) {
  image = GrayImage{3, 2, 8, {0, 1, 2, 253, 254, 255}};
  const WorldSpec w = load("terrain:\n  heightmap: {png: h.png, scale: 2}\n");
  EXPECT_DOUBLE_EQ(w.elevation.at(1, 1), 2.0);
  EXPECT_DOUBLE_EQ(w.elevation.at(2, 0), 510.0);
  EXPECT_TRUE(std::isinf(w.weights.maxSlope));  // no limit unless given
}

TEST_F(HeightmapWorld, MaxSlopeWorksWithInlineElevation) {
  const WorldSpec w = load("terrain:\n  elevation: [[0, 1, 2], [0, 0, 0]]\n  max_slope: 2\n");
  EXPECT_DOUBLE_EQ(w.elevation.at(2, 0), 2.0);
  EXPECT_DOUBLE_EQ(w.weights.maxSlope, 2.0);
}

TEST_F(HeightmapWorld, AbsolutePathIsUsedAsGiven) {
  load("terrain:\n  heightmap: {png: " + pngPath() + ", scale: 1}\n");
  EXPECT_EQ(askedFor, pngPath());
}

TEST_F(HeightmapWorld, Rejections) {
  const std::string f = worldPath();
  EXPECT_EQ(errorOf("terrain:\n  heightmap: {png: none.png, scale: 1}\n"),
            f + ":3:20: terrain.heightmap.png: cannot open heightmap file \"" +
                (std::filesystem::path(pngPath()).parent_path() / "none.png").string() + "\"");
  EXPECT_EQ(errorOf("terrain:\n  heightmap: {png: \"\", scale: 1}\n"),
            f + ":3:20: terrain.heightmap.png: expected the path of a grayscale PNG file, found "
                "\"\"");
  image.width = 4;
  image.samples.resize(8);
  EXPECT_EQ(errorOf("terrain:\n  heightmap: {png: h.png, scale: 1}\n"),
            f + ":3:20: terrain.heightmap.png: heightmap \"" + pngPath() +
                "\" is 4x2 pixels; expected the grid's 3x2");
  image = GrayImage{3, 2, 4, {0, 1, 2, 3, 4, 5}};
  EXPECT_EQ(errorOf("terrain:\n  heightmap: {png: h.png, scale: 1}\n"),
            f + ":3:20: terrain.heightmap.png: heightmap \"" + pngPath() +
                "\" has 4-bit samples; expected 8- or 16-bit grayscale");
}

TEST_F(HeightmapWorld, ReaderFailuresNameTheField) {
  options.readHeightmap = [](const std::string& path) -> GrayImage {
    throw std::runtime_error("cannot read PNG " + path + ": IDAT: CRC error");
  };
  EXPECT_EQ(errorOf("terrain:\n  heightmap: {png: h.png, scale: 1}\n"),
            worldPath() + ":3:20: terrain.heightmap.png: cannot read heightmap: cannot read PNG " +
                pngPath() + ": IDAT: CRC error");
  options.readHeightmap = nullptr;
  EXPECT_EQ(errorOf("terrain:\n  heightmap: {png: h.png, scale: 1}\n"),
            worldPath() +
                ":3:20: terrain.heightmap.png: this program was built without a heightmap "
                "reader; use `fleet` to load \"" +
                pngPath() + "\"");
}

TEST_F(HeightmapWorld, KeyRejections) {
  const std::string f = worldPath();
  EXPECT_EQ(errorOf("terrain:\n  elevation: [[0, 0, 0], [0, 0, 0]]\n"
                    "  heightmap: {png: h.png, scale: 1}\n"),
            f + ":4:14: terrain: give either \"elevation\" or \"heightmap\", not both");
  EXPECT_EQ(errorOf("terrain:\n  max_slope: 1\n"),
            f + ":3:3: terrain: missing required key \"elevation\" or \"heightmap\"");
  EXPECT_EQ(errorOf("terrain:\n  heightmap: {png: h.png}\n"),
            f + ":3:14: terrain.heightmap: missing required key \"scale\"");
  EXPECT_EQ(
      errorOf("terrain:\n  heightmap: {png: h.png, scale: 0}\n"),
      f + ":3:34: terrain.heightmap.scale: must be a finite number > 0 and <= 100000, found 0");
  EXPECT_EQ(
      errorOf("terrain:\n  heightmap: {png: h.png, scale: -1}\n"),
      f + ":3:34: terrain.heightmap.scale: must be a finite number > 0 and <= 100000, found -1");
  EXPECT_EQ(errorOf("terrain:\n  heightmap: {png: h.png, scale: \"1\"}\n"),
            f + ":3:34: terrain.heightmap.scale: expected a number, found the string \"1\"");
  EXPECT_EQ(errorOf("terrain:\n  heightmap: {png: h.png, scale: 1, ofset: 2}\n"),
            f + ":3:37: terrain.heightmap: unknown key \"ofset\" (did you mean \"offset\"?)");
  EXPECT_EQ(errorOf("terrain:\n  heightmap: {png: h.png, scale: 10}\n"),
            f + ":3:14: terrain.heightmap: offset + scale * sample is 655350 m at pixel (2,1); "
                "elevations must be in [-100000, 100000]");
  EXPECT_EQ(errorOf("terrain:\n  heightmap: {png: h.png, scale: 1}\n  max_slope: 0\n"),
            f + ":4:14: terrain.max_slope: must be a finite number > 0 and <= 1000000, found 0");
  EXPECT_EQ(errorOf("terrain:\n  heightmap: {png: h.png, scale: 1}\n  max_slpe: 1\n"),
            f + ":4:3: terrain: unknown key \"max_slpe\" (did you mean \"max_slope\"?)");
}

// render/'s PNG decoder, as `fleet` loads worlds: its refusals inside the world's located
// errors (file, line, column, field)
TEST_F(HeightmapWorld, PngDecoderErrorsNameFileLineColumnAndField) {
  options.readHeightmap = readGrayPng;
  auto write = [&](const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(pngPath(), std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  };
  const std::string terrain = "terrain:\n  heightmap: {png: h.png, scale: 1}\n";
  const std::string at = worldPath() + ":3:20: terrain.heightmap.png: ";
  const std::vector<std::uint8_t> good = encodeGrayPng(image);
  write(good);
  EXPECT_EQ(errorOf(terrain), "no error");
  writePng(Image::filled(3, 2, 1, 2, 3), pngPath());
  EXPECT_EQ(errorOf(terrain), at + "cannot read heightmap: PNG " + pngPath() +
                                  ": it is an RGB image, expected grayscale without alpha");
  write(encodeGrayPng(GrayImage{4, 2, 8, {0, 0, 0, 0, 0, 0, 0, 0}}));
  EXPECT_EQ(errorOf(terrain),
            at + "heightmap \"" + pngPath() + "\" is 4x2 pixels; expected the grid's 3x2");
  write(std::vector<std::uint8_t>(good.begin(), good.begin() + 45));
  const std::string cut = errorOf(terrain);
  EXPECT_EQ(cut.rfind(at + "cannot read heightmap: cannot read PNG " + pngPath() + ": ", 0), 0u)
      << cut;
  std::filesystem::remove(pngPath());
  EXPECT_EQ(errorOf(terrain), at + "cannot open heightmap file \"" + pngPath() + "\"");
}

}  // namespace
}  // namespace fleet
