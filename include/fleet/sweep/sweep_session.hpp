#pragma once

// One sweep from start to finish, minus the command line and the plots: the plan of runs,
// checking every configuration before anything runs, resuming from DIR/results.csv,
// appending rows as runs finish, and the sorted final outputs (results.csv, timings.csv,
// best.json, best_<world>.yaml, sweep.json).

#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include "fleet/sweep/sweep_best.hpp"
#include "fleet/sweep/sweep_params.hpp"
#include "fleet/sweep/sweep_results.hpp"
#include "fleet/sweep/sweep_runner.hpp"

namespace fleet {

/// What a sweep was asked to do (the same for every shard of it).
struct SweepSetup {
  std::vector<SweepWorld> worlds;   ///< the world files, in command-line order
  std::vector<SweepParam> params;   ///< the --param options, in order
  int samples = 0;                  ///< --samples (random parameters)
  std::uint64_t seed = 1;           ///< --seed (random parameters)
  std::string metric = "makespan";  ///< --metric
  Shard shard;                      ///< --shard (1/1: everything)
};

/// The runs of a setup.
struct SweepPlan {
  std::vector<std::string> paramNames;  ///< parameter names, in order
  std::size_t gridSize = 0;             ///< runs of the whole sweep (all shards)
  std::vector<SweepRun> runs;           ///< this shard's runs, sorted by runLess
};

/// Expands the grid over the worlds, sorts it and takes the shard. Throws InputError for two
/// worlds with the same name or with names that give the same output file names (fileSafe,
/// compared ignoring case), a parameter given twice, or an unknown --metric.
SweepPlan planSweep(const SweepSetup& setup);

/// Applies every value of every parameter, then every configuration, to every world and
/// parses the result, so a bad NAME or value is rejected (InputError naming `--param`) before
/// anything runs.
void checkSweep(const SweepSetup& setup, const SweepPlan& plan, const WorldLoadOptions& options);

/// The finished runs kept from an earlier, interrupted run of the same sweep in `dir`
/// (results.csv rows of runs in the plan, each once; torn lines dropped; rows of a world
/// whose map, heightmap or scenario contents changed since, by sweep.json's hashes, dropped
/// and one line per such world added to `notes`); rewrites results.csv, timings.csv and
/// sweep.json atomically to hold just those. Throws InputError if `dir` holds a different
/// sweep (another header, other worlds or parameters in sweep.json).
std::vector<RunResult> resumeSweep(const std::string& dir, const SweepSetup& setup,
                                   const SweepPlan& plan, std::size_t* droppedLines = nullptr,
                                   std::vector<std::string>* notes = nullptr);

/// Appends rows to DIR/results.csv and DIR/timings.csv as runs finish, each line flushed at
/// once (a killed sweep loses only the runs in flight). Thread-safe.
class ResultsAppender {
 public:
  /// Opens both files for appending (they exist: resumeSweep wrote them).
  explicit ResultsAppender(const std::string& dir);
  ~ResultsAppender();
  ResultsAppender(const ResultsAppender&) = delete;
  ResultsAppender& operator=(const ResultsAppender&) = delete;
  /// Appends one finished run; throws std::runtime_error if it cannot be written.
  void append(const RunResult& r);

 private:
  std::mutex mutex_;
  std::FILE* results_ = nullptr;
  std::FILE* timings_ = nullptr;
  std::string dir_;
};

/// The final outputs.
struct SweepOutcome {
  std::vector<RunResult> sorted;        ///< every row, sorted by runLess
  SweepBest best;                       ///< the winners by setup.metric
  std::vector<std::string> worldFiles;  ///< per best.perWorld: best_<world>.yaml or empty
};

/// Sorts `rows`, writes results.csv, timings.csv, best.json and best_<world>.yaml atomically.
SweepOutcome finishSweep(const std::string& dir, const SweepSetup& setup,
                         const std::vector<std::string>& paramNames, std::vector<RunResult> rows);

/// sweep.json text: worlds (name, path, YAML text), parameters, samples, seed, metric, shard,
/// and the run counts; what `fleet sweep-merge` needs to redo best.json and the plots.
std::string manifestJson(const SweepSetup& setup, const SweepPlan& plan);
/// Reads DIR/sweep.json back; throws InputError naming the file.
SweepSetup readManifest(const std::string& path);
/// True when two setups describe the same sweep (worlds with the contents of the files they
/// read, parameters, samples, seed).
bool sameSweep(const SweepSetup& a, const SweepSetup& b);

/// A file name part for a world name: letters, digits, `-`, `_` and `.` kept, others `_`; a
/// result over 96 bytes is cut to 79 and gets `-` and the name's FNV-1a 64 hash (16 hex).
std::string fileSafe(const std::string& name);

}  // namespace fleet
