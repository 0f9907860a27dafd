#pragma once

// World files as the `fleet` binary loads them: with the PNG heightmap reader of render/.
// The one place the command line binds render/'s decoder to world/'s HeightmapReader (the
// Python module does the same in its load_world): world/ and render/ know nothing of each
// other; both see only core/'s GrayImage.

#include <string>

#include "fleet/render/image.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet::app {

/// The options every `fleet` command loads worlds with: terrain heightmaps decoded by
/// readGrayPng.
inline WorldLoadOptions worldLoadOptions() {
  WorldLoadOptions options;
  options.readHeightmap = readGrayPng;
  return options;
}

/// loadWorld with worldLoadOptions().
inline WorldSpec loadWorldFile(const std::string& path) {
  return loadWorld(path, worldLoadOptions());
}

}  // namespace fleet::app
