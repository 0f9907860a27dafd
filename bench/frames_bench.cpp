// Frame throughput (issue 4): a two-robot world rendered at 800x800, PNGs encoded on worker
// threads; and (issues 13, 15) 100- and 1000-robot worlds with their HUD panel.
//   ./build/bench/frames_bench --benchmark_counters_tabular=true
// `frames_per_second` counts frames written (rendered, HUD drawn, encoded and on disk) per
// wall second, simulation steps included; `cpu_ms_per_frame` is the process's CPU time (all
// threads: rendering, llvmpipe's, the PNG worker) per frame over the same span, which other
// load on the machine disturbs far less than the wall-clock rate.

#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <string>

#include "fleet/views/frame_recorder.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

// CPU seconds used so far by the whole process (every thread)
double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

void BM_CrossingFrames800(benchmark::State& state) {
  static const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/crossing.yaml");
  const std::string dir = (std::filesystem::temp_directory_path() / "fleet_frames_bench").string();
  int frames = 0;
  const auto began = std::chrono::steady_clock::now();
  const double cpuBegan = processCpuSeconds();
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
  state.counters["cpu_ms_per_frame"] = (processCpuSeconds() - cpuBegan) * 1000.0 / frames;
  std::filesystem::remove_all(dir);
}

BENCHMARK(BM_CrossingFrames800)->Unit(benchmark::kMillisecond)->Iterations(3);

// 100 robots on a 50 x 50 floor in 50 columns, two per column driving north, the one behind
// (from y = 0 to 49) passing the one ahead (2 to 47): predicted collisions, so each frame has
// a collision marker per column and the superseded first paths of the robots that re-plan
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
  double cpu = 0;
  for (auto _ : state) {
    Simulation sim(world);
    sim.setRecordTrace(false);
    sim.step();  // plans and coordinates at t = 0
    FrameOptions options;
    options.dir = dir;
    options.fps = 10;
    options.view = state.range(0) == 0 ? SceneCamera::Kind::Perspective : SceneCamera::Kind::Top;
    const auto began = std::chrono::steady_clock::now();
    const double cpuBegan = processCpuSeconds();
    FrameRecorder recorder(sim, options);
    recorder.capture();
    while (sim.time() < 20.0 - 1e-9 && !sim.finished()) {
      sim.step();
      recorder.capture();
    }
    frames += recorder.finish();
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    cpu += processCpuSeconds() - cpuBegan;
  }
  state.counters["frames_per_second"] = frames / wall;
  state.counters["cpu_ms_per_frame"] = cpu * 1000.0 / frames;
  std::filesystem::remove_all(dir);
}

BENCHMARK(BM_HundredRobotFrames800)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

// 1000 robots on a 100 x 100 floor: 100 columns of ten, each robot driving 8 cells north in
// its own 10-cell band (no conflicts: planning stays cheap; every robot, goal and path drawn)
WorldSpec thousandRobots() {
  std::string yaml = "name: thousand\ngrid: {width: 100, height: 100}\nrobots:\n";
  for (int i = 0; i < 1000; ++i) {
    const int x = i % 100;
    const int y = 10 * (i / 100);
    yaml += "  - {name: robot_" + std::to_string(i) + ", start: [" + std::to_string(x) + ", " +
            std::to_string(y) + "], goal: [" + std::to_string(x) + ", " + std::to_string(y + 8) +
            "]}\n";
  }
  return parseWorld(yaml, "thousand.yaml");
}

// frames of the 1000-robot world at 800x800 over its first 7 simulated seconds (71 frames, all
// robots moving), timed from after the planning at t = 0; range(0) as above
void BM_ThousandRobotFrames800(benchmark::State& state) {
  static const WorldSpec world = thousandRobots();
  const std::string dir = (std::filesystem::temp_directory_path() / "fleet_frames_bench").string();
  int frames = 0;
  double wall = 0;
  double cpu = 0;
  for (auto _ : state) {
    Simulation sim(world);
    sim.setRecordTrace(false);
    sim.step();  // plans and coordinates at t = 0
    FrameOptions options;
    options.dir = dir;
    options.fps = 10;
    options.view = state.range(0) == 0 ? SceneCamera::Kind::Perspective : SceneCamera::Kind::Top;
    const auto began = std::chrono::steady_clock::now();
    const double cpuBegan = processCpuSeconds();
    FrameRecorder recorder(sim, options);
    recorder.capture();
    while (sim.time() < 7.0 - 1e-9 && !sim.finished()) {
      sim.step();
      recorder.capture();
    }
    frames += recorder.finish();
    wall += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began)
                .count() /
            1000.0;
    cpu += processCpuSeconds() - cpuBegan;
  }
  state.counters["frames_per_second"] = frames / wall;
  state.counters["cpu_ms_per_frame"] = cpu * 1000.0 / frames;
  std::filesystem::remove_all(dir);
}

BENCHMARK(BM_ThousandRobotFrames800)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace fleet

BENCHMARK_MAIN();
