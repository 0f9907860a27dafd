// Semantic fuzzing of team runs: the bytes make a small world — a grid of 3..24 cells a side
// with random obstacles, 1..16 robots on distinct free cells with random goals, speeds and
// sizes, random drops, random coordination settings — which is loaded and simulated for a
// bounded number of steps. Loading may only fail with an InputError; the run may not fail,
// and a run that ends `ok` must have every robot standing on its goal.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include "fleet/core/diagnostic.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"

namespace {

constexpr std::uint64_t kMaxSteps = 1500;  // 25 simulated seconds at the default dt

using CellSet = std::set<std::pair<int, int>>;

std::pair<int, int> freeCell(FuzzedDataProvider& in, int w, int h, const CellSet& taken) {
  for (int tries = 0; tries < 8; ++tries) {
    const std::pair<int, int> c{in.ConsumeIntegralInRange(0, w - 1),
                                in.ConsumeIntegralInRange(0, h - 1)};
    if (taken.count(c) == 0) return c;
  }
  return {-1, -1};
}

std::string worldText(FuzzedDataProvider& in) {
  const int w = in.ConsumeIntegralInRange(3, 24);
  const int h = in.ConsumeIntegralInRange(3, 24);
  std::ostringstream y;
  y << "name: fuzz_team\ngrid: {width: " << w << ", height: " << h << "}\n";
  CellSet blocked;
  const int obstacles = in.ConsumeIntegralInRange(0, w * h / 3);
  if (obstacles > 0) {
    y << "obstacles:\n  - {cells: [";
    for (int i = 0; i < obstacles; ++i) {
      const std::pair<int, int> c{in.ConsumeIntegralInRange(0, w - 1),
                                  in.ConsumeIntegralInRange(0, h - 1)};
      blocked.insert(c);
      y << (i ? ", " : "") << "[" << c.first << ", " << c.second << "]";
    }
    y << "]}\n";
  }
  const int drops = in.ConsumeIntegralInRange(0, 3);
  if (drops > 0) {
    y << "events:\n";
    for (int i = 0; i < drops; ++i) {
      const int x0 = in.ConsumeIntegralInRange(0, w - 1), y0 = in.ConsumeIntegralInRange(0, h - 1);
      const int x1 = std::min(w - 1, x0 + in.ConsumeIntegralInRange(0, 2));
      const int y1 = std::min(h - 1, y0 + in.ConsumeIntegralInRange(0, 2));
      y << "  - {at: " << in.ConsumeIntegralInRange(0, 200) * 0.05 << ", drop: {rect: [" << x0
        << ", " << y0 << ", " << x1 << ", " << y1 << "]}}\n";
    }
  }
  const int robots = in.ConsumeIntegralInRange(1, 16);
  CellSet starts = blocked, goals = blocked;
  y << "robots:\n";
  static const double kSpeeds[] = {1.0, 1.0, 0.5, 2.0, 0.25, 3.0};
  static const double kSizes[] = {0.8, 0.8, 0.5, 1.0, 0.3, 0.95};
  for (int i = 0; i < robots; ++i) {
    const auto s = freeCell(in, w, h, starts);
    const auto g = freeCell(in, w, h, goals);
    if (s.first < 0 || g.first < 0) break;
    starts.insert(s);
    goals.insert(g);
    y << "  - {name: r" << i << ", start: [" << s.first << ", " << s.second << "], goal: ["
      << g.first << ", " << g.second << "], speed: " << in.PickValueInArray(kSpeeds)
      << ", size: " << in.PickValueInArray(kSizes)
      << ", priority: " << in.ConsumeIntegralInRange(0, 3) << "}\n";
  }
  static const char* kStrategies[] = {"combined", "velocity", "detour"};
  y << "coordination: {strategy: " << in.PickValueInArray(kStrategies)
    << ", max_exact_robots: " << in.ConsumeIntegralInRange(1, 5)
    << ", wait_bound: " << in.ConsumeIntegralInRange(0, 8) * 0.25
    << ", max_orders: " << in.ConsumeIntegralInRange(1, 8)
    << ", proposers: " << in.ConsumeIntegralInRange(1, 3)
    << ", safety_margin: " << in.ConsumeIntegralInRange(0, 4) * 0.05 << "}\n";
  y << "sim: {max_time: 60}\n";
  return y.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const std::string text = worldText(in);
  fleet::WorldSpec world;
  try {
    world = fleet::parseWorld(text, "fuzz_team.yaml", {});
  } catch (const fleet::InputError&) {
    return 0;
  }
  fleet::Simulation sim(world, 1);
  for (std::uint64_t i = 0; i < kMaxSteps && !sim.finished(); ++i) sim.step();
  const fleet::RunSummary& summary = sim.summary();
  if (sim.finished() && summary.status == "ok") {
    for (std::size_t i = 0; i < world.robots.size(); ++i) {
      const fleet::Vec2 at = sim.physics().position(static_cast<int>(i));
      const double dx = at.x() - world.robots[i].goal.x, dy = at.y() - world.robots[i].goal.y;
      if (std::hypot(dx, dy) > 0.5) {
        std::fprintf(stderr, "status ok but robot %zu stands at (%g, %g), goal (%d, %d)\n%s", i,
                     at.x(), at.y(), world.robots[i].goal.x, world.robots[i].goal.y, text.c_str());
        std::abort();
      }
    }
  }
  return 0;
}
