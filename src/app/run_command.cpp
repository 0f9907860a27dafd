// `fleet run`: simulate worlds headless and write their outputs; optionally check each
// world's `expect:` block (exit 1 on any failure) and write a JUnit report.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "fleet/sim/expectations.hpp"
#include "fleet/sim/run_outputs.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet::app {
namespace {

struct RunOptions {
  std::vector<std::string> worlds;
  std::string out;
  bool noFrames = false;
  bool check = false;
  std::string junit;
};

void printSummary(const RunSummary& s, double wallSeconds, const std::string& dir) {
  std::printf(
      "%s: %s at t = %.2f s (makespan %.2f s; %.3f s wall), contacts robot-robot %d, "
      "robot-obstacle %d\n",
      s.world.c_str(), s.status.c_str(), s.time, s.makespan, wallSeconds, s.robotRobotContacts,
      s.robotObstacleContacts);
  for (const RobotSummary& r : s.robots) {
    const char* state = r.reachedGoal ? "arrived" : r.unreachable ? "unreachable" : "en route";
    std::printf("  %-10s %s at %.2f s, travelled %.2f cells, idle %.2f s, %d replan%s\n",
                r.name.c_str(), state, r.arrivalTime, r.pathLength, r.idleTime, r.replans,
                r.replans == 1 ? "" : "s");
  }
  std::printf("  outputs: %s/summary.json, trace.csv, paths.json\n", dir.c_str());
}

int runWorlds(const RunOptions& o) {
  // load every world first: a bad file stops the batch before anything runs
  std::vector<WorldSpec> worlds;
  for (const std::string& path : o.worlds) worlds.push_back(loadWorld(path));
  std::vector<CheckedRun> checked;
  bool allHold = true;
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    const WorldSpec& world = worlds[i];
    std::string dir = o.out.empty() ? "renders/" + world.name : o.out;
    if (worlds.size() > 1 && !o.out.empty()) dir = o.out + "/" + world.name;
    const auto began = std::chrono::steady_clock::now();
    Simulation sim(world);
    sim.run();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    writeRunOutputs(sim, dir);
    printSummary(sim.summary(), wall, dir);
    if (o.check) {
      CheckedRun run{world.name, o.worlds[i], sim.summary(), {}, world.expect.present};
      if (world.expect.present) run.failures = checkExpectations(world.expect, sim.summary());
      if (!world.expect.present) {
        std::printf("  check: no expect: block in the world\n");
      } else if (run.failures.empty()) {
        std::printf("  check: all expectations hold\n");
      } else {
        // formatFailures gives one "  field: expected ..., got ..." line per failure
        std::printf("  check: %zu failed\n", run.failures.size());
        std::istringstream lines(formatFailures(run.failures));
        for (std::string line; std::getline(lines, line);) std::printf("  %s\n", line.c_str());
      }
      allHold = allHold && run.failures.empty();
      checked.push_back(std::move(run));
    }
  }
  if (!o.junit.empty()) writeFileAtomically(o.junit, junitXml(checked));
  return allHold ? kExitOk : 1;
}

}  // namespace

Command addRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run",
                                 "Simulate worlds headless; write summary.json, "
                                 "trace.csv and paths.json");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("worlds", o->worlds, "World files (.yaml)")->required();
  cmd->add_option("--out", o->out,
                  "Output directory (default renders/<world>; with several worlds, "
                  "DIR/<world>)");
  cmd->add_flag("--no-frames", o->noFrames, "Do not render frames (headless regression runs)");
  cmd->add_flag("--check", o->check,
                "Check each world's expect: block; exit 1 with a list of what failed");
  cmd->add_option("--junit", o->junit, "Write a JUnit XML report of the checks to FILE");
  return {cmd, [o] {
            if (!o->junit.empty()) o->check = true;
            return runWorlds(*o);
          }};
}

}  // namespace fleet::app
