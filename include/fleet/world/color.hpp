#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace fleet {

/// An sRGB colour, 8 bits per channel.
struct Rgb {
  std::uint8_t r = 0;  ///< red 0..255
  std::uint8_t g = 0;  ///< green 0..255
  std::uint8_t b = 0;  ///< blue 0..255
  friend constexpr bool operator==(Rgb, Rgb) = default;
};

/// Parses a colour name (red, green, blue, yellow, orange, purple, pink, cyan, magenta, brown,
/// gray/grey, black, white) or `#rrggbb`; nullopt if it is neither.
std::optional<Rgb> parseColor(std::string_view text);

/// The default colour of the i-th robot when the world gives none.
Rgb defaultRobotColor(std::size_t i);

}  // namespace fleet
