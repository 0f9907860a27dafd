#pragma once

// Limits on what a world (and the command line) may ask for, checked when the input is read
// so that nothing fails mid-run. Each value is explained in docs/world_file.md ("Limits").

#include <cstddef>
#include <cstdint>

namespace fleet::limits {

/// Smallest frame side in pixels (`render.width`/`height`, `--size`).
inline constexpr int kMinFrameSide = 16;
/// Largest frame side in pixels (`render.width`/`height`, `--size`).
inline constexpr int kMaxFrameSide = 8192;
/// Most pixels in one frame (width * height): 8192 x 8192, 256 MiB of RGBA plus depth.
inline constexpr std::int64_t kMaxFramePixels = std::int64_t{kMaxFrameSide} * kMaxFrameSide;

/// Longest world or robot name, in characters (UTF-8 code points).
inline constexpr std::size_t kMaxNameLength = 64;

/// Smallest robot footprint side, in cells: ten times Box2D's linear slop (0.005 units; the
/// physics works in cells), so the box is never welded to a point and contacts stay resolvable.
inline constexpr double kMinRobotSize = 0.05;
/// Largest robot footprint side, in cells.
inline constexpr double kMaxRobotSize = 100.0;

/// Slowest robot speed, in cells per second (a cell in under 17 minutes).
inline constexpr double kMinSpeed = 1e-3;
/// Fastest robot speed, in cells per second.
inline constexpr double kMaxSpeed = 1e6;

/// Most simulation steps times robots (max_time / dt * robots): trace.csv gets one row per
/// robot and step (streamed to disk, about 60-100 bytes a row) and a robot-step costs about
/// 3 us of simulation on a loaded 2-core machine, so a run stays within about a minute of
/// simulation and 2 GB of trace; the default 300 s at 1/60 s allows 1111 robots.
inline constexpr double kMaxRobotSteps = 2e7;

/// Longest coordination axis (samples of one robot's track) a world may lead to in the worst
/// case, a path through every free cell: 24 bytes a sample, 2.4 GB at worst (typical paths are
/// a few times the grid's side). Two equal-speed robots on the largest grid (2048 x 2048) stay
/// within it; src/coordination/track.cpp throws "axis too long" only at 1e9 samples (24 GB).
inline constexpr double kMaxAxisSteps = 1e8;
/// Shortest track segment that sets the team's coordination step (team_coordination.cpp).
inline constexpr double kMinStepSegment = 0.5;

/// Largest input file a world reads (world YAML, MovingAI map and scenario, heightmap PNG):
/// an 8192 x 8192 MovingAI map is 64 MiB of text.
inline constexpr std::uintmax_t kMaxInputFileBytes = 96ull << 20;

}  // namespace fleet::limits
