#pragma once

#include <string>

#include "fleet/world/world_spec.hpp"

namespace fleet {

/// Loads and validates a world file. Throws InputError (file:line:col: field: message) on any
/// bad input; never returns a partially valid world.
WorldSpec loadWorld(const std::string& path);

/// Parses world YAML text; `path` names it in messages and resolves relative map paths.
WorldSpec parseWorld(const std::string& yamlText, const std::string& path);

}  // namespace fleet
