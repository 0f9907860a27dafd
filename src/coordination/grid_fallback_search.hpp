#pragma once

// Internals of the grid fallback (grid_fallback.hpp): the step model on cell indices and the
// LaCAM search over joint configurations. Not part of the public API.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fleet/coordination/grid_fallback.hpp"

namespace fleet::fallback {

/// Directions of the 4-connected moves: east, north, west, south.
inline constexpr int kMoves = 4;
/// Distance-table entry of a cell from which the goal cannot be reached.
inline constexpr int kUnreachable = 1 << 29;

/// The synchronised step model on the free cells of a grid (cells as flat indices).
struct StepModel {
  int width = 0;                ///< grid columns
  int height = 0;               ///< grid rows
  std::vector<int> neighbours;  ///< cell * kMoves + direction -> free neighbour or -1
  std::vector<double> speed;    ///< per agent, cells/s
  std::vector<double> size;     ///< per agent, footprint side (cells)
  double margin = 0.0;          ///< safety margin between footprints (cells)

  /// Number of cells.
  int cells() const { return width * height; }
  /// The free neighbour of `cell` in direction `dir` (0..3), or -1.
  int neighbour(int cell, int dir) const { return neighbours[cell * kMoves + dir]; }
  /// Clearance h between two agents' centres (both axes, strict).
  double clearance(int a, int b) const { return 0.5 * (size[a] + size[b]) + margin; }
  /// True when `follower` may move into the cell `leader` leaves in the same direction in the
  /// same step: both move at their speeds from the step start, so the follower must not catch
  /// up to within the clearance (leader speed / follower speed >= h).
  bool followOk(int follower, int leader) const {
    if (speed[leader] >= speed[follower]) return true;
    return speed[leader] / speed[follower] >= clearance(follower, leader) + 1e-9;
  }
};

/// True when every agent stays or moves to a free 4-neighbour, no two end on one cell, and an
/// agent moving into a cell another leaves does so in that one's direction (no swap, no
/// following at an angle) without catching up. `from` and `to` hold n cells each; `scratch`
/// is working memory kept between calls.
bool validTransition(const StepModel& model, const int* from, const int* to, std::size_t n,
                     std::vector<int>& scratch);

/// How the search ended.
enum class SearchStatus {
  Found,        ///< `configs` leads from the starts to the goals
  Exhausted,    ///< every reachable configuration was expanded completely: no solution
  NodeLimit,    ///< FallbackLimits::maxNodes reached
  MemoryLimit,  ///< FallbackLimits::maxMemoryBytes reached
};

/// Result of searchLacam.
struct SearchResult {
  SearchStatus status = SearchStatus::Exhausted;  ///< how it ended
  std::vector<std::vector<int>> configs;          ///< starts, ..., goals (when Found)
  std::uint64_t nodes = 0;                        ///< high-level nodes generated
};

/// LaCAM over joint configurations with a PIBT-style generator that obeys the step model.
/// `dist` holds, per agent, the 4-connected BFS distance from every cell to its goal
/// (agent * cells + cell; kUnreachable where the goal cannot be reached). Deterministic.
SearchResult searchLacam(const StepModel& model, const std::vector<int>& starts,
                         const std::vector<int>& goals, const std::vector<int>& dist,
                         const FallbackLimits& limits);

/// Shortens a valid configuration sequence (starts, ..., goals) in place: a robot that waits in
/// one step and moves in the next makes its move a step earlier whenever both steps stay valid
/// transitions, repeated while anything changes (at most `passes` sweeps); then steps in which
/// nobody moves are dropped. The result is re-checked with validTransition; if that ever
/// failed the input would be kept. Returns the number of moves made earlier.
std::size_t compactSteps(const StepModel& model, std::vector<std::vector<int>>& configs,
                         int passes = 64);

}  // namespace fleet::fallback
