#pragma once

// Running the configurations of a sweep: one isolated headless Simulation per run, many runs
// on worker threads.

#include <string>
#include <vector>

#include "fleet/core/thread_pool.hpp"  // runInParallel, for the runs of a sweep
#include "fleet/sweep/sweep_params.hpp"
#include "fleet/sweep/sweep_results.hpp"
#include "fleet/world/heightmap.hpp"
#include "fleet/world/world_overrides.hpp"

namespace fleet {

/// A file a world reads besides its own YAML (its MovingAI map, heightmap or scenario).
struct SweepInput {
  std::string role;  ///< `map`, `heightmap` or `scenario`
  std::string path;  ///< resolved path, as the loader opened it
  std::string hash;  ///< contentHash of its bytes when the sweep started
};

/// A world file taking part in a sweep.
struct SweepWorld {
  std::string path;                ///< as given on the command line
  std::string name;                ///< the world's name (key of its runs)
  std::string text;                ///< the file's YAML text
  std::vector<SweepInput> inputs;  ///< the other files it reads, in role order
};

/// The files `spec` reads besides its YAML, with their content hashes (map, heightmap,
/// scenario; those it does not use are left out).
std::vector<SweepInput> worldInputs(const WorldSpec& spec);

/// Reads and validates a world file and hashes the files it reads; throws InputError
/// (file:line:col: field: message).
SweepWorld loadSweepWorld(const std::string& path, const WorldLoadOptions& options);

/// True when two worlds read the same contents (their inputs have the same roles and hashes;
/// the paths may differ).
bool sameInputs(const std::vector<SweepInput>& a, const std::vector<SweepInput>& b);

/// The overrides of one configuration.
std::vector<WorldOverride> sweepOverrides(const std::vector<std::string>& paramNames,
                                          const std::vector<std::string>& values);

/// Runs one configuration headless (no trace, no frames, one coordination thread) and
/// returns its row; wallSeconds is measured. Throws InputError if the values are rejected.
RunResult runSweepConfiguration(const SweepWorld& world, const std::vector<std::string>& paramNames,
                                const std::vector<std::string>& values,
                                const WorldLoadOptions& options);

}  // namespace fleet
