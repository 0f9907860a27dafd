#pragma once

// The world module's view of a heightmap image: plain samples, decoded elsewhere (only
// render/ sees libpng), handed to the loader through WorldLoadOptions.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fleet {

/// A decoded grayscale image: `width` x `height` samples, row 0 at the TOP of the picture.
struct GrayImage {
  int width = 0;                       ///< pixels
  int height = 0;                      ///< pixels
  int bitDepth = 16;                   ///< 8 or 16: samples are 0..255 or 0..65535
  std::vector<std::uint16_t> samples;  ///< width * height, row-major, top row first
};

/// Decodes the grayscale image at a path; throws std::runtime_error naming the path and why.
using HeightmapReader = std::function<GrayImage(const std::string& path)>;

/// How loadWorld reaches services outside the world module.
struct WorldLoadOptions {
  /// Reads `terrain.heightmap.png`; empty: a world with a heightmap is rejected.
  HeightmapReader readHeightmap;
};

}  // namespace fleet
