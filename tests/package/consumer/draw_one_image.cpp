// Draws with the installed fleet::render alone (the drawing backend, which links nothing of
// the simulation): a grayscale heightmap through PNG and back in memory, and an RGB image's
// PNG signature. Exit 1 if anything differs.

#include <cstdint>
#include <cstdio>
#include <vector>

#include "fleet/core/gray_image.hpp"
#include "fleet/render/image.hpp"

int main() {
  using namespace fleet;
  const GrayImage heights{3, 2, 16, {0, 1, 256, 40000, 65534, 65535}};
  const std::vector<std::uint8_t> png = encodeGrayPng(heights);
  const GrayImage back = decodeGrayPng(png.data(), png.size(), "<memory>");
  const std::vector<std::uint8_t> rgb = encodePng(Image::filled(4, 4, 10, 20, 30));
  const std::vector<std::uint8_t> signature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const bool ok = back.width == 3 && back.height == 2 && back.bitDepth == 16 &&
                  back.samples == heights.samples && rgb.size() > signature.size() &&
                  std::vector<std::uint8_t>(rgb.begin(), rgb.begin() + 8) == signature;
  std::printf("fleet::render: %zu-byte grayscale PNG, %zu-byte RGB PNG: %s\n", png.size(),
              rgb.size(), ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
