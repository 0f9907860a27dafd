#pragma once

#include <string>

#include "fleet/world/heightmap.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet {

/// Loads and validates a world file. Throws InputError (file:line:col: field: message) on any
/// bad input; never returns a partially valid world. `options.readHeightmap` decodes
/// `terrain.heightmap` images (the `fleet` binary passes readGrayPng from render/).
WorldSpec loadWorld(const std::string& path, const WorldLoadOptions& options = {});

/// Parses world YAML text; `path` names it in messages and resolves relative map and
/// heightmap paths.
WorldSpec parseWorld(const std::string& yamlText, const std::string& path,
                     const WorldLoadOptions& options = {});

}  // namespace fleet
