#pragma once

// Picking the best configuration of a sweep, per world and overall, and best.json.

#include <optional>
#include <string>
#include <vector>

#include "fleet/sweep/sweep_results.hpp"

namespace fleet {

/// The winners of a sweep by one metric (lower is better).
struct SweepBest {
  std::string metric;  ///< one of sweepMetrics()
  /// Per world (in world-name order): the index into the results of its best eligible run,
  /// or nullopt when no run of that world is eligible. Ties go to the first run in row order.
  std::vector<std::pair<std::string, std::optional<std::size_t>>> perWorld;
  /// The configuration whose runs are eligible in every world with the lowest mean metric
  /// (ties: the first in row order), if any.
  std::optional<std::vector<std::string>> overall;
  double overallMean = 0.0;  ///< its mean metric over the worlds
};

/// Chooses the winners among `sorted` (sorted by runLess). Runs with a status other than ok
/// or with robot-robot contacts never win.
SweepBest selectBest(const std::vector<RunResult>& sorted, const std::string& metric);

/// best.json text: metric, run counts, per world its best parameters and metrics and the
/// ready world file (`worldFiles[i]` for perWorld[i], empty if none), and the overall best.
std::string bestJson(const SweepBest& best, const std::vector<RunResult>& sorted,
                     const std::vector<std::string>& paramNames,
                     const std::vector<std::string>& worldFiles);

}  // namespace fleet
