#pragma once

// Opening the GL module libfleet_gl.so (fleet/views/frame_module.hpp) with dlopen the first
// time frames are due, so that programs and libraries that draw nothing never load OSMesa
// (and libLLVM with it): what `fleet` and the Python module both call. Needs no GL itself.

#include <memory>
#include <string>
#include <vector>

#include "fleet/views/frame_module.hpp"

namespace fleet {

/// Where and how a host looks for the GL module.
struct FrameModuleSearch {
  /// Directories that may hold kFrameModuleFile, in the order tried ($FLEET_GL_MODULE, when
  /// set, is tried alone instead).
  std::vector<std::string> dirs;
  /// How to do without frames, ending the error message (e.g. "run with --no-frames").
  std::string withoutFrames = "draw no frames";
};

/// The files tried for `search`, in order: $FLEET_GL_MODULE alone if set and not empty,
/// else kFrameModuleFile in each directory (the bare name, for the dynamic linker's search
/// path, if there are none).
std::vector<std::string> frameModuleCandidates(const FrameModuleSearch& search);

/// Frames of `sim` drawn by the GL module, opened once per process (from the first call's
/// `search`) and kept. The module resolves sim/, physics/, core/... against the object this
/// loader is linked into: an executable exports them (ENABLE_EXPORTS); a shared object that
/// was loaded RTLD_LOCAL (the Python module) is first made RTLD_GLOBAL. Throws
/// std::runtime_error naming every place tried if the module is missing or does not fit.
std::unique_ptr<FrameSink> openFrameModule(const Simulation& sim, const FrameOptions& options,
                                           const FrameModuleSearch& search);

/// The directory of the file (executable or shared object) that holds `address` (a function
/// of the caller's), "" if the dynamic linker does not say.
std::string directoryOfObject(const void* address);

}  // namespace fleet
