// Fuzzes the heightmap path: decodeGrayPng (readGrayPng's decoder) on the bytes, then, for
// an image it accepts, the world loader's conversion of it into elevations (a world whose
// grid has the image's size). decodeGrayPng may only throw std::runtime_error, the loader
// only InputError; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fleet/core/diagnostic.hpp"
#include "fleet/render/image.hpp"
#include "fleet/world/world_loader.hpp"

namespace {
constexpr std::size_t kMaxInput = 64 * 1024;
constexpr int kMaxWorldSide = 256;  // larger images are decoded but not put into a world
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxInput) return 0;
  fleet::GrayImage image;
  try {
    image = fleet::decodeGrayPng(data, size, "fuzz.png");
  } catch (const std::runtime_error&) {
    return 0;
  }
  if (image.width < 1 || image.height < 1 || image.width > kMaxWorldSide ||
      image.height > kMaxWorldSide)
    return 0;
  // the png key must name an existing file; the reader hands back the fuzzed image instead
  static const std::string path = std::string(FLEET_SOURCE_DIR) + "/worlds/fuzz.yaml";
  const std::string w = std::to_string(image.width);
  const std::string h = std::to_string(image.height);
  const std::string yaml = "grid: {width: " + w + ", height: " + h +
                           "}\n"
                           "terrain:\n"
                           "  heightmap: {png: hills_heightmap.png, scale: 0.5, offset: -3}\n"
                           "robots:\n"
                           "  - {name: a, start: [0, 0], goal: [" +
                           std::to_string(image.width - 1) + ", " +
                           std::to_string(image.height - 1) + "]}\n";
  fleet::WorldLoadOptions options;
  options.readHeightmap = [&image](const std::string&) { return image; };
  try {
    fleet::parseWorld(yaml, path, options);
  } catch (const fleet::InputError&) {
  }
  return 0;
}
