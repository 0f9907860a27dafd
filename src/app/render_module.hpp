#pragma once

// The GL backend as `fleet` uses it: libfleet_gl.so, opened by the loader of
// fleet/views/frame_module_loader.hpp the first time frames are rendered, so commands that
// draw nothing never load OSMesa (and libLLVM with it).

#include <memory>

#include "fleet/views/frame_module_loader.hpp"

namespace fleet::app {

/// Frames of `sim` drawn by the GL module. The module is looked for at $FLEET_GL_MODULE if
/// set, else next to the executable (/proc/self/exe), else at the install-relative path
/// (<prefix>/lib/fleet/); opened once and kept. Throws std::runtime_error naming the places
/// looked at if it is missing or does not fit this binary (`fleet` exits 3).
std::unique_ptr<FrameSink> openFrames(const Simulation& sim, const FrameOptions& options);

}  // namespace fleet::app
