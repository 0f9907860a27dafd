// `fleet run`: simulate worlds headless and write their outputs; optionally check each
// world's `expect:` block (exit 1 on any failure) and write a JUnit report.

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "app/arguments.hpp"
#include "app/commands.hpp"
#include "app/world_files.hpp"
#include "fleet/render/coordination_image.hpp"
#include "fleet/render/frame_recorder.hpp"
#include "fleet/sim/expectations.hpp"
#include "fleet/sim/run_outputs.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/movingai_scenario.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet::app {
namespace {

struct RunOptions {
  std::vector<std::string> worlds;
  std::string out;
  bool noFrames = false;
  bool check = false;
  std::string junit;
  std::string size;  // WxH, default the world's render size
  std::string view;  // perspective | top, default the world's
  bool video = false;
  std::string map;  // --map/--scen/--agents/--offset: a MovingAI instance instead of worlds
  std::string scen;
  int agents = 0;
  int offset = 0;
  bool instance = false;  // any of the four was given
};

// the worlds to run: the files given, or the MovingAI instance of --map/--scen/--agents
std::vector<WorldSpec> loadRunWorlds(const RunOptions& o, std::vector<std::string>& sources) {
  if (!o.instance) {
    if (o.worlds.empty()) argumentError("run", "give WORLD.yaml... or --map, --scen and --agents");
    std::vector<WorldSpec> worlds;
    for (const std::string& path : o.worlds) worlds.push_back(loadWorldFile(path));
    sources = o.worlds;
    return worlds;
  }
  if (!o.worlds.empty())
    argumentError("--map", "give either world files or --map/--scen, not both");
  if (o.map.empty())
    argumentError("--map", "--scen and --agents need a MovingAI map --map FILE.map");
  if (o.scen.empty())
    argumentError("--scen", "--map and --agents need a scenario --scen FILE.scen");
  if (o.agents < 1 || o.agents > 1000)
    argumentError("--agents",
                  "expected a number of robots in 1..1000, got " + std::to_string(o.agents));
  if (o.offset < 0)
    argumentError("--offset", "expected a row number >= 0, got " + std::to_string(o.offset));
  sources = {o.scen};
  return {loadMovingAiScenarioWorld(o.map, o.scen, o.agents, o.offset)};
}

// "WxH" -> (w, h); throws an InputError naming --size
std::pair<int, int> parseSize(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos)
    argumentError("--size", "expected WxH, e.g. 800x800, got \"" + text + "\"");
  const auto w = parseIntegers(text.substr(0, x), 1, "--size", "WxH");
  const auto h = parseIntegers(text.substr(x + 1), 1, "--size", "WxH");
  if (w[0] < 16 || h[0] < 16 || w[0] > 8192 || h[0] > 8192)
    argumentError("--size", "each side must be 16..8192 pixels, got " + text);
  return {w[0], h[0]};
}

// simulates, rendering frames if asked; prints a progress line on a terminal
void simulate(Simulation& sim, FrameRecorder* frames) {
  const bool tty = isatty(fileno(stderr)) != 0;
  const auto began = std::chrono::steady_clock::now();
  auto lastReport = began;
  bool reported = false;
  if (frames != nullptr) frames->capture();
  while (!sim.finished()) {
    sim.step();
    if (frames != nullptr) frames->capture(sim.finished());
    if (!tty || (sim.steps() & 63) != 0) continue;
    const auto now = std::chrono::steady_clock::now();
    if (now - began < std::chrono::seconds(1) || now - lastReport < std::chrono::milliseconds(250))
      continue;
    lastReport = now;
    reported = true;
    std::fprintf(stderr, "\r%s: t = %.1f s simulated, %d frames", sim.world().name.c_str(),
                 sim.time(), frames != nullptr ? frames->framesRendered() : 0);
  }
  if (reported) std::fprintf(stderr, "\n");
}

