#pragma once

// Writing a run's outputs: summary.json, trace.csv, paths.json, coordination.json,
// schedule.json (docs/outputs.md describes each field by field). Each file is written to a
// temporary name in the same directory and renamed, so a reader never sees half a file.

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "fleet/core/atomic_file.hpp"  // writeFileAtomically, how each file is written
#include "fleet/sim/run_summary.hpp"
#include "fleet/sim/simulation.hpp"

namespace fleet {

/// summary.json text (`schema_version` first, then the keys in the order docs/outputs.md
/// lists them; numbers shortest round-trip).
std::string summaryJson(const RunSummary& summary);
/// trace.csv's header line `t,robot,x,y,vx,vy,mode\n`.
std::string traceCsvHeader();
/// One trace.csv line (newline included) for `row` of the robot named `robot`; the name is
/// quoted per RFC 4180 (in `"`, quotes doubled) when it holds a comma, a quote, CR or LF.
std::string traceCsvLine(const TraceRow& row, const std::string& robot);
/// Appends traceCsvLine(row, name) to `out` for a name already quoted (csvField, in
/// fleet/core/csv.hpp); what the trace writer calls per row (no allocation beyond `out`'s
/// growth).
void appendTraceCsvLine(std::string& out, const TraceRow& row, std::string_view quotedName);
/// trace.csv text of the trace kept in memory (Simulation::trace()): the header and one line
/// per robot per step, as TraceCsvWriter streams it.
std::string traceCsv(const Simulation& sim);

/// Streams trace.csv to a file as the simulation steps (set it as the Simulation's
/// TraceSink): memory stays bounded whatever the number of steps and robots.
class TraceCsvWriter final : public TraceSink {
 public:
  /// Creates `path` and writes the header; `names` are the robot names by id. With
  /// `everySteps` N > 1 only the rows of every N-th step (the N-th, 2N-th, ...; a step is the
  /// rows of one time) and of the last step are written. Throws std::runtime_error naming the
  /// path and the OS error, std::invalid_argument if N < 1.
  TraceCsvWriter(const std::string& path, std::vector<std::string> names, int everySteps = 1);
  ~TraceCsvWriter() override;
  TraceCsvWriter(const TraceCsvWriter&) = delete;
  TraceCsvWriter& operator=(const TraceCsvWriter&) = delete;
  /// Appends one line (write errors are reported by close()).
  void row(const TraceRow& row) override;
  /// Writes the last step if it was skipped, flushes and closes the file; throws
  /// std::runtime_error on any write error.
  void close();
  /// Wall-clock seconds spent formatting and writing so far (timings.json).
  double seconds() const { return seconds_; }

 private:
  std::string path_;
  int everySteps_ = 1;
  std::vector<std::string> names_;  // CSV-quoted
  std::FILE* file_ = nullptr;
  std::string buffer_;
  bool failed_ = false;
  int error_ = 0;
  double seconds_ = 0.0;
  std::uint64_t steps_ = 0;     // steps seen (distinct row times)
  double stepTime_ = 0.0;       // the time of the current step's rows
  std::vector<TraceRow> held_;  // the current step's rows, when it is not written
  void append(const TraceRow& row);
  void flush();
};
/// paths.json text: each robot's first path and every repaired path, with when it was made.
std::string pathsJson(const Simulation& sim);

/// coordination.json text: the collisions predicted for the uncoordinated paths, and per
/// coordinated group its robots, method, diagram size, step, J and who halts in which steps
/// (from the latest coordination round).
std::string coordinationJson(const Simulation& sim);

/// schedule.json text: each robot's executed motion as timed waypoints, `{"schema_version",
/// "robots": [{"name", "size", "waypoints": [{"x", "y", "t"}, ...]}]}` (cells, y up; seconds),
/// one waypoint a line; what `fleet check-schedule` reads.
std::string scheduleJson(const std::vector<TimedPath>& robots,
                         const std::vector<std::string>& names);
/// schedule.json text of the simulation's robots (Simulation::schedule()).
std::string scheduleJson(const Simulation& sim);

/// Creates `dir` (and parents) and writes `summary` as summary.json, and sim's paths.json,
/// coordination.json, schedule.json and (unless `traceStreamed`: a TraceCsvWriter wrote it)
/// trace.csv from the trace kept in memory into it.
void writeRunOutputs(const Simulation& sim, const RunSummary& summary, const std::string& dir,
                     bool traceStreamed = false);

}  // namespace fleet
