// `fleet run`: simulate worlds headless and write their outputs; optionally check each
// world's `expect:` block (exit 1 on any failure) and write a JUnit report. Each output
// directory is written whole in a staging directory and swapped in (see output_dir.hpp).

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "app/arguments.hpp"
#include "app/commands.hpp"
#include "app/output_dir.hpp"
#include "app/render_module.hpp"
#include "app/run_manifest.hpp"
#include "app/world_files.hpp"
#include "fleet/core/diagnostic.hpp"
#include "fleet/core/safe_file_name.hpp"
#include "fleet/sim/expectations.hpp"
#include "fleet/sim/run_outputs.hpp"
#include "fleet/sim/run_world.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/sweep/sweep_params.hpp"
#include "fleet/views/coordination_image.hpp"
#include "fleet/views/frame_recorder.hpp"
#include "fleet/world/limits.hpp"
#include "fleet/world/movingai_scenario.hpp"
#include "fleet/world/world_loader.hpp"
#include "fleet/world/world_overrides.hpp"

namespace fleet::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The last world's simulation, kept until the process ends: freeing a large one costs seconds
// (1000 robots: about a million D* pages and two million message-map nodes, each a cache miss),
// and `fleet` ends with _exit once every output is written (main.cpp, endProcess), so the
// kernel reclaims it at once. Sanitizer builds exit normally and destroy it here.
std::unique_ptr<Simulation> gLastSimulation;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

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
  std::string at;         // --at T: one frame at T
  std::string from;       // --from T0 / --to T1: frames only in that window
  std::string to;
  std::string fps;                  // --fps F: the worlds' render.fps overridden
  std::vector<std::string> params;  // --param NAME=VALUE, as fleet sweep reads them
  std::string traceEvery = "1";     // --trace-every N: trace.csv keeps every N-th step
};

// which frames: the options --at, --from, --to and --fps, checked
struct FrameWindow {
  bool single = false;
  double from = 0.0;
  double to = std::numeric_limits<double>::infinity();
  double fps = 0.0;  // 0: the world's render.fps
};

double parseSecondsArgument(const std::string& text, const std::string& option) {
  double v = 0.0;
  if (!parseFullNumber(text, v))
    argumentError(option, "expected a time in simulated seconds, got \"" + text + "\"");
  if (v < 0.0) argumentError(option, "must be >= 0 s, got " + text);
  return v;
}

FrameWindow frameWindow(const RunOptions& o) {
  FrameWindow w;
  const bool windowed = !o.at.empty() || !o.from.empty() || !o.to.empty() || !o.fps.empty();
  if (windowed && o.noFrames) {
    const char* option = !o.at.empty()     ? "--at"
                         : !o.from.empty() ? "--from"
                         : !o.to.empty()   ? "--to"
                                           : "--fps";
    argumentError(option, "chooses frames; it cannot be combined with --no-frames");
  }
  if (!o.at.empty()) {
    if (!o.from.empty() || !o.to.empty())
      argumentError("--at", "renders one frame; give either --at or --from/--to");
    w.single = true;
    w.from = w.to = parseSecondsArgument(o.at, "--at");
  }
  if (!o.from.empty()) w.from = parseSecondsArgument(o.from, "--from");
  if (!o.to.empty()) w.to = parseSecondsArgument(o.to, "--to");
  if (w.to < w.from) argumentError("--to", o.to + " s is before --from " + o.from + " s");
  if (!o.fps.empty()) {
    if (!parseFullNumber(o.fps, w.fps) || !(w.fps > 0.0) || w.fps > 1000.0)
      argumentError("--fps",
                    "expected frames per simulated second in (0, 1000], got \"" + o.fps + "\"");
  }
  return w;
}

