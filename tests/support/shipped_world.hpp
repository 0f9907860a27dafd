#pragma once

// The worlds shipped in worlds/, for tests that run them (needs FLEET_SOURCE_DIR).

#include <string>

#include "fleet/world/world_loader.hpp"

namespace fleet::testing {

/// The directory of the shipped worlds, with a trailing slash.
inline const std::string kShippedWorlds = FLEET_SOURCE_DIR "/worlds/";

/// worlds/<name>.yaml, loaded.
inline WorldSpec shippedWorld(const std::string& name) {
  return loadWorld(kShippedWorlds + name + ".yaml");
}

}  // namespace fleet::testing
