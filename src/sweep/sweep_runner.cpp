#include "fleet/sweep/sweep_runner.hpp"

#include <chrono>
#include <utility>

#include "fleet/core/content_hash.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {

std::vector<SweepInput> worldInputs(const WorldSpec& spec) {
  std::vector<SweepInput> inputs;
  for (const auto& [role, file] : {std::pair<const char*, const std::string*>{"map", &spec.mapPath},
                                   {"heightmap", &spec.heightmapPath},
                                   {"scenario", &spec.scenarioPath}})
    if (!file->empty()) inputs.push_back({role, *file, contentHash(*file)});
  return inputs;
}

SweepWorld loadSweepWorld(const std::string& path, const WorldLoadOptions& options) {
  SweepWorld w;
  w.path = path;
  w.text = readWorldText(path);
  const WorldSpec spec = parseWorld(w.text, path, options);
  w.name = spec.name;
  w.inputs = worldInputs(spec);
  return w;
}

bool sameInputs(const std::vector<SweepInput>& a, const std::vector<SweepInput>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].role != b[i].role || a[i].hash != b[i].hash) return false;
  return true;
}

std::vector<WorldOverride> sweepOverrides(const std::vector<std::string>& paramNames,
                                          const std::vector<std::string>& values) {
  std::vector<WorldOverride> overrides;
  for (std::size_t i = 0; i < paramNames.size() && i < values.size(); ++i)
    overrides.push_back({paramNames[i], values[i]});
  return overrides;
}

RunResult runSweepConfiguration(const SweepWorld& world, const std::vector<std::string>& paramNames,
                                const std::vector<std::string>& values,
                                const WorldLoadOptions& options) {
  const auto began = std::chrono::steady_clock::now();
  const WorldSpec spec =
      parseWorldWithOverrides(world.text, world.path, sweepOverrides(paramNames, values), options);
  Simulation sim(spec, /*workerThreads=*/1);
  sim.setRecordTrace(false);
  const RunSummary& s = sim.run();
  RunResult r;
  r.run = {world.name, values};
  r.status = s.status;
  r.makespan = s.makespan;
  r.performanceIndex = s.performanceIndex;
  r.robotRobotContacts = s.robotRobotContacts;
  r.robotObstacleContacts = s.robotObstacleContacts;
  for (const RobotSummary& robot : s.robots) {
    r.pathLength += robot.pathLength;
    r.idleTime += robot.idleTime;
    r.replans += robot.replans;
  }
  for (const auto& agent : sim.agents())
    for (const PathRecord& p : agent->robot().paths()) r.expansions += p.expansions;
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return r;
}

}  // namespace fleet
