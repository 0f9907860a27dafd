// Memory per robot (issue 15): builds N agents on Berlin_1_256 with seeded random far-apart
// tasks, plans each one's initial path (and, with `combined`, its exact cost to go, as a
// coordination round does) and reports the resident memory they hold.
//   ./build/bench/memory_bench 1000 combined
// Prints peak RSS (getrusage), RSS before and after the agents, and bytes per agent.
// Messages are broadcast but never delivered (no agent holds another's path), so the figure
// is each agent's own state: belief, planner graph, D* store, cost-to-go snapshot, paths.

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "fleet/comms/message_bus.hpp"
#include "fleet/sim/agent.hpp"
#include "fleet/world/movingai.hpp"

namespace {

// resident set size now (bytes), from /proc/self/statm
long residentBytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * 4096;
}

long peakBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss * 1024;
}

fleet::WorldSpec berlin(int robots, std::uint32_t seed) {
  using namespace fleet;
  const MovingAiMap map = loadMovingAiMap(FLEET_TEST_DATA_DIR "/movingai/Berlin_1_256.map");
  WorldSpec w;
  w.name = "Berlin_1_256 x" + std::to_string(robots);
  w.blocked = map.blocked;
  w.elevation = Grid<double>(map.blocked.width(), map.blocked.height(), 0.0);
  std::mt19937 rng(seed);
  std::vector<std::uint8_t> used(w.blocked.size(), 0);
  const auto freeCell = [&] {
    for (;;) {
      const Cell c{static_cast<int>(rng() % 256), static_cast<int>(rng() % 256)};
      if (w.blocked[c] || used[w.blocked.index(c)]) continue;
      used[w.blocked.index(c)] = 1;
      return c;
    }
  };
  for (int i = 0; i < robots; ++i) {
    RobotSpec r;
    r.name = "r" + std::to_string(i);
    r.start = freeCell();
    // far apart: at least 128 cells (Chebyshev) from the start
    for (;;) {
      r.goal = freeCell();
      if (std::max(std::abs(r.goal.x - r.start.x), std::abs(r.goal.y - r.start.y)) >= 128) break;
      used[w.blocked.index(r.goal)] = 0;
    }
    w.robots.push_back(r);
  }
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fleet;
  const int robots = argc > 1 ? std::atoi(argv[1]) : 100;
  const std::string strategy = argc > 2 ? argv[2] : "velocity";
  WorldSpec world = berlin(robots, 15);
  world.coordination.strategy = strategy == "combined" ? CoordinationSpec::Strategy::Combined
                                                       : CoordinationSpec::Strategy::VelocityOnly;
  const long before = residentBytes();
  // one prior map and graph for the team, as Simulation shares them
  const auto priors = std::make_shared<const PriorMaps>(world);
  std::vector<std::unique_ptr<RobotAgent>> agents;
  std::uint64_t expansions = 0;
  for (int i = 0; i < robots; ++i) {
    MessageBus bus(robots);  // dropped with what it holds: only the agent's own state stays
    agents.push_back(std::make_unique<RobotAgent>(i, world, priors));
    agents.back()->planInitial(0.0, bus);
    if (!agents.back()->paths().empty()) expansions += agents.back()->paths().back().expansions;
    // a coordination round: the remaining path, with the cost to go for space-time planning
    agents.back()->broadcastRemainingPath(centreOf(world.robots[i].start), 0.0, bus);
  }
  const long after = residentBytes();
  // the D* engine alone, on the first 20 queries: store, OPEN heap, keys
  std::size_t engine = 0, store = 0, open = 0;
  const int sample = std::min(robots, 20);
  for (int i = 0; i < sample; ++i) {
    GridPlanner planner(priors->graph(0), world.robots[i].goal);
    planner.plan(world.robots[i].start);
    if (strategy == "combined") planner.costToGo();
    engine += planner.engine().bytes();
    store += planner.engine().store().bytes();
    open += planner.engine().openSize() * 24;
  }
  std::printf("robots %d strategy %s\n", robots, strategy.c_str());
  std::printf("rss before agents   %10.1f MB\n", static_cast<double>(before) / 1e6);
  std::printf("rss after agents    %10.1f MB\n", static_cast<double>(after) / 1e6);
  std::printf("peak rss            %10.1f MB\n", static_cast<double>(peakBytes()) / 1e6);
  std::printf("bytes per agent     %10.0f\n", static_cast<double>(after - before) / robots);
  std::printf("D* engine bytes      %10.0f (store %.0f, OPEN entries %.0f)\n",
              static_cast<double>(engine) / sample, static_cast<double>(store) / sample,
              static_cast<double>(open) / sample);
  std::printf("expansions per plan %10.0f\n", static_cast<double>(expansions) / robots);
  return 0;
}
