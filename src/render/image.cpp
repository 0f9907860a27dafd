#include "fleet/render/image.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "fleet/core/atomic_file.hpp"

namespace fleet {

namespace {

// libpng reports errors through this callback, which longjmps back to the setjmp in the
// function that made the libpng call. Only plain data lives in those frames, so nothing
// with a destructor is skipped; the C++ exception is thrown after libpng is torn down.
constexpr png_uint_32 kMaxGraySide = 16384;  // heightmaps: pixels a side
// heightmaps: pixels in all (32 MB of 16-bit samples); a world grid has at most 2048x2048 cells
constexpr std::uint64_t kMaxGrayPixels = 4096 * 4096;

struct PngErrorState {
  char message[256] = "unknown libpng error";
};

void pngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message ? message : "?");
  png_longjmp(png, 1);
}

void pngWarning(png_structp, png_const_charp) {}

struct MemoryWriter {
  std::vector<std::uint8_t>* out;
};

void writeToMemory(png_structp png, png_bytep data, png_size_t length) {
  auto* writer = static_cast<MemoryWriter*>(png_get_io_ptr(png));
  try {
    writer->out->insert(writer->out->end(), data, data + length);
  } catch (...) {
    png_error(png, "out of memory");  // no exceptions through libpng's frames
  }
}

void flushMemory(png_structp) {}

// The setjmp frame for encoding: returns false after a libpng error.
bool encodeRows(png_structp png, png_infop info, const Image& image,
                std::vector<std::uint8_t>* out) {
  MemoryWriter writer{out};
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, &writer, writeToMemory, flushMemory);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_filter(png, 0, PNG_FILTER_UP);
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER);  // rows are RGBA: libpng drops the 4th byte
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, image.at(0, y));
  }
  png_write_end(png, nullptr);
  return true;
}

// The setjmp frame for decoding into RGBA8: returns false after a libpng error.
bool decodeRows(png_structp png, png_infop info, std::FILE* file, PngInfo* result,
                std::vector<png_bytep>* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  result->width = static_cast<int>(png_get_image_width(png, info));
  result->height = static_cast<int>(png_get_image_height(png, info));
  result->colorType = png_get_color_type(png, info);
  result->bitDepth = png_get_bit_depth(png, info);
  const int colorType = result->colorType;
  if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colorType == PNG_COLOR_TYPE_GRAY && result->bitDepth < 8) {
    png_set_expand_gray_1_2_4_to_8(png);
  }
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (result->bitDepth == 16) png_set_strip_16(png);
  if (colorType == PNG_COLOR_TYPE_GRAY || colorType == PNG_COLOR_TYPE_GRAY_ALPHA) {
    png_set_gray_to_rgb(png);
  }
  if (!(colorType & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS)) {
    png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != static_cast<png_size_t>(result->width) * 4) {
    png_error(png, "unexpected row size after conversion to RGBA");
  }
  // Sized before any libpng call that can fail below.
  result->image.width = result->width;
  result->image.height = result->height;
  result->image.rgba.assign(static_cast<std::size_t>(result->width) * result->height * 4, 0);
  rows->resize(static_cast<std::size_t>(result->height));
  for (int y = 0; y < result->height; ++y) {
    (*rows)[static_cast<std::size_t>(y)] = result->image.at(0, y);
  }
  png_read_image(png, rows->data());
  png_read_end(png, nullptr);
  return true;
}

// PNG bytes in memory, read from `pos` on; `ranOut` records a read past the end.
struct MemoryReader {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t pos;
  bool ranOut;
};

void readFromMemory(png_structp png, png_bytep out, png_size_t length) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (length > reader->size - reader->pos) {
    reader->ranOut = true;
    png_error(png, "Read Error");
  }
  std::memcpy(out, reader->data + reader->pos, length);
  reader->pos += length;
}

// The setjmp frame for grayscale decoding (plain data only, see PngErrorState): the
// image header goes to `result`, the file's sample bytes (big-endian for 16 bits) to `bytes`.
bool decodeGrayRows(png_structp png, png_infop info, MemoryReader* reader, GrayImage* result,
                    std::vector<std::uint8_t>* bytes, std::vector<png_bytep>* rows, char* reason,
                    std::size_t reasonSize) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, reader, readFromMemory);
  png_set_sig_bytes(png, 8);
  png_set_user_limits(png, kMaxGraySide, kMaxGraySide);
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
  // fuzz builds only (FLEET_FUZZ): mutated bytes get past the checksums to the decoder
  png_set_crc_action(png, PNG_CRC_QUIET_USE, PNG_CRC_QUIET_USE);
  png_set_option(png, PNG_IGNORE_ADLER32, PNG_OPTION_ON);
