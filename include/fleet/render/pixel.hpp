#pragma once

// One RGBA8 pixel's arithmetic, shared by everything drawn on the CPU (text, HUD, plots).

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "fleet/render/scene.hpp"

namespace fleet {

/// A colour channel in [0, 1] as a byte (rounded, clamped).
inline std::uint8_t toByte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

/// Source-over blend of `color` with opacity color.a * coverage onto the RGBA8 pixel `p`.
inline void blendPixel(std::uint8_t* p, const Rgba& color, float coverage) {
  const float a = std::clamp(color.a * coverage, 0.0f, 1.0f);
  if (a <= 0.0f) return;
  const float keep = 1.0f - a;
  p[0] = toByte(p[0] / 255.0f * keep + color.r * a);
  p[1] = toByte(p[1] / 255.0f * keep + color.g * a);
  p[2] = toByte(p[2] / 255.0f * keep + color.b * a);
  p[3] = toByte(a + p[3] / 255.0f * keep);
}

}  // namespace fleet
