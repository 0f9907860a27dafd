// Frame throughput (issue 4): a two-robot world rendered at 800x800, PNGs encoded on worker
// threads.   ./build/bench/frames_bench --benchmark_counters_tabular=true
// `frames_per_second` counts frames written (rendered, encoded and on disk) per wall second.

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "fleet/render/frame_recorder.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

void BM_CrossingFrames800(benchmark::State& state) {
  static const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/crossing.yaml");
  const std::string dir = (std::filesystem::temp_directory_path() / "fleet_frames_bench").string();
  int frames = 0;
  const auto began = std::chrono::steady_clock::now();
  for (auto _ : state) {
    Simulation sim(world);
    sim.setRecordTrace(false);
    FrameOptions options;
    options.dir = dir;
    options.fps = 10;
    FrameRecorder recorder(sim, options);
    recorder.capture();
    // 20 simulated seconds: 201 frames
    while (sim.time() < 20.0 - 1e-9 && !sim.finished()) {
      sim.step();
      recorder.capture();
    }
    frames += recorder.finish();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  state.counters["frames_per_second"] = frames / wall;
  std::filesystem::remove_all(dir);
}

BENCHMARK(BM_CrossingFrames800)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace fleet

BENCHMARK_MAIN();