// frames -> run.mp4 through ffmpeg, if it is installed
void writeVideo(const std::string& dir, double fps) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    std::printf("  video: ffmpeg is not installed (apt-get install ffmpeg); no run.mp4\n");
    return;
  }
  const std::string rate = std::to_string(fps);
  const std::string pattern = dir + "/frames/frame_%06d.png";
  const std::string output = dir + "/run.mp4";
  const pid_t pid = fork();
  if (pid == 0) {
    execlp("ffmpeg", "ffmpeg", "-y", "-loglevel", "error", "-framerate", rate.c_str(), "-i",
           pattern.c_str(), "-c:v", "libx264", "-pix_fmt", "yuv420p", "-vf",
           "pad=ceil(iw/2)*2:ceil(ih/2)*2", output.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(output + ": ffmpeg failed");
  std::printf("  video: %s\n", output.c_str());
}

void printSummary(const RunSummary& s, double wallSeconds, double planSeconds,
                  const std::string& dir) {
  std::printf(
      "%s: %s at t = %.2f s (makespan %.2f s; %.3f s wall, %.3f s of it planning at t = 0), "
      "contacts robot-robot %d, robot-obstacle %d\n",
      s.world.c_str(), s.status.c_str(), s.time, s.makespan, wallSeconds, planSeconds,
      s.robotRobotContacts, s.robotObstacleContacts);
  for (const RobotSummary& r : s.robots) {
    const char* state = r.reachedGoal   ? "arrived"
                        : r.unreachable ? "unreachable"
                        : r.deadlocked  ? "deadlocked"
                        : r.trapped     ? "trapped"
                                        : "en route";
    std::printf("  %-10s %s at %.2f s, travelled %.2f cells, idle %.2f s, %d replan%s\n",
                r.name.c_str(), state, r.arrivalTime.value_or(s.time), r.pathLength, r.idleTime,
                r.replans, r.replans == 1 ? "" : "s");
  }
  if (!s.deadlocked.empty()) std::printf("  deadlock: %s\n", s.deadlockReason.c_str());
  std::printf(
      "  outputs: %s/summary.json, trace.csv, paths.json, coordination.json, schedule.json\n",
      dir.c_str());
}

int runWorlds(const RunOptions& o) {
  // load every world first: a bad file stops the batch before anything runs
  std::vector<std::string> sources;
  const std::vector<WorldSpec> worlds = loadRunWorlds(o, sources);
  std::vector<CheckedRun> checked;
  bool allHold = true;
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    const WorldSpec& world = worlds[i];
    std::string dir = o.out.empty() ? "renders/" + world.name : o.out;
    if (worlds.size() > 1 && !o.out.empty()) dir = o.out + "/" + world.name;
    const auto began = std::chrono::steady_clock::now();
    Simulation sim(world);  // every robot plans and the team coordinates at t = 0
    const double planned =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    std::unique_ptr<FrameRecorder> frames;
    FrameOptions frameOptions;
    if (!o.noFrames) {
      frameOptions.width = world.render.width;
      frameOptions.height = world.render.height;
      if (!o.size.empty()) std::tie(frameOptions.width, frameOptions.height) = parseSize(o.size);
      const std::string view = o.view.empty() ? world.render.view : o.view;
      frameOptions.view = view == "top" ? SceneCamera::Kind::Top : SceneCamera::Kind::Perspective;
      frameOptions.fps = world.render.fps;
      frameOptions.dir = dir + "/frames";
      frames = std::make_unique<FrameRecorder>(sim, frameOptions);
    }
    simulate(sim, frames.get());
    RunSummary summary = sim.summary();
    if (frames) summary.framesWritten = frames->finish();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    writeRunOutputs(sim, summary, dir);
    printSummary(summary, wall, planned, dir);
    if (frames)
      std::printf("  frames: %d in %s\n", summary.framesWritten, frameOptions.dir.c_str());
    if (!o.noFrames && writeCoordinationPng(sim, dir + "/coordination.png"))
      std::printf("  coordination diagram: %s/coordination.png\n", dir.c_str());
    if (o.video && frames) writeVideo(dir, frameOptions.fps);
    if (o.check) {
      CheckedRun run{world.name, sources[i], sim.summary(), {}, world.expect.present};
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
                                 "Simulate worlds (or a MovingAI instance) headless; write "
                                 "summary.json, trace.csv, paths.json and schedule.json");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("worlds", o->worlds, "World files (.yaml)");
  const CLI::Option* instance[] = {
      cmd->add_option("--map", o->map, "A MovingAI .map to run instead of world files"),
      cmd->add_option("--scen", o->scen, "The MovingAI .scen whose rows become the robots"),
      cmd->add_option("--agents", o->agents,
                      "Robots: that many rows of --scen (distinct starts and goals)"),
      cmd->add_option("--offset", o->offset,
                      "First --scen row used (0: the row after `version 1`; default 0)")};
  cmd->add_option("--out", o->out,
                  "Output directory (default renders/<world>; with several worlds, "
                  "DIR/<world>)");
  cmd->add_flag("--no-frames", o->noFrames, "Do not render frames (headless regression runs)");
  cmd->add_flag("--check", o->check,
                "Check each world's expect: block; exit 1 with a list of what failed");
  cmd->add_option("--junit", o->junit, "Write a JUnit XML report of the checks to FILE");
  cmd->add_option("--size", o->size, "Frame size WxH (default the world's render size, 800x800)");
  cmd->add_option("--view", o->view, "Camera: perspective (3/4, default) or top")
      ->check(CLI::IsMember({"perspective", "top"}));
  cmd->add_flag("--video", o->video, "Also write run.mp4 with ffmpeg (if installed)");
  return {cmd, [o, instance] {
            for (const CLI::Option* option : instance) o->instance = o->instance || option->count();
            if (!o->junit.empty()) o->check = true;
            if (o->noFrames && o->video)
              argumentError("--video", "needs frames (drop --no-frames)");
            return runWorlds(*o);
          }};
}

}  // namespace fleet::app
