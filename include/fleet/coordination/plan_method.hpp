#pragma once

// How a group's plan was made (what summary.json reports as `method`).

#include <cstdint>

namespace fleet {

/// The planner whose plan a group adopted.
enum class PlanMethod : std::uint8_t {
  Alone,      ///< a robot in no conflict: its own path, nothing to coordinate
  Diagram,    ///< waits only: the coordination diagram (exact or prioritised)
  SpaceTime,  ///< detour and wait together: prioritised planning in space-time
  Fallback,   ///< the complete fallback (LaCAM on synchronised cell steps)
};

/// Name of a method (`none`, `diagram`, `spacetime`, `fallback`).
constexpr const char* toString(PlanMethod m) {
  switch (m) {
    case PlanMethod::Alone:
      return "none";
    case PlanMethod::Diagram:
      return "diagram";
    case PlanMethod::SpaceTime:
      return "spacetime";
    case PlanMethod::Fallback:
      return "fallback";
  }
  return "unknown";
}

}  // namespace fleet
