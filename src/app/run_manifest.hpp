#pragma once

// manifest.json and timings.json of a `fleet run` output directory.

#include <string>
#include <vector>

namespace fleet::app {

/// An input file a world read, with its content hash.
struct HashedInput {
  std::string path;    ///< as the world refers to it
  std::string sha256;  ///< 64 hex digits
};

/// One world written into a run directory.
struct ManifestWorld {
  std::string name;                 ///< world name
  std::string file;                 ///< world file (or .scen) as given on the command line
  std::string dir;                  ///< its outputs, relative to the run directory (`.`: itself)
  std::vector<HashedInput> inputs;  ///< the world file, its map, heightmap, scenario
};

/// Wall-clock seconds of a run's phases.
struct PhaseSeconds {
  double load = 0.0;        ///< reading and validating world files
  double plan = 0.0;        ///< initial D* plans, sensing and repairs
  double coordinate = 0.0;  ///< coordination rounds
  double simulate = 0.0;    ///< the rest of stepping (velocity layer, physics, bookkeeping)
  double render = 0.0;      ///< frames and coordination.png (rendering and PNG writing)
  double write = 0.0;       ///< trace.csv, JSON outputs, manifest, JUnit, the swap
  /// Adds another's seconds phase by phase.
  PhaseSeconds& operator+=(const PhaseSeconds& o);
};

/// The inputs of a world: `files` (world file, map, heightmap, .scen; duplicates and empty
/// paths dropped), each with its SHA-256.
std::vector<HashedInput> hashInputs(const std::vector<std::string>& files);

/// manifest.json text for the run directory being written at `dir`: the command, Fleet's
/// version, the worlds with their inputs' hashes, and every file found under `dir` (sorted,
/// relative), except manifest.json itself, frames (per frames directory: a count and the
/// pattern) and the files in `varying` (listed apart: they differ from run to run).
std::string manifestJson(const std::string& dir, const std::vector<std::string>& command,
                         const std::vector<ManifestWorld>& worlds,
                         const std::vector<std::string>& varying);

/// timings.json text: `total` and the phases, then per world the same phases.
std::string timingsJson(double total, const PhaseSeconds& all,
                        const std::vector<std::string>& worldNames,
                        const std::vector<PhaseSeconds>& perWorld);

}  // namespace fleet::app
