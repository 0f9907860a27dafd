#pragma once

// Shared helpers for tests that parse small inline worlds.

#include <string>

#include "fleet/world/world_loader.hpp"
#include "support/thrown_error.hpp"

namespace fleet::testing {

/// A 21x21 world with Jay and Stella as in the report (append keys to extend it).
inline const std::string kTwoRobots =
    "grid: {width: 21, height: 21}\n"
    "robots:\n"
    "  - {name: Jay, start: [0, 0], goal: [20, 20]}\n"
    "  - {name: Stella, start: [20, 0], goal: [0, 20]}\n";

/// Two robots swapping corners of a 6x6 grid at sqrt(2) cells/s (the sweep tests' world).
inline const std::string kTinyWorld = R"(name: tiny
grid: {width: 6, height: 6}
robots:
  - {name: Jay, start: [0, 0], goal: [5, 5], speed: 1.4142135623730951}
  - {name: Stella, start: [5, 0], goal: [0, 5], speed: 1.4142135623730951}
)";

/// The 21x21 grid line that kTwoRobots starts with.
inline const std::string kGrid = "grid: {width: 21, height: 21}\n";
/// Jay from corner to corner of that grid, as one `robots:` entry.
inline const std::string kJay = "{name: Jay, start: [0, 0], goal: [20, 20]}";

/// A kGrid world with one `robots:` entry and `more` (further keys) appended.
inline std::string withRobot(const std::string& robot, const std::string& more = "") {
  return kGrid + "robots:\n  - " + robot + "\n" + more;
}

/// The formatted error of parsing `yaml` as "inline.yaml", or a marker if nothing was thrown.
inline std::string errorOf(const std::string& yaml) {
  return thrownError([&] { parseWorld(yaml, "inline.yaml"); });
}

}  // namespace fleet::testing
