// The entry point of libfleet_gl.so: FrameRecorder (and with it OSMesa) behind FrameSink.

#include "fleet/views/frame_module.hpp"

#include <cstdio>

namespace fleet {
namespace {

class RecorderSink final : public FrameSink {
 public:
  RecorderSink(const Simulation& sim, const FrameOptions& options) : recorder_(sim, options) {}
  void capture(bool last) override { recorder_.capture(last); }
  int finish() override { return recorder_.finish(); }
  int framesRendered() const override { return recorder_.framesRendered(); }

 private:
  FrameRecorder recorder_;
};

}  // namespace
}  // namespace fleet

extern "C" __attribute__((visibility("default"))) fleet::FrameSink* fleet_gl_open_frames(
    const fleet::FrameModuleAbi& abi, const fleet::Simulation& sim,
    const fleet::FrameOptions& options, char* error, std::size_t errorSize) {
  const fleet::FrameModuleAbi mine;
  if (abi.version != mine.version || abi.simulationSize != mine.simulationSize ||
      abi.optionsSize != mine.optionsSize) {
    std::snprintf(error, errorSize,
                  "built for another fleet (interface %d, simulation %zu bytes, options %zu "
                  "bytes; this fleet: %d, %zu, %zu)",
                  mine.version, mine.simulationSize, mine.optionsSize, abi.version,
                  abi.simulationSize, abi.optionsSize);
    return nullptr;
  }
  return new fleet::RecorderSink(sim, options);
}