#endif
  png_read_info(png, info);
  const int colorType = png_get_color_type(png, info);
  const int bitDepth = png_get_bit_depth(png, info);
  if (colorType != PNG_COLOR_TYPE_GRAY) {
    std::snprintf(reason, reasonSize, "it is %s, expected grayscale without alpha",
                  colorType == PNG_COLOR_TYPE_GRAY_ALPHA ? "grayscale with alpha"
                  : colorType == PNG_COLOR_TYPE_PALETTE  ? "a palette image"
                  : colorType == PNG_COLOR_TYPE_RGB      ? "an RGB image"
                                                         : "an RGBA image");
    return true;
  }
  if (bitDepth != 8 && bitDepth != 16) {
    std::snprintf(reason, reasonSize, "it has %d-bit samples, expected 8 or 16", bitDepth);
    return true;
  }
  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  if (static_cast<std::uint64_t>(width) * height > kMaxGrayPixels) {
    std::snprintf(reason, reasonSize, "it is %ux%u pixels, more than %llu in all",
                  static_cast<unsigned>(width), static_cast<unsigned>(height),
                  static_cast<unsigned long long>(kMaxGrayPixels));
    return true;
  }
  result->width = static_cast<int>(width);
  result->height = static_cast<int>(height);
  result->bitDepth = bitDepth;
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const png_size_t rowBytes = png_get_rowbytes(png, info);
  if (rowBytes != static_cast<png_size_t>(result->width) * (bitDepth / 8)) {
    png_error(png, "unexpected row size");
  }
  if (passes == 1) {
    // row by row, the buffer growing with the rows decoded: a file that claims a large image
    // but holds little data fails before the whole image is allocated
    for (std::size_t y = 0; y < static_cast<std::size_t>(result->height); ++y) {
      bytes->resize(rowBytes * (y + 1));
      png_read_row(png, bytes->data() + rowBytes * y, nullptr);
    }
  } else {  // interlaced: every pass writes into the whole image
    bytes->assign(rowBytes * static_cast<std::size_t>(result->height), 0);
    rows->resize(static_cast<std::size_t>(result->height));
    for (int y = 0; y < result->height; ++y) {
      (*rows)[static_cast<std::size_t>(y)] = bytes->data() + rowBytes * static_cast<std::size_t>(y);
    }
    png_read_image(png, rows->data());
  }
  png_read_end(png, nullptr);
  return true;
}

// The setjmp frame for grayscale encoding: returns false after a libpng error.
bool encodeGrayRows(png_structp png, png_infop info, const GrayImage& image,
                    const std::vector<std::uint8_t>& bytes, std::vector<std::uint8_t>* out) {
  MemoryWriter writer{out};
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, &writer, writeToMemory, flushMemory);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), image.bitDepth, PNG_COLOR_TYPE_GRAY,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::size_t rowBytes = static_cast<std::size_t>(image.width) * (image.bitDepth / 8);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, bytes.data() + rowBytes * static_cast<std::size_t>(y));
  }
  png_write_end(png, nullptr);
  return true;
}

std::string osError(const std::string& what, const std::string& path, int error) {
  return what + " " + path + ": " + std::strerror(error);
}

}  // namespace

Image Image::filled(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                    std::uint8_t a) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    image.rgba[i] = r;
    image.rgba[i + 1] = g;
    image.rgba[i + 2] = b;
    image.rgba[i + 3] = a;
  }
  return image;
}

std::vector<std::uint8_t> encodePng(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw std::runtime_error("encodePng: image size does not match its pixels");
  }
  PngErrorState errorState;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &errorState, pngError, pngWarning);
  if (!png) throw std::runtime_error("encodePng: png_create_write_struct failed");
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("encodePng: png_create_info_struct failed");
  }
  std::vector<std::uint8_t> out;
  // Level 1 with the up filter: roughly a third of an 800x800 frame's RGB size.
  out.reserve(static_cast<std::size_t>(image.width) * image.height);
  const bool ok = encodeRows(png, info, image, &out);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw std::runtime_error(std::string("encodePng: ") + errorState.message);
  return out;
}

void writePng(const Image& image, const std::string& path) {
  writePngBytes(encodePng(image), path);
}

