#pragma once

// Setting world keys from outside the file (`fleet sweep --param weights.turn=0.5`): the value
// is put into the parsed YAML document, which then goes through the loader's usual checks.

#include <string>
#include <vector>

#include "fleet/world/heightmap.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet {

/// One `NAME=VALUE`: NAME a dotted world key (`weights.turn`, `robots.Jay.priority`), VALUE
/// YAML scalar text (`0.5`, `velocity`).
struct WorldOverride {
  std::string name;   ///< dotted key; in `robots.NAME.key` the robot is picked by its name
  std::string value;  ///< scalar text, parsed as YAML
};

/// The world YAML text with the overrides applied, emitted by yaml-cpp (comments are lost,
/// keys keep their order, new keys go last). Throws InputError naming `--param NAME` when a
/// NAME cannot be placed (no robot of that name, a key below a scalar). Does not validate.
/// With `rebaseTo` (a directory), relative `map.movingai` and `terrain.heightmap.png` paths
/// are rewritten to point, from there, at the files the original world refers to.
std::string applyWorldOverrides(const std::string& yamlText, const std::string& fileName,
                                const std::vector<WorldOverride>& overrides,
                                const std::string& rebaseTo = "");

/// Parses world YAML text with the overrides applied. The world itself is validated first
/// (its errors are `file:line:col: field: message`); an error that only the overrides cause
/// is reported as `--param NAME=VALUE: file: field: message` (NAME the override it concerns
/// when it can be told, otherwise all of them).
WorldSpec parseWorldWithOverrides(const std::string& yamlText, const std::string& fileName,
                                  const std::vector<WorldOverride>& overrides,
                                  const WorldLoadOptions& options = {});

/// The world of `fleet run --map M --scen S --agents N --offset K` (loadMovingAiScenarioWorld:
/// the same robots, name and defaults) with the overrides applied, as if it were the world
/// file `name: ...`, `map: {movingai: M}`, `scenario: {movingai: S, agents: N, offset: K}`;
/// an error the overrides cause names `--param` and the `.scen` file.
WorldSpec loadMovingAiScenarioWorldWithOverrides(const std::string& mapPath,
                                                 const std::string& scenPath, int agents,
                                                 int offset,
                                                 const std::vector<WorldOverride>& overrides,
                                                 const WorldLoadOptions& options = {});

}  // namespace fleet
