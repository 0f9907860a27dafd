#pragma once

// The frames of a run behind a virtual interface, so that `fleet` can draw them through the
// module libfleet_gl.so (opened with dlopen when the first frame is due) and never links
// OSMesa itself: linking it costs every process 90-190 ms before main (libLLVM's static
// initialisers). The module wraps FrameRecorder; tests link fleet::views_gl and use it
// directly.

#include <cstddef>

#include "fleet/sim/frame_sink.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/views/frame_recorder.hpp"

namespace fleet {

/// What the caller of the module's entry point was built with; the module refuses a
/// mismatch (a module left over from another build) instead of misreading the objects.
struct FrameModuleAbi {
  int version = 1;                                  ///< bumped when this interface changes
  std::size_t simulationSize = sizeof(Simulation);  ///< layout check of the simulation
  std::size_t optionsSize = sizeof(FrameOptions);   ///< layout check of the options
};

/// The module's entry point: a new FrameSink for `sim` (the caller owns it and deletes it
/// before the simulation), or nullptr with a message in `error` (size `errorSize`) when `abi`
/// does not match; throws what FrameRecorder's constructor throws.
using FrameModuleEntry = FrameSink* (*)(const FrameModuleAbi& abi, const Simulation& sim,
                                        const FrameOptions& options, char* error,
                                        std::size_t errorSize);

/// The exported name of the module's entry point (a FrameModuleEntry).
inline constexpr const char* kFrameModuleEntry = "fleet_gl_open_frames";
/// The module's file name, looked for next to the `fleet` executable.
inline constexpr const char* kFrameModuleFile = "libfleet_gl.so";

}  // namespace fleet
