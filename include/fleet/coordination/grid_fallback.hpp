#pragma once

// The complete fallback for a team on a grid (docs/design.md "Detour + velocity control"): when no
// priority order succeeds, LaCAM (Okumura, "LaCAM: Search-Based Algorithm for Quick Multi-Agent
// Pathfinding", AAAI 2023) with a PIBT-style configuration generator (Okumura et al., "Priority
// Inheritance with Backtracking for Iterative Multi-agent Path Finding", AIJ 2022) on
// synchronised cell steps.
//
// Step model: every step lasts T = max over robots of 1/speed; in a step each robot stays or
// makes one 4-connected move at its own speed and then halts until the step ends. Two robots
// may not end a step on the same cell (vertex), exchange cells (swap), or move into a cell that
// another is leaving in a different direction (following at an angle: square footprints would
// touch at the corner); straight following is allowed when the follower does not catch up
// (leader speed / follower speed >= h). A robot caught mid-move first finishes its move to
// `start` in a pre-step while everyone else halts. The search is complete for this model: on
// a finite grid "no solution" means the search space was exhausted.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fleet/coordination/timed_path.hpp"
#include "fleet/core/cell.hpp"
#include "fleet/core/grid.hpp"
#include "fleet/core/vec2.hpp"

namespace fleet {

/// One robot for the fallback.
struct FallbackRobot {
  int robot = 0;       ///< robot id
  Vec2 position;       ///< where it stands now (cells; may be between cells, mid-move)
  Cell start;          ///< the cell it is at / heading for (|position - centre(start)|inf < 1)
  Cell goal;           ///< its goal cell
  double speed = 1.0;  ///< cells/s, > 0
  double size = 0.8;   ///< footprint side, cells (<= 1)
};

/// Search limits (deterministic: no wall clock).
struct FallbackLimits {
  std::uint64_t maxNodes = 2'000'000;  ///< LaCAM high-level nodes (configurations) generated
  std::size_t maxMemoryBytes = std::size_t{1} << 30;  ///< search memory, counted not measured
};

/// Result.
struct FallbackPlan {
  bool found = false;             ///< true when `paths` takes every robot to its goal
  std::string reason;             ///< why not found ("no solution: ...", "node limit ... reached",
                                  ///< "robots too large: ...", "invalid input: ..."); {k}
                                  ///< stands for robot reasonRobots[k]
  std::vector<int> reasonRobots;  ///< ids of the robots the reason names (withRobotNames)
  std::vector<TimedPath> paths;   ///< per robot, same order as the input, starting at startTime
  double preStepSeconds = 0.0;    ///< duration of the pre-step (robots finishing a move), or 0
  double stepSeconds = 0.0;       ///< duration T of one synchronised step (s)
  int steps = 0;                  ///< synchronised steps after the pre-step until all are home
  std::uint64_t nodes = 0;        ///< high-level nodes generated
};

/// Makes each robot's `start` one the step model can begin from: the cell it heads for as
/// given, unless that is not within a cell of its position (a follower that took its next
/// waypoint a little before the centre of the last one) or another robot stands in it (two
/// robots face to face heading for each other's cells); then the cell it stands in.
void settleFallbackStarts(std::vector<FallbackRobot>& robots);

/// Plans every robot to its goal on the free cells of `blocked` (1 = blocked) in the step model
/// above, starting at `startTime` (s); `safetyMargin` (cells) is added between footprints as in
/// firstOverlap. The plan is checked with validateFallbackPlan before found=true is returned.
FallbackPlan planGridFallback(const Grid<std::uint8_t>& blocked,
                              const std::vector<FallbackRobot>& robots, double safetyMargin,
                              double startTime, const FallbackLimits& limits = {});

/// Checks a plan from planGridFallback: each path starts at (startTime, position), moves at its
/// robot's speed or halts, keeps its footprint off blocked cells after the pre-step, ends on the
/// goal centre, and no two footprints overlap (firstOverlap, exact, step by step). Returns an
/// empty string when the plan is valid, else what is wrong (robots named by id).
std::string validateFallbackPlan(const Grid<std::uint8_t>& blocked,
                                 const std::vector<FallbackRobot>& robots, double safetyMargin,
                                 double startTime, const FallbackPlan& plan);

}  // namespace fleet
