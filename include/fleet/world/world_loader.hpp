#pragma once

#include <string>

#include "fleet/world/heightmap.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet {

/// Loads and validates a world file. Throws InputError (file:line:col: field: message) on any
/// bad input; never returns a partially valid world. `options.readHeightmap` decodes
/// `terrain.heightmap` images (the `fleet` binary passes readGrayPng from render/).
WorldSpec loadWorld(const std::string& path, const WorldLoadOptions& options = {});

/// Reads a world file's text (what loadWorld parses; a sweep keeps it to apply overrides);
/// throws InputError `file: cannot open file` (or why it is not a regular file that fits).
std::string readWorldText(const std::string& path);

/// Parses world YAML text; `path` names it in messages and resolves relative map and
/// heightmap paths.
WorldSpec parseWorld(const std::string& yamlText, const std::string& path,
                     const WorldLoadOptions& options = {});

}  // namespace fleet
