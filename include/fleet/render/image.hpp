#pragma once

// An RGBA8 image in memory and its PNG form (libpng, only in src/render/).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fleet/core/gray_image.hpp"

namespace fleet {

/// 8-bit RGBA pixels, rows top-down (row 0 is the top of the picture).
struct Image {
  int width = 0;                   ///< pixels
  int height = 0;                  ///< pixels
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes

  /// A width x height image filled with one colour.
  static Image filled(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                      std::uint8_t a = 255);
  /// Pointer to the pixel at column x, row y (top-down).
  std::uint8_t* at(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  /// Pointer to the pixel at column x, row y (top-down).
  const std::uint8_t* at(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

/// Encodes an image as an RGB PNG (alpha dropped) with zlib level 1 and the "up" filter
/// (fast; the default filter search costs ~3x more for frames like ours).
std::vector<std::uint8_t> encodePng(const Image& image);
/// Writes encodePng(image) to `path` whole or not at all (writeFileAtomically, without an
/// fsync); throws std::runtime_error naming the path and the OS error.
void writePng(const Image& image, const std::string& path);
/// Writes encoded PNG bytes to `path` the same way.
void writePngBytes(const std::vector<std::uint8_t>& bytes, const std::string& path);

/// What readPng found in a PNG file.
struct PngInfo {
  int width = 0;      ///< pixels
  int height = 0;     ///< pixels
  int colorType = 0;  ///< libpng colour type (PNG_COLOR_TYPE_RGB = 2)
  int bitDepth = 0;   ///< bits per channel
  Image image;        ///< the pixels as RGBA (alpha 255 when the file has none)
};
/// Reads a PNG back with libpng (for tests and tools); throws std::runtime_error on error.
PngInfo readPng(const std::string& path);

/// Reads an 8- or 16-bit grayscale PNG (a terrain heightmap; a HeightmapReader), samples
/// as stored, row 0 at the top. Throws std::runtime_error naming the path and the reason
/// for anything else: a missing file, colour or alpha, other bit depths, a corrupt or
/// truncated file, more than 16384 pixels a side or 4096 x 4096 pixels in all.
GrayImage readGrayPng(const std::string& path);
/// readGrayPng on PNG bytes in memory (`name` stands for the file in messages): the same
/// checks and the same std::runtime_error messages.
GrayImage decodeGrayPng(const std::uint8_t* data, std::size_t size, const std::string& name);
/// Encodes an 8- or 16-bit grayscale PNG (bitDepth 8: samples must be <= 255); throws
/// std::invalid_argument on a bad image.
std::vector<std::uint8_t> encodeGrayPng(const GrayImage& image);

}  // namespace fleet
