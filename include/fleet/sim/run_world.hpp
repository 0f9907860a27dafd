#pragma once

// A loaded world run to completion: the one loop behind `fleet run` and the Python module's
// fleet.run (stepping, each trace row handed to a sink as it is made, optional frames, the
// summary). The callers differ only in where the rows and frames go and what they write.

#include <cstdint>
#include <functional>
#include <memory>

#include "fleet/sim/frame_sink.hpp"
#include "fleet/sim/run_summary.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet {

/// How runWorld runs a world.
struct RunWorldOptions {
  /// Threads the agents think on while they coordinate (Simulation's `workerThreads`).
  unsigned workerThreads = defaultWorkerThreads();
  /// Receives every trace row as the run makes it (nullptr: none); no trace is kept in memory.
  TraceSink* trace = nullptr;
  /// Makes the frames once the simulation has planned at t = 0 (empty, or returning nullptr:
  /// no frames); what it throws, runWorld throws.
  std::function<std::unique_ptr<FrameSink>(const Simulation&)> openFrames;
  /// Called after every `progressEvery`-th step with the simulation and the frames rendered
  /// so far (e.g. a progress line); may be empty.
  std::function<void(const Simulation&, int framesRendered)> progress;
  /// Steps between progress calls (>= 1).
  std::uint64_t progressEvery = 64;
};

/// A world run to completion.
struct WorldRun {
  /// The finished simulation (paths, rounds and schedule for the caller's outputs).
  std::unique_ptr<Simulation> sim;
  /// Its summary, with framesWritten when there were frames.
  RunSummary summary;
  /// Wall-clock seconds the simulation spent planning and coordinating at t = 0 (timings).
  ThinkingSeconds startThinking;
  /// openFrames gave a sink (frames were made, and finished before runWorld returned).
  bool framed = false;
  /// Wall-clock seconds spent opening, capturing and finishing frames (timings.json only).
  double renderSeconds = 0.0;
};

/// Builds the simulation of `world` (every robot plans, the team coordinates at t = 0), then
/// captures a frame (if any), and steps until finished, handing each step's rows to
/// options.trace and capturing the frames due after each step (the last one with `last`).
WorldRun runWorld(const WorldSpec& world, const RunWorldOptions& options = {});

}  // namespace fleet
