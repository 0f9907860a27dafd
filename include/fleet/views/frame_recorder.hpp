#pragma once

// Frames of a run: scenes built on the calling thread (from the simulation), rendered on a
// thread of their own (one GL context), HUD drawn and PNGs encoded and written on worker
// threads, so stepping, drawing and compression overlap.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "fleet/render/frame_png.hpp"
#include "fleet/render/hud.hpp"
#include "fleet/render/image.hpp"
#include "fleet/render/renderer.hpp"
#include "fleet/render/text.hpp"
#include "fleet/views/scene_builder.hpp"

namespace fleet {

/// How frames are made.
struct FrameOptions {
  int width = 800;                                          ///< pixels
  int height = 800;                                         ///< pixels
  double fps = 10.0;                                        ///< frames per simulated second
  SceneCamera::Kind view = SceneCamera::Kind::Perspective;  ///< camera
  std::string dir;                                          ///< frames go to dir/frame_NNNNNN.png
  /// Window of simulated seconds: frame i is due at from + i / fps while that is <= to
  /// (numbered from 0 in the window). Default: the whole run.
  double from = 0.0;
  double to = std::numeric_limits<double>::infinity();  ///< end of the window (inclusive)
  /// Exactly one frame (`fleet run --at`): the one due at `from` (= to), or the final state
  /// if the run ends before it.
  bool single = false;
  int encodeThreads = 1;  ///< PNG workers (1 beats 2 on 2 cores: llvmpipe needs the other)
};

/// Captures frames of a simulation at a fixed simulated frame rate.
class FrameRecorder {
 public:
  /// A recorder for `sim`; creates options.dir. Throws std::runtime_error if it cannot.
  FrameRecorder(const Simulation& sim, const FrameOptions& options);
  ~FrameRecorder();
  FrameRecorder(const FrameRecorder&) = delete;
  FrameRecorder& operator=(const FrameRecorder&) = delete;

  /// Renders every frame of the window due by the simulation's current time; with `last`,
  /// also the final state if no frame shows it yet and it lies in the window (single: if no
  /// frame was rendered). Call after each step.
  void capture(bool last = false);
  /// Waits until every queued frame is rendered and its PNG written; returns the number of
  /// frames. Rethrows the first render or write error (capture does too, once it is known).
  int finish();
  /// Frames captured so far (their scenes built; rendered and written in the background).
  int framesRendered() const { return nextFrame_; }

 private:
  void renderFrame();
  void renderScenes();
  void work(const TextPainter& text, FramePngEncoder& png);

  const Simulation& sim_;
  FrameOptions options_;
  SceneBuilder builder_;
  Renderer renderer_;
  int nextFrame_ = 0;
  double lastFrameTime_ = -1.0;

  struct Job {
    int index;
    Image image;
    SceneHud hud;
  };
  struct Pending {
    int index;
    Scene scene;
  };
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Pending> scenes_;      // built, waiting for the rendering thread
  std::deque<Job> queue_;           // rendered, waiting for a PNG worker
  std::vector<Image> spareImages_;  // written frames' buffers, reused (no page faults)
  bool stopping_ = false;
  std::string error_;
  int written_ = 0;
  std::vector<std::unique_ptr<TextPainter>> painters_;      // one per worker (FreeType per thread)
  std::vector<std::unique_ptr<FramePngEncoder>> encoders_;  // one per worker (its last frame)
  std::vector<std::thread> workers_;
  std::thread renderThread_;  // the only user of renderer_ after construction
};

}  // namespace fleet
