#pragma once

// Writing a run's outputs: summary.json, trace.csv, paths.json, coordination.json,
// schedule.json. Each file is written to a temporary name in the same directory and renamed,
// so a reader never sees half a file.

#include <string>
#include <vector>

#include "fleet/sim/run_summary.hpp"
#include "fleet/sim/simulation.hpp"

namespace fleet {

/// summary.json text (keys in the documented order, numbers shortest round-trip).
std::string summaryJson(const RunSummary& summary);
/// trace.csv text: `t,robot,x,y,vx,vy,mode`, one row per robot per step.
std::string traceCsv(const Simulation& sim);
/// paths.json text: each robot's first path and every repaired path, with when it was made.
std::string pathsJson(const Simulation& sim);

/// coordination.json text: the collisions predicted for the uncoordinated paths, and per
/// coordinated group its robots, method, diagram size, step, J and who halts in which steps
/// (from the latest coordination round).
std::string coordinationJson(const Simulation& sim);

/// schedule.json text: each robot's executed motion as timed waypoints,
/// `{"robots": [{"name", "size", "waypoints": [{"x", "y", "t"}, ...]}]}` (cells, y up;
/// seconds), one waypoint a line; what `fleet check-schedule` reads.
std::string scheduleJson(const std::vector<TimedPath>& robots,
                         const std::vector<std::string>& names);
/// schedule.json text of the simulation's robots (Simulation::schedule()).
std::string scheduleJson(const Simulation& sim);

/// Writes `text` to `path` atomically (temporary file + rename); throws std::runtime_error
/// naming the path and the OS error on failure.
void writeFileAtomically(const std::string& path, const std::string& text);

/// Creates `dir` (and parents) and writes `summary` as summary.json, and sim's trace.csv,
/// paths.json, coordination.json and schedule.json into it.
void writeRunOutputs(const Simulation& sim, const RunSummary& summary, const std::string& dir);

}  // namespace fleet
