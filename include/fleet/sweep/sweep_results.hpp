#pragma once

// The runs of a sweep, their keys and order, shards, and results.csv / timings.csv rows.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fleet {

/// One run: a world and one value per parameter.
struct SweepRun {
  std::string world;                ///< world name
  std::vector<std::string> values;  ///< canonical value texts, in parameter order
};

/// The run key: `world|name=value|...` in canonical text; identifies a run across restarts.
std::string runKey(const SweepRun& run, const std::vector<std::string>& paramNames);
/// The order of rows: world name, then each value (numbers numerically, see valueLess).
bool runLess(const SweepRun& a, const SweepRun& b);

/// `--shard K/N`: the K-th (1-based) of N slices.
struct Shard {
  int index = 1;  ///< K, 1..N
  int count = 1;  ///< N
};
/// Parses `K/N` (1 <= K <= N); throws InputError naming `--shard`.
Shard parseShard(const std::string& text);
/// The runs of `shard` from `sorted` (sorted by runLess): every N-th, starting at the K-th.
std::vector<SweepRun> shardRuns(const std::vector<SweepRun>& sorted, const Shard& shard);

/// What one run produced (one row of results.csv); deterministic for its inputs.
struct RunResult {
  SweepRun run;                   ///< which run
  std::string status;             ///< ok | timeout | unreachable | deadlock
  double makespan = 0.0;          ///< seconds
  double pathLength = 0.0;        ///< cells travelled, all robots
  double idleTime = 0.0;          ///< seconds halted, all robots
  double performanceIndex = 0.0;  ///< J of the adopted coordination
  int replans = 0;                ///< D* repairs, all robots
  int robotRobotContacts = 0;     ///< Box2D contacts between robots
  int robotObstacleContacts = 0;  ///< Box2D contacts between robots and obstacles
  std::uint64_t expansions = 0;   ///< D* expansions of every path made (planning effort)
  double wallSeconds = 0.0;       ///< wall time of the run (timings.csv only)
};

/// The metrics --metric may name (all minimised).
const std::vector<std::string>& sweepMetrics();
/// The value of metric `name` (one of sweepMetrics()).
double metricValue(const RunResult& r, const std::string& name);
/// True when a run may win: status ok and no robot-robot contact.
bool eligible(const RunResult& r);

/// results.csv header: `world,<params...>,status,makespan,...`.
std::string resultsHeader(const std::vector<std::string>& paramNames);
/// One results.csv line (with the newline).
std::string resultsLine(const RunResult& r);
/// timings.csv header: `world,<params...>,wall_seconds`.
std::string timingsHeader(const std::vector<std::string>& paramNames);
/// One timings.csv line (with the newline).
std::string timingsLine(const RunResult& r);

/// What a results.csv or timings.csv file held.
struct ResultsFile {
  bool exists = false;          ///< the file was there
  std::vector<RunResult> rows;  ///< its complete rows, in file order
  std::size_t tornLines = 0;    ///< incomplete or malformed lines dropped (a killed sweep)
};
/// Reads results.csv; throws InputError (file, line, column; unprintable bytes escaped) if its
/// header is not `header`. Malformed lines are dropped and counted (a killed sweep's torn
/// lines) unless `strict`: then any malformed line but an unterminated last one is an
/// InputError at its line and column.
ResultsFile readResults(const std::string& path, const std::string& header, bool strict = false);
/// `text` for messages: control bytes and invalid UTF-8 as `\xNN`, `\` as `\\`, cut to
/// `maxBytes` bytes of input (then `...`).
std::string printableText(std::string_view text, std::size_t maxBytes = 80);
/// Reads timings.csv into wall seconds by run key; tolerates torn lines; empty if absent.
std::map<std::string, double> readTimings(const std::string& path,
                                          const std::vector<std::string>& paramNames);

}  // namespace fleet
