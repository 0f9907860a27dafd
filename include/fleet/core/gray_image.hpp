#pragma once

// A decoded grayscale image as plain samples: what render/'s PNG decoder (readGrayPng) gives
// and what the world loader reads a terrain heightmap from, so that neither module needs
// the other (only render/ sees libpng; world/ takes the decoder as a HeightmapReader).

#include <cstdint>
#include <vector>

namespace fleet {

/// A decoded grayscale image: `width` x `height` samples, row 0 at the TOP of the picture.
struct GrayImage {
  int width = 0;                       ///< pixels
  int height = 0;                      ///< pixels
  int bitDepth = 16;                   ///< 8 or 16: samples are 0..255 or 0..65535
  std::vector<std::uint16_t> samples;  ///< width * height, row-major, top row first
};

}  // namespace fleet
