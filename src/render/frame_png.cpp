#include "fleet/render/frame_png.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <initializer_list>
#include <stdexcept>
#include <string>

namespace fleet {

namespace {

// Writes PNG chunks into a buffer sized beforehand.
struct ChunkWriter {
  std::uint8_t* at;
  std::uint8_t* chunkType = nullptr;  // where the open chunk's type begins (its CRC's start)

  void bytes(const std::uint8_t* data, std::size_t size) {
    std::memcpy(at, data, size);
    at += size;
  }
  void bytes(std::initializer_list<std::uint8_t> data) { bytes(data.begin(), data.size()); }
  void bigEndian(std::uint32_t v) {
    bytes({static_cast<std::uint8_t>(v >> 24), static_cast<std::uint8_t>(v >> 16),
           static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)});
  }
  void begin(std::uint32_t length, const char* type) {
    bigEndian(length);
    chunkType = at;
    bytes(reinterpret_cast<const std::uint8_t*>(type), 4);
  }
  // The CRC of the chunk's type and data.
  void end() {
    const uLong crc =
        crc32_z(crc32(0L, Z_NULL, 0), chunkType, static_cast<z_size_t>(at - chunkType));
    bigEndian(static_cast<std::uint32_t>(crc));
  }
};

}  // namespace

// One zlib deflater, reset for every band (raw deflate: the zlib header and Adler-32 are
// written around the bands by encode).
struct FramePngEncoder::Deflater {
  z_stream stream{};
  Deflater() {
    if (deflateInit2(&stream, 1, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
      throw std::runtime_error("PNG: cannot initialise zlib");
    }
  }
  ~Deflater() { deflateEnd(&stream); }
  Deflater(const Deflater&) = delete;
  Deflater& operator=(const Deflater&) = delete;
};

FramePngEncoder::FramePngEncoder() : deflater_(std::make_unique<Deflater>()) {}

FramePngEncoder::~FramePngEncoder() = default;

// Deflates rows [first, end) on their own, unfiltered (filter type "none": at zlib level 1
// smaller and faster than "up" on rendered frames, and a band depends on its rows alone),
// ending with a sync flush: non-final blocks ending on a byte boundary, so the bands of an
// image concatenate into one deflate stream.
void FramePngEncoder::compressBand(const Image& image, int first, int end, Band& band) {
  const std::size_t w = static_cast<std::size_t>(image.width);
  const std::size_t rowBytes = 1 + 3 * w;
  filtered_.resize(rowBytes * static_cast<std::size_t>(end - first));
  std::uint8_t* out = filtered_.data();
  for (int y = first; y < end; ++y) {
    const std::uint8_t* row = image.at(0, y);
    *out++ = 0;  // filter type "none"
    for (std::size_t x = 0; x < w; ++x, row += 4) {
      out[0] = row[0];
      out[1] = row[1];
      out[2] = row[2];
      out += 3;
    }
  }
  band.length = filtered_.size();
  band.adler = adler32_z(adler32(0L, Z_NULL, 0), filtered_.data(), filtered_.size());

  z_stream& z = deflater_->stream;
  if (deflateReset(&z) != Z_OK) throw std::runtime_error("PNG: zlib reset failed");
  band.deflated.resize(deflateBound(&z, static_cast<uLong>(band.length)) + 16);
  z.next_in = filtered_.data();
  z.avail_in = static_cast<uInt>(band.length);
  std::size_t produced = 0;
  for (;;) {
    z.next_out = band.deflated.data() + produced;
    z.avail_out = static_cast<uInt>(band.deflated.size() - produced);
    const int result = deflate(&z, Z_SYNC_FLUSH);
    if (result != Z_OK && result != Z_BUF_ERROR) throw std::runtime_error("PNG: deflate failed");
    produced = band.deflated.size() - z.avail_out;
    if (z.avail_in == 0 && z.avail_out > 0) break;  // flushed completely
    band.deflated.resize(band.deflated.size() * 2);
  }
  band.deflated.resize(produced);
  ++bandsCompressed_;
}

const std::vector<std::uint8_t>& FramePngEncoder::encode(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw std::invalid_argument("PNG: empty or inconsistent image");
  }
  const std::size_t rgbaRow = static_cast<std::size_t>(image.width) * 4;
  if (image.width != width_ || image.height != height_) {
    width_ = image.width;
    height_ = image.height;
    havePrevious_ = false;
    bands_.assign(static_cast<std::size_t>((height_ + kBandRows - 1) / kBandRows), Band{});
    previous_.assign(image.rgba.size(), 0);
    changed_.assign(static_cast<std::size_t>(height_), 1);
  }
  for (int y = 0; y < height_; ++y) {
    const std::size_t at = static_cast<std::size_t>(y) * rgbaRow;
    changed_[static_cast<std::size_t>(y)] =
        !havePrevious_ || std::memcmp(image.rgba.data() + at, previous_.data() + at, rgbaRow) != 0;
  }
  // A band's bytes depend on its rows alone.
  try {
    for (std::size_t b = 0; b < bands_.size(); ++b) {
      const int first = static_cast<int>(b) * kBandRows;
      const int end = std::min(height_, first + kBandRows);
      const auto from = changed_.begin() + first;
      if (std::find(from, changed_.begin() + end, 1) != changed_.begin() + end) {
        compressBand(image, first, end, bands_[b]);
      }
    }
  } catch (...) {
    havePrevious_ = false;  // some bands hold this image's rows, previous_ does not
    throw;
  }
  for (int y = 0; y < height_; ++y) {
    if (!changed_[static_cast<std::size_t>(y)]) continue;
    const std::size_t at = static_cast<std::size_t>(y) * rgbaRow;
    std::memcpy(previous_.data() + at, image.rgba.data() + at, rgbaRow);
  }
  havePrevious_ = true;

  std::size_t deflated = 0;
  uLong adler = adler32(0L, Z_NULL, 0);
  for (const Band& band : bands_) {
    deflated += band.deflated.size();
    adler = adler32_combine(adler, band.adler, static_cast<z_off_t>(band.length));
  }
  // Signature; IHDR (8-bit RGB, deflate, adaptive filtering, no interlace); one IDAT: the
  // zlib header (deflate, 32 kB window, "fastest"), the bands, an empty final fixed-Huffman
  // block (what zlib's Z_FINISH writes after a sync flush) and the Adler-32 of all rows; IEND.
  const std::size_t idatLength = 2 + deflated + 2 + 4;
  if (idatLength > 0x7fffffffu) throw std::runtime_error("PNG: image too large");
  png_.resize(8 + (12 + 13) + (12 + idatLength) + 12);
  ChunkWriter out{png_.data()};
  out.bytes({0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
  out.begin(13, "IHDR");
  out.bigEndian(static_cast<std::uint32_t>(width_));
  out.bigEndian(static_cast<std::uint32_t>(height_));
  out.bytes({8, 2, 0, 0, 0});
  out.end();
  out.begin(static_cast<std::uint32_t>(idatLength), "IDAT");
  out.bytes({0x78, 0x01});
  for (const Band& band : bands_) out.bytes(band.deflated.data(), band.deflated.size());
  out.bytes({0x03, 0x00});
  out.bigEndian(static_cast<std::uint32_t>(adler));
  out.end();
  out.begin(0, "IEND");
  out.end();
  return png_;
}

void FramePngEncoder::write(const Image& image, const std::string& path) {
  writePngBytes(encode(image), path);
}

}  // namespace fleet
