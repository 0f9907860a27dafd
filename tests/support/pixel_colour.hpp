#pragma once

// Pixel colour checks for tests of rendered images.

#include <cstdint>
#include <cstdlib>

#include "fleet/world/color.hpp"

namespace fleet::testing {

/// Whether the RGB pixel at `px` is within `tolerance` of `c` in every channel.
inline bool nearColour(const std::uint8_t* px, Rgb c, int tolerance = 2) {
  return std::abs(px[0] - c.r) <= tolerance && std::abs(px[1] - c.g) <= tolerance &&
         std::abs(px[2] - c.b) <= tolerance;
}

}  // namespace fleet::testing