// --param NAME=VALUE: the override syntax of fleet sweep, one value each
std::vector<WorldOverride> runOverrides(const std::vector<std::string>& params) {
  std::vector<WorldOverride> overrides;
  for (const std::string& text : params) {
    const SweepParam p = parseSweepParam(text);
    if (p.random || p.values.size() != 1)
      argumentError("--param " + p.name, "fleet run takes one value (NAME=VALUE), got \"" + p.spec +
                                             "\"; lists, ranges and random() are for fleet sweep");
    overrides.push_back({p.name, p.values.front()});
  }
  return overrides;
}

// the worlds to run: the files given, or the MovingAI instance of --map/--scen/--agents; the
// seconds each took to load and validate go to `loadSeconds`
std::vector<WorldSpec> loadRunWorlds(const RunOptions& o, std::vector<std::string>& sources,
                                     std::vector<double>& loadSeconds) {
  if (!o.instance) {
    if (o.worlds.empty()) argumentError("run", "give WORLD.yaml... or --map, --scen and --agents");
    const std::vector<WorldOverride> overrides = runOverrides(o.params);
    const WorldLoadOptions options = worldLoadOptions();
    std::vector<WorldSpec> worlds;
    for (const std::string& path : o.worlds) {
      const auto began = Clock::now();
      worlds.push_back(overrides.empty() ? loadWorldFile(path)
                                         : parseWorldWithOverrides(readWorldText(path), path,
                                                                   overrides, options));
      loadSeconds.push_back(secondsSince(began));
    }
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
  const auto began = Clock::now();
  const std::vector<WorldOverride> overrides = runOverrides(o.params);
  std::vector<WorldSpec> worlds{
      overrides.empty() ? loadMovingAiScenarioWorld(o.map, o.scen, o.agents, o.offset)
                        : loadMovingAiScenarioWorldWithOverrides(o.map, o.scen, o.agents, o.offset,
                                                                 overrides, worldLoadOptions())};
  loadSeconds.push_back(secondsSince(began));
  return worlds;
}

// two worlds of one call may not share a name (nor an output directory name)
void checkDistinctNames(const std::vector<WorldSpec>& worlds,
                        const std::vector<std::string>& sources) {
  std::map<std::string, std::size_t> byName;
  std::map<std::string, std::size_t> byDir;
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    const std::string& name = worlds[i].name;
    if (const auto it = byName.find(name); it != byName.end())
      throw InputError(Diagnostic{{sources[i], 0, 0},
                                  "name",
                                  "world name \"" + name + "\" is also the name of the world in " +
                                      sources[it->second] +
                                      "; the worlds of one fleet run need distinct names (each "
                                      "names its output directory)"});
    byName.emplace(name, i);
    // case-folding file systems would merge `A` and `a`
    std::string dir = safeFileName(name);
    for (char& c : dir) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (const auto it = byDir.find(dir); it != byDir.end())
      throw InputError(Diagnostic{{sources[i], 0, 0},
                                  "name",
                                  "world name \"" + name + "\" and \"" + worlds[it->second].name +
                                      "\" (in " + sources[it->second] +
                                      ") give the same output directory on a file system that "
                                      "ignores case; rename one"});
    byDir.emplace(dir, i);
  }
}

// "WxH" -> (w, h); throws an InputError naming --size
std::pair<int, int> parseSize(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos)
    argumentError("--size", "expected WxH, e.g. 800x800, got \"" + text + "\"");
  const auto w = parseIntegers(text.substr(0, x), 1, "--size", "WxH");
  const auto h = parseIntegers(text.substr(x + 1), 1, "--size", "WxH");
  if (w[0] < limits::kMinFrameSide || h[0] < limits::kMinFrameSide ||
      w[0] > limits::kMaxFrameSide || h[0] > limits::kMaxFrameSide)
    argumentError("--size", "each side must be " + std::to_string(limits::kMinFrameSide) + ".." +
                                std::to_string(limits::kMaxFrameSide) + " pixels, got " + text);
  return {w[0], h[0]};
}

