// Frame throughput (issue 4): a two-robot world rendered at 800x800, PNGs encoded on worker
// threads; and (issue 13) a 100-robot world with its HUD panel.
//   ./build/bench/frames_bench --benchmark_counters_tabular=true
// `frames_per_second` counts frames written (rendered, HUD drawn, encoded and on disk) per
// wall second, simulation steps included.

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>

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

// 100 robots on a 50 x 50 floor in 50 columns, two per column driving north one behind the
// other (no conflicts: the cost is in the frames, not in coordination)
WorldSpec hundredRobots() {
  std::string yaml = "name: hundred\ngrid: {width: 50, height: 50}\nrobots:\n";
  for (int i = 0; i < 100; ++i) {
    const int x = i % 50;
    const int row = i / 50;
    yaml += "  - {name: robot_" + std::to_string(i) + ", start: [" + std::to_string(x) + ", " +
            std::to_string(2 * row) + "], goal: [" + std::to_string(x) + ", " +
            std::to_string(49 - 2 * row) + "]}\n";
  }
  return parseWorld(yaml, "hundred.yaml");
}

// frames of the 100-robot world at 800x800 over 20 simulated seconds (201 frames), timed
// from after the planning at t = 0; range(0): 0 perspective, 1 top (with labels off: > 30)
void BM_HundredRobotFrames800(benchmark::State& state) {
  static const WorldSpec world = hundredRobots();
  const std::string dir = (std::filesystem::temp_directory_path() / "fleet_frames_bench").string();
  int frames = 0;
  double wall = 0;
  for (auto _ : state) {
    Simulation sim(world);
    sim.setRecordTrace(false);
    sim.step();  // plans and coordinates at t = 0
    FrameOptions options;
    options.dir = dir;
    options.fps = 10;
    options.view = state.range(0) == 0 ? SceneCamera::Kind::Perspective : SceneCamera::Kind::Top;
    const auto began = std::chrono::steady_clock::now();
    FrameRecorder recorder(sim, options);
    recorder.capture();
    while (sim.time() < 20.0 - 1e-9 && !sim.finished()) {
      sim.step();
      recorder.capture();
    }
    frames += recorder.finish();
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  }
  state.counters["frames_per_second"] = frames / wall;
  std::filesystem::remove_all(dir);
}

BENCHMARK(BM_HundredRobotFrames800)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace fleet

BENCHMARK_MAIN();
