#pragma once

// World files as the `fleet` binary loads them: with the PNG heightmap reader of render/.

#include <string>

#include "fleet/render/image.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet::app {

/// loadWorld with terrain heightmaps decoded by readGrayPng.
inline WorldSpec loadWorldFile(const std::string& path) {
  WorldLoadOptions options;
  options.readHeightmap = readGrayPng;
  return loadWorld(path, options);
}

}  // namespace fleet::app
