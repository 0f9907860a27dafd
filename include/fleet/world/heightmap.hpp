#pragma once

// How the world module reads a heightmap image: plain samples (GrayImage, from core/), decoded
// elsewhere (only render/ sees libpng) by a reader handed to the loader in WorldLoadOptions.

#include <functional>
#include <string>

#include "fleet/core/gray_image.hpp"

namespace fleet {

/// Decodes the grayscale image at a path; throws std::runtime_error naming the path and why.
using HeightmapReader = std::function<GrayImage(const std::string& path)>;

/// How loadWorld reaches services outside the world module.
struct WorldLoadOptions {
  /// Reads `terrain.heightmap.png`; empty: a world with a heightmap is rejected.
  HeightmapReader readHeightmap;
};

}  // namespace fleet