void writePngBytes(const std::vector<std::uint8_t>& bytes, const std::string& path) {
  // frames are many and cheap to make again: renamed into place whole, without an fsync each
  writeFileAtomically(path,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                      FileSync::CacheOnly);
}

PngInfo readPng(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw std::runtime_error(osError("cannot open PNG", path, errno));
  png_byte signature[8] = {};
  if (std::fread(signature, 1, sizeof signature, file) != sizeof signature ||
      png_sig_cmp(signature, 0, sizeof signature) != 0) {
    std::fclose(file);
    throw std::runtime_error("not a PNG file: " + path);
  }
  PngErrorState errorState;
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &errorState, pngError, pngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    if (png) png_destroy_read_struct(&png, nullptr, nullptr);
    std::fclose(file);
    throw std::runtime_error("readPng: cannot create libpng structures for " + path);
  }
  PngInfo result;
  std::vector<png_bytep> rows;
  const bool ok = decodeRows(png, info, file, &result, &rows);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  if (!ok) throw std::runtime_error("cannot read PNG " + path + ": " + errorState.message);
  return result;
}

GrayImage readGrayPng(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw std::runtime_error(osError("cannot open PNG", path, errno));
  std::vector<std::uint8_t> bytes;
  std::uint8_t chunk[65536];
  std::size_t got = 0;
  while ((got = std::fread(chunk, 1, sizeof chunk, file)) > 0) {
    bytes.insert(bytes.end(), chunk, chunk + got);
  }
  const bool failed = std::ferror(file) != 0;
  const int error = errno;
  std::fclose(file);
  if (failed) throw std::runtime_error(osError("cannot read PNG", path, error));
  return decodeGrayPng(bytes.data(), bytes.size(), path);
}

GrayImage decodeGrayPng(const std::uint8_t* data, std::size_t size, const std::string& name) {
  if (size < 8 || png_sig_cmp(data, 0, 8) != 0) throw std::runtime_error("not a PNG file: " + name);
  PngErrorState errorState;
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &errorState, pngError, pngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    if (png) png_destroy_read_struct(&png, nullptr, nullptr);
    throw std::runtime_error("readGrayPng: cannot create libpng structures for " + name);
  }
  GrayImage result;
  std::vector<std::uint8_t> bytes;
  std::vector<png_bytep> rows;
  char reason[128] = "";
  MemoryReader reader{data, size, 8, false};
  const bool ok = decodeGrayRows(png, info, &reader, &result, &bytes, &rows, reason, sizeof reason);
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok && reader.ranOut)  // libpng says only "Read Error"
    throw std::runtime_error("cannot read PNG " + name + ": the file ends too early (" +
                             errorState.message + ")");
  if (!ok) throw std::runtime_error("cannot read PNG " + name + ": " + errorState.message);
  if (reason[0] != '\0') throw std::runtime_error("PNG " + name + ": " + reason);
  const std::size_t count = static_cast<std::size_t>(result.width) * result.height;
  result.samples.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    result.samples[i] = result.bitDepth == 16
                            ? static_cast<std::uint16_t>((bytes[2 * i] << 8) | bytes[2 * i + 1])
                            : bytes[i];
  }
  return result;
}

std::vector<std::uint8_t> encodeGrayPng(const GrayImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.samples.size() != static_cast<std::size_t>(image.width) * image.height ||
      (image.bitDepth != 8 && image.bitDepth != 16)) {
    throw std::invalid_argument("encodeGrayPng: bad image size or bit depth");
  }
  std::vector<std::uint8_t> bytes;
  bytes.reserve(image.samples.size() * 2);
  for (const std::uint16_t s : image.samples) {
    if (image.bitDepth == 16) {
      bytes.push_back(static_cast<std::uint8_t>(s >> 8));
    } else if (s > 255) {
      throw std::invalid_argument("encodeGrayPng: an 8-bit sample above 255");
    }
    bytes.push_back(static_cast<std::uint8_t>(s & 0xff));
  }
  PngErrorState errorState;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &errorState, pngError, pngWarning);
  if (!png) throw std::runtime_error("encodeGrayPng: png_create_write_struct failed");
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("encodeGrayPng: png_create_info_struct failed");
  }
  std::vector<std::uint8_t> out;
  const bool ok = encodeGrayRows(png, info, image, bytes, &out);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw std::runtime_error(std::string("encodeGrayPng: ") + errorState.message);
  return out;
}

}  // namespace fleet
