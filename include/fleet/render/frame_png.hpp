#pragma once

// PNG encoding for the frames of a run, which mostly repeat the rows of the frame before.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fleet/render/image.hpp"

namespace fleet {

/// Encodes a sequence of images as RGB PNGs (alpha dropped; the same pixels as encodePng).
/// The rows go, unfiltered, in bands of kBandRows, each deflated on its own (zlib level 1,
/// ending on a byte boundary) into one zlib stream; a band whose rows equal those of the
/// previous image given to this encoder keeps its compressed bytes. The
/// bytes of a PNG depend only on its pixels, not on which images came before. One encoder
/// per thread.
class FramePngEncoder {
 public:
  /// Rows per independently compressed band.
  static constexpr int kBandRows = 16;

  /// An encoder with nothing cached.
  FramePngEncoder();
  ~FramePngEncoder();
  FramePngEncoder(const FramePngEncoder&) = delete;
  FramePngEncoder& operator=(const FramePngEncoder&) = delete;

  /// The PNG bytes of `image` (valid until the next call); throws std::runtime_error if zlib
  /// fails and std::invalid_argument for an empty image.
  const std::vector<std::uint8_t>& encode(const Image& image);
  /// encode(image) written to `path` through a temporary file and a rename (as writePng).
  void write(const Image& image, const std::string& path);
  /// Bands compressed afresh (not taken from the previous image) so far.
  std::size_t bandsCompressed() const { return bandsCompressed_; }

 private:
  struct Band {
    std::vector<std::uint8_t> deflated;  // raw deflate blocks, not final, byte-aligned
    unsigned long adler = 1;             // Adler-32 of the band's bytes (rows with filter bytes)
    std::size_t length = 0;              // its bytes (rows * (1 + 3 * width))
  };
  struct Deflater;

  void compressBand(const Image& image, int first, int end, Band& band);

  int width_ = 0;
  int height_ = 0;
  bool havePrevious_ = false;
  std::vector<std::uint8_t> previous_;  // the previous image's RGBA rows
  std::vector<char> changed_;           // per row: differs from previous_
  std::vector<Band> bands_;
  std::vector<std::uint8_t> filtered_;  // one band's rows, each behind its filter byte
  std::vector<std::uint8_t> png_;       // the last encoded PNG
  std::unique_ptr<Deflater> deflater_;
  std::size_t bandsCompressed_ = 0;
};

}  // namespace fleet