// a progress line on a terminal (runWorld calls it every 64 steps), at most every 250 ms
// after the first second
std::function<void(const Simulation&, int)> progressLine(bool& reported) {
  if (isatty(fileno(stderr)) == 0) return {};
  const auto began = Clock::now();
  return [began, lastReport = began, &reported](const Simulation& sim, int frames) mutable {
    const auto now = Clock::now();
    if (now - began < std::chrono::seconds(1) || now - lastReport < std::chrono::milliseconds(250))
      return;
    lastReport = now;
    reported = true;
    std::fprintf(stderr, "\r%s: t = %.1f s simulated, %d frames", sim.world().name.c_str(),
                 sim.time(), frames);
  };
}

// frames -> run.mp4 through ffmpeg, if it is installed
bool writeVideo(const std::string& dir, double fps) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    std::printf("  video: ffmpeg is not installed (apt-get install ffmpeg); no run.mp4\n");
    return false;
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
  return true;
}

void printSummary(const RunSummary& s, double planSeconds, const std::string& dir) {
  std::printf(
      "%s: %s at t = %.2f s (makespan %.2f s; %.3f s of wall time planning at t = 0), "
      "contacts robot-robot %d, robot-obstacle %d\n",
      s.world.c_str(), s.status.c_str(), s.time, s.makespan, planSeconds, s.robotRobotContacts,
      s.robotObstacleContacts);
  for (const RobotSummary& r : s.robots) {
    const char* state = r.reachedGoal   ? "arrived"
                        : r.unreachable ? "unreachable"
                        : r.deadlocked  ? "deadlocked"
                        : r.trapped     ? "trapped"
                                        : "en route";
    // a time only for an arrival: the others have none (summary.json: arrival_time null)
    char when[48] = "";
    if (r.arrivalTime) std::snprintf(when, sizeof when, " at %.2f s", *r.arrivalTime);
    std::printf("  %-10s %s%s, travelled %.2f cells, idle %.2f s, %d replan%s\n", r.name.c_str(),
                state, when, r.pathLength, r.idleTime, r.replans, r.replans == 1 ? "" : "s");
  }
  if (!s.deadlocked.empty()) std::printf("  deadlock: %s\n", s.deadlockReason.c_str());
  if (s.status == "timeout") {
    const auto enRoute = std::count_if(s.robots.begin(), s.robots.end(), [](const RobotSummary& r) {
      return !r.reachedGoal && !r.unreachable && !r.deadlocked && !r.trapped;
    });
    if (enRoute > 0)
      std::printf(
          "  timeout: %ld robot%s still en route at sim.max_time (%.0f s); give more time with "
          "sim: {max_time: S} in the world file or --param sim.max_time=S\n",
          static_cast<long>(enRoute), enRoute == 1 ? "" : "s", s.time);
  }
  std::printf(
      "  outputs: %s/summary.json, trace.csv, paths.json, coordination.json, schedule.json\n",
      dir.c_str());
}

// one directory the run owns (several worlds given with --out share one)
struct Unit {
  std::unique_ptr<OutputDirectory> dir;
  std::vector<std::size_t> worlds;
  std::vector<std::string> varying = {"timings.json"};  // files that differ run to run
};

// where world i is written: its unit, and its directory relative to the unit's
struct Placement {
  std::size_t unit = 0;
  std::string relative = ".";
};

// the path of `file` relative to `dir` if it lies inside it (both resolved as far as they exist)
std::optional<std::string> inside(const std::string& file, const std::string& dir) {
  std::error_code ec;
  const fs::path f = fs::weakly_canonical(fs::absolute(file, ec), ec);
  const fs::path d = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  if (ec) return std::nullopt;
  const fs::path rel = f.lexically_relative(d);
  if (rel.empty() || rel == "." || *rel.begin() == "..") return std::nullopt;
  return rel.generic_string();
}

