#pragma once

// The frames of a run as the run loop sees them (runWorld, fleet/sim/run_world.hpp): a virtual
// interface, so that neither sim/ nor `fleet` links the renderer. The GL module libfleet_gl.so
// implements it with FrameRecorder (fleet/views/frame_module.hpp).

namespace fleet {

/// Frames of one simulation (what FrameRecorder does, seen through the module boundary).
class FrameSink {
 public:
  /// Stops the recorder (its PNG workers are joined).
  virtual ~FrameSink() = default;
  /// FrameRecorder::capture: renders every frame due by the simulation's current time.
  virtual void capture(bool last) = 0;
  /// FrameRecorder::finish: waits for the queued PNGs; returns the number of frames.
  virtual int finish() = 0;
  /// Frames rendered so far.
  virtual int framesRendered() const = 0;
};

}  // namespace fleet
