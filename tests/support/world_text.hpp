#pragma once

// Shared helpers for tests that parse small inline worlds.

#include <exception>
#include <string>

#include "fleet/core/diagnostic.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet::testing {

/// A 21x21 world with Jay and Stella as in the report (append keys to extend it).
inline const std::string kTwoRobots =
    "grid: {width: 21, height: 21}\n"
    "robots:\n"
    "  - {name: Jay, start: [0, 0], goal: [20, 20]}\n"
    "  - {name: Stella, start: [20, 0], goal: [0, 20]}\n";

/// The formatted error of parsing `yaml` as "inline.yaml", or a marker if nothing was thrown.
inline std::string errorOf(const std::string& yaml) {
  try {
    parseWorld(yaml, "inline.yaml");
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("unexpected exception: ") + e.what();
  }
  return "no error";
}

}  // namespace fleet::testing