// --junit outside every output directory: checked before anything runs
void checkJunitWritable(const std::string& junit) {
  std::error_code ec;
  if (fs::is_directory(junit, ec))
    throw std::runtime_error(junit + ": cannot write the JUnit report: it is a directory");
  fs::path parent = fs::path(junit).parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec))
    throw std::runtime_error(junit + ": cannot write the JUnit report: " + parent.string() +
                             " is not a directory");
  if (access(parent.c_str(), W_OK) != 0)
    throw std::runtime_error(junit + ": cannot write the JUnit report: " + parent.string() + ": " +
                             std::strerror(errno));
}

// --trace-every N ("1" unless given), checked
int traceEverySteps(const RunOptions& o) {
  const int n = parseIntegers(o.traceEvery, 1, "--trace-every", "a number of steps N")[0];
  if (n < 1)
    argumentError("--trace-every", "expected a number of steps N >= 1, got " + o.traceEvery);
  return n;
}

int runWorlds(const RunOptions& o) {
  const FrameWindow window = frameWindow(o);
  const int traceEvery = traceEverySteps(o);
  // load every world first: a bad file stops the batch before anything runs
  std::vector<std::string> sources;
  std::vector<double> loadSeconds;  // per world
  const std::vector<WorldSpec> worlds = loadRunWorlds(o, sources, loadSeconds);
  checkDistinctNames(worlds, sources);
  for (const WorldSpec& w : worlds) {
    const double first = window.from;
    if (first > w.sim.maxTime)
      argumentError(window.single ? "--at" : "--from",
                    "no frame: " + std::string(window.single ? o.at : o.from) +
                        " s is after the end of world " + w.name + " (sim.max_time " +
                        shortestNumber(w.sim.maxTime) + " s)");
  }
  std::optional<std::pair<int, int>> size;
  if (!o.size.empty()) size = parseSize(o.size);
  std::vector<std::vector<HashedInput>> inputs;
  for (std::size_t i = 0; i < worlds.size(); ++i)
    inputs.push_back(
        hashInputs({sources[i], worlds[i].sourcePath, worlds[i].mapPath, worlds[i].heightmapPath}));
  PhaseSeconds all;
  all.load = secondsSince(processStart());

  // every output directory is checked, locked and staged before anything is simulated
  const auto setupBegan = Clock::now();
  std::vector<Unit> units;
  std::vector<std::string> targets;  // per unit
  std::vector<Placement> placement(worlds.size());
  const bool shared = worlds.size() > 1 && !o.out.empty();
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    if (shared && !units.empty()) {
      placement[i] = {0, safeFileName(worlds[i].name)};
      units[0].worlds.push_back(i);
      continue;
    }
    targets.push_back(o.out.empty() ? "renders/" + safeFileName(worlds[i].name) : o.out);
    units.push_back({nullptr, {i}});
    placement[i] = {units.size() - 1, shared ? safeFileName(worlds[i].name) : "."};
  }
  // --junit: inside an output directory it is staged with it, otherwise checked now
  std::optional<std::pair<std::size_t, std::string>> junitInside;  // unit, relative path
  if (!o.junit.empty()) {
    for (std::size_t u = 0; u < units.size() && !junitInside; ++u)
      if (const auto rel = inside(o.junit, targets[u])) junitInside = {u, *rel};
    if (junitInside)
      units[junitInside->first].varying.push_back(junitInside->second);
    else
      checkJunitWritable(o.junit);
  }
  for (std::size_t u = 0; u < units.size(); ++u)
    units[u].dir = std::make_unique<OutputDirectory>(targets[u]);
  const auto worldDir = [&](std::size_t i, bool staged) {
    const Unit& unit = units[placement[i].unit];
    const std::string base = staged ? unit.dir->staging() : unit.dir->target();
    return placement[i].relative == "." ? base : base + "/" + placement[i].relative;
  };
  all.write += secondsSince(setupBegan);

  std::vector<CheckedRun> checked;
  std::vector<PhaseSeconds> perWorld(worlds.size());
  bool allHold = true;
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    const WorldSpec& world = worlds[i];
    const std::string staged = worldDir(i, true);
    const std::string shown = worldDir(i, false);
    PhaseSeconds& t = perWorld[i];
    t.load = loadSeconds[i];
    const auto began = Clock::now();
    fs::create_directories(staged);
    std::vector<std::string> names;
    for (const RobotSpec& r : world.robots) names.push_back(r.name);
    // streamed: memory stays bounded
    TraceCsvWriter trace(staged + "/trace.csv", names, traceEvery);
    RunWorldOptions how;
    how.trace = &trace;
    FrameOptions frameOptions;
    if (!o.noFrames) {
      frameOptions.width = world.render.width;
      frameOptions.height = world.render.height;
      if (size) std::tie(frameOptions.width, frameOptions.height) = *size;
      const std::string view = o.view.empty() ? world.render.view : o.view;
      frameOptions.view = view == "top" ? SceneCamera::Kind::Top : SceneCamera::Kind::Perspective;
      frameOptions.fps = window.fps > 0.0 ? window.fps : world.render.fps;
      frameOptions.from = window.from;
      frameOptions.to = window.to;
      frameOptions.single = window.single;
      frameOptions.dir = staged + "/frames";
      how.openFrames = [&frameOptions](const Simulation& sim) {
        return openFrames(sim, frameOptions);  // loads the GL module on first use
      };
    }
    bool reported = false;
    how.progress = progressLine(reported);
    // every robot plans and the team coordinates at t = 0, then the world runs to its end
    gLastSimulation.reset();  // the previous world's, freed before this one is built
    WorldRun done = runWorld(world, how);
    if (reported) std::fprintf(stderr, "\n");
    const Simulation& sim = *done.sim;
    gLastSimulation = std::move(done.sim);  // kept until the process ends (main.cpp)
    const double planned = done.startThinking.plan + done.startThinking.coordinate;
    t.render += done.renderSeconds;
    trace.close();
    const RunSummary& summary = done.summary;
    const auto writeBegan = Clock::now();
    writeRunOutputs(sim, summary, staged, true);
    t.write += secondsSince(writeBegan) + trace.seconds();
    printSummary(summary, planned, shown);
    if (done.framed)
      std::printf("  frames: %d in %s/frames\n", summary.framesWritten, shown.c_str());
    const auto renderBegan = Clock::now();
    if (!o.noFrames) {
      // coordination.png: the round that planned the first halt; coordination_<k>.png the rest
      const std::vector<std::string> diagrams = writeCoordinationPngs(sim, staged);
      if (!diagrams.empty()) {
        std::printf("  coordination diagram: %s/%s", shown.c_str(), diagrams.front().c_str());
        if (diagrams.size() > 1)
          std::printf(" (and %zu more rounds: coordination_<round>.png)", diagrams.size() - 1);
        std::printf("\n");
      }
    }
    if (o.video && done.framed && writeVideo(staged, frameOptions.fps))
      std::printf("  video: %s/run.mp4\n", shown.c_str());
    t.render += secondsSince(renderBegan);
    t.plan = sim.thinkingSeconds().plan;
    t.coordinate = sim.thinkingSeconds().coordinate;
    const double worldSeconds = secondsSince(began);
    t.simulate = std::max(0.0, worldSeconds - t.plan - t.coordinate - t.render - t.write);
    PhaseSeconds afterLoad = t;  // all.load already spans every world's load
    afterLoad.load = 0.0;
    all += afterLoad;
    if (o.check) {
      CheckedRun run{world.name, sources[i], sim.summary(), {}, world.expect.present};
      run.wallSeconds = worldSeconds;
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

  // the JUnit report (inside an output directory: staged with it), timings, manifests, swap
  const auto writeBegan = Clock::now();
  std::string junitText;
  if (!o.junit.empty()) junitText = junitXml(checked);
  if (junitInside) {
    const std::string path = units[junitInside->first].dir->staging() + "/" + junitInside->second;
    fs::create_directories(fs::path(path).parent_path());
    writeFileAtomically(path, junitText);
  }
  std::vector<std::string> worldNames;
  for (const WorldSpec& w : worlds) worldNames.push_back(w.name);
  for (Unit& unit : units) {
    std::vector<ManifestWorld> listed;
    std::vector<std::string> unitNames;
    std::vector<PhaseSeconds> unitSeconds;
    for (std::size_t i : unit.worlds) {
      listed.push_back({worlds[i].name, sources[i], placement[i].relative, inputs[i]});
      unitNames.push_back(worlds[i].name);
      unitSeconds.push_back(perWorld[i]);
    }
    PhaseSeconds sofar = all;
    sofar.write += secondsSince(writeBegan);
    writeFileAtomically(unit.dir->staging() + "/timings.json",
                        timingsJson(secondsSince(processStart()), sofar, unitNames, unitSeconds));
    writeFileAtomically(unit.dir->staging() + "/manifest.json",
                        manifestJson(unit.dir->staging(), commandLine(), listed, unit.varying));
  }
  for (Unit& unit : units) unit.dir->commit();
  if (!o.junit.empty() && !junitInside) writeFileAtomically(o.junit, junitText);
  all.write += secondsSince(writeBegan);
  const double total = secondsSince(processStart());
  const std::string where = units.size() == 1 ? units.front().dir->target() + "/timings.json"
                                              : "timings.json in each output directory";
  std::printf(
      "wall time: %.3f s from start to outputs written (load %.3f, plan %.3f, coordinate %.3f, "
      "simulate %.3f, render %.3f, write %.3f s); %s\n",
      total, all.load, all.plan, all.coordinate, all.simulate, all.render, all.write,
      where.c_str());
  return allHold ? kExitOk : kExitCheckFailed;
}

}  // namespace

