// Renderer and PNG encoder benchmarks (issue 4): one 800x800 frame of a two-robot 21x21
// scene, drawn by OSMesa (llvmpipe, 4x MSAA) and encoded by libpng (level 1, up filter).
//   ./build/bench/render_bench

#include <benchmark/benchmark.h>

#include "fleet/render/image.hpp"
#include "fleet/render/renderer.hpp"
#include "fleet/render/scene.hpp"

namespace fleet {
namespace {

SceneBox box(double x, double y, double side, const Rgba& color) {
  SceneBox b;
  b.centre = {x, y, side / 2};
  b.size = {side, side, side};
  b.color = color;
  return b;
}

// The showcase world's picture: two robots, their goals, an obstacle, current and old paths.
Scene twoRobots(SceneCamera::Kind kind) {
  Scene scene;
  scene.gridWidth = 21;
  scene.gridHeight = 21;
  scene.camera = defaultCamera(21, 21, kind);
  const Rgba red{0.9f, 0.1f, 0.1f, 1};
  const Rgba green{0.1f, 0.7f, 0.2f, 1};
  scene.boxes.push_back(box(3, 3, 0.8, red));
  scene.boxes.push_back(box(17, 3, 0.8, green));
  scene.boxes.back().outlined = true;
  scene.boxes.push_back(box(20, 20, 1.2, Rgba{red.r, red.g, red.b, 0.35f}));
  scene.boxes.push_back(box(0, 20, 1.2, Rgba{green.r, green.g, green.b, 0.35f}));
  SceneBox obstacle = box(10, 6, 1, Rgba{0.95f, 0.55f, 0.7f, 1});
  obstacle.size.x() = 3;
  scene.boxes.push_back(obstacle);
  SceneLine path;
  path.color = red;
  path.points = {{3, 3, 0.05}, {8, 8, 0.05}, {8, 12, 0.05}, {20, 20, 0.05}};
  scene.lines.push_back(path);
  path.color = green;
  path.points = {{17, 3, 0.05}, {0, 20, 0.05}};
  scene.lines.push_back(path);
  path.color = Rgba{red.r, red.g, red.b, 0.35f};
  path.points = {{0, 0, 0.04}, {20, 20, 0.04}};
  scene.lines.push_back(path);
  return scene;
}

void BM_Render(benchmark::State& state) {
  const auto kind = static_cast<SceneCamera::Kind>(state.range(0));
  const Scene scene = twoRobots(kind);
  Renderer renderer(800, 800);
  for (auto _ : state) {
    Image image = renderer.render(scene);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Render)
    ->Arg(static_cast<int>(SceneCamera::Kind::Perspective))
    ->Arg(static_cast<int>(SceneCamera::Kind::Top))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_EncodePng(benchmark::State& state) {
  const auto kind = static_cast<SceneCamera::Kind>(state.range(0));
  Renderer renderer(800, 800);
  const Image image = renderer.render(twoRobots(kind));
  std::size_t bytes = 0;
  for (auto _ : state) {
    const auto png = encodePng(image);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_kB"] = static_cast<double>(bytes) / 1000.0;
}
BENCHMARK(BM_EncodePng)
    ->Arg(static_cast<int>(SceneCamera::Kind::Perspective))
    ->Arg(static_cast<int>(SceneCamera::Kind::Top))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace fleet

BENCHMARK_MAIN();