Command addRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run",
                                 "Simulate worlds (or a MovingAI instance) headless; write "
                                 "summary.json, trace.csv, paths.json, schedule.json and "
                                 "manifest.json");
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
                  "Output directory, replaced whole by this run (default renders/<world>; with "
                  "several worlds, DIR/<world>)");
  cmd->add_flag("--no-frames", o->noFrames, "Do not render frames (headless regression runs)");
  cmd->add_flag("--check", o->check,
                "Check each world's expect: block; exit 1 with a list of what failed");
  cmd->add_option("--junit", o->junit, "Write a JUnit XML report of the checks to FILE");
  cmd->add_option("--size", o->size, "Frame size WxH (default the world's render size, 800x800)");
  cmd->add_option("--view", o->view, "Camera: perspective (3/4, default) or top")
      ->check(CLI::IsMember({"perspective", "top"}));
  cmd->add_flag("--video", o->video, "Also write run.mp4 with ffmpeg (if installed)");
  cmd->add_option("--at", o->at, "Render one frame, at simulated time T (seconds)");
  cmd->add_option("--from", o->from, "Render frames only from simulated time T0 (seconds)");
  cmd->add_option("--to", o->to, "Render frames only up to simulated time T1 (seconds)");
  cmd->add_option("--fps", o->fps, "Frames per simulated second (default the world's render.fps)");
  cmd->add_option("--trace-every", o->traceEvery,
                  "Write every N-th step to trace.csv (and the last step; default 1: every step)")
      ->type_name("N");
  cmd->add_option("--param", o->params,
                  "Set a world key, NAME=VALUE (as fleet sweep's --param, one value; also for "
                  "a --map/--scen instance); repeatable");
  return {cmd, [o, instance] {
            for (const CLI::Option* option : instance) o->instance = o->instance || option->count();
            if (!o->junit.empty()) o->check = true;
            if (o->noFrames && o->video)
              argumentError("--video", "needs frames (drop --no-frames)");
            return runWorlds(*o);
          }};
}

}  // namespace fleet::app
