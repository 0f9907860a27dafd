// `fleet sweep`: run a grid of world-key values over worlds in parallel, resumable and
// shardable; `fleet sweep-merge`: combine shard outputs.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/arguments.hpp"
#include "app/commands.hpp"
#include "app/world_files.hpp"
#include "fleet/core/content_hash.hpp"
#include "fleet/render/image.hpp"
#include "fleet/render/text.hpp"
#include "fleet/sim/run_outputs.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/sweep/sweep_session.hpp"
#include "fleet/views/sweep_plot.hpp"

namespace fleet::app {
namespace {

struct SweepOptions {
  std::vector<std::string> worlds;
  std::vector<std::string> params;
  std::string out;
  unsigned jobs = 0;
  std::string metric = "makespan";
  std::string shard = "1/1";
  int samples = 0;
  std::uint64_t seed = 1;
  bool noPlots = false;
};

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out;
  std::string metric;
  bool noPlots = false;
};

// "[#####-----] 37/100 runs  12.3 runs/s  5 s left" on a terminal's stderr, at most 10 a second
class ProgressBar {
 public:
  explicit ProgressBar(std::size_t total)
      : total_(total), tty_(isatty(fileno(stderr)) != 0), began_(Clock::now()) {}
  void update(std::size_t done) {
    if (!tty_ || total_ == 0) return;
    const auto now = Clock::now();
    if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - began_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
    const double left = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * done / total_);
    std::fprintf(stderr, "\r[%s%s] %zu/%zu runs  %.1f runs/s  %.0f s left   ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kWidth - filled), '-').c_str(), done, total_,
                 rate, left);
    drawn_ = true;
  }
  ~ProgressBar() {
    if (drawn_) std::fprintf(stderr, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::size_t total_;
  bool tty_;
  Clock::time_point began_;
  Clock::time_point last_{};
  bool drawn_ = false;
};

// plots/<world>_<metric>.png for one parameter (line) or two (heat map); none for more
std::vector<std::string> writeSweepPlots(const std::string& dir,
                                         const std::vector<std::string>& paramNames,
                                         const std::vector<RunResult>& sorted,
                                         const SweepBest& best) {
  std::vector<std::string> written;
  if (paramNames.empty() || paramNames.size() > 2) return written;
  const bool heat = paramNames.size() == 2;
  std::unique_ptr<TextPainter> text;
  for (const auto& [world, winner] : best.perWorld) {
    SweepPlot plot;
    plot.title = world + ": " + best.metric + (heat ? "" : " by " + paramNames[0]);
    plot.xLabel = paramNames[0];
    plot.yLabel = heat ? paramNames[1] : best.metric;
    plot.valueLabel = best.metric;
    auto addValue = [](std::vector<std::string>& list, const std::string& v) {
      if (std::find(list.begin(), list.end(), v) == list.end()) list.push_back(v);
    };
    for (const RunResult& r : sorted) {
      if (r.run.world != world) continue;
      addValue(plot.xValues, r.run.values[0]);
      if (heat) addValue(plot.yValues, r.run.values[1]);
    }
    std::sort(plot.xValues.begin(), plot.xValues.end(), valueLess);
    std::sort(plot.yValues.begin(), plot.yValues.end(), valueLess);
    const std::size_t nx = plot.xValues.size(), ny = heat ? plot.yValues.size() : 1;
    plot.values.assign(nx * ny, std::numeric_limits<double>::quiet_NaN());
    plot.eligible.assign(nx * ny, false);
    auto indexOf = [](const std::vector<std::string>& list, const std::string& v) {
      return static_cast<std::size_t>(std::find(list.begin(), list.end(), v) - list.begin());
    };
    for (std::size_t k = 0; k < sorted.size(); ++k) {
      const RunResult& r = sorted[k];
      if (r.run.world != world) continue;
      const std::size_t cell = indexOf(plot.xValues, r.run.values[0]) +
                               (heat ? indexOf(plot.yValues, r.run.values[1]) * nx : 0);
      plot.values[cell] = metricValue(r, best.metric);
      plot.eligible[cell] = eligible(r);
      if (winner && *winner == k) plot.best = static_cast<int>(cell);
    }
    if (!text) text = std::make_unique<TextPainter>();
    const Image image =
        heat ? plotSweepHeatMap(plot, 900, 760, *text) : plotSweepLine(plot, 900, 600, *text);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    const std::string path = dir + "/" + fileSafe(world) + "_" + best.metric + ".png";
    writePng(image, path);
    written.push_back(path);
  }
  return written;
}

// The world keys the performance index J is computed from: the coordination move-cost weights
// scale J and a robot's priority weighs its give-way time, so J falls with them whatever the
// run does (a sweep of `coordination.idle` on J always picks idle = 0).
bool weighsPerformanceIndex(const std::string& param) {
  for (const char* key : {"coordination.obstacle", "coordination.distance", "coordination.idle",
                          "coordination.giveway"})
    if (param == key) return true;
  return param.rfind("robots.", 0) == 0 && param.size() > 9 &&
         param.compare(param.size() - 9, 9, ".priority") == 0;
}

// a warning on stderr when the metric is J and a swept key enters J
void warnAboutMetric(const std::string& metric, const std::vector<std::string>& paramNames) {
  if (metric != "performance_index") return;
  std::string swept;
  for (const std::string& p : paramNames)
    if (weighsPerformanceIndex(p)) swept += (swept.empty() ? "" : ", ") + p;
  if (swept.empty()) return;
  std::fprintf(stderr,
               "fleet: warning: --metric performance_index: J is computed with %s, which this "
               "sweep varies, so J prefers the lowest weight whatever the robots do; compare "
               "weights on makespan (the default), idle_time or path_length instead\n",
               swept.c_str());
}

// the world files must read the same contents after the runs as before (else rows would mix)
void checkInputsUnchanged(const SweepSetup& setup, const std::string& out) {
  for (const SweepWorld& w : setup.worlds) {
    for (const SweepInput& in : w.inputs)
      if (contentHash(in.path) != in.hash)
        argumentError(w.path, in.role + " \"" + in.path +
                                  "\" changed while the sweep ran; run the same command again "
                                  "to re-run this world's runs in " +
                                  out);
  }
}

// plots, best summary lines: what both sweep and sweep-merge end with
void report(const std::string& dir, const SweepSetup& setup, const SweepPlan& plan,
            const SweepOutcome& outcome, bool noPlots) {
  std::printf("  results: %s/results.csv (%zu rows), timings.csv, best.json\n", dir.c_str(),
              outcome.sorted.size());
  for (std::size_t i = 0; i < outcome.best.perWorld.size(); ++i) {
    const auto& [world, index] = outcome.best.perWorld[i];
    if (!index) {
      std::printf("  %s: no run with status ok and no robot-robot contact\n", world.c_str());
      continue;
    }
    const RunResult& r = outcome.sorted[*index];
    std::string params;
    for (std::size_t k = 0; k < plan.paramNames.size(); ++k)
      params += (k ? " " : "") + plan.paramNames[k] + "=" + r.run.values[k];
    std::printf("  best %s: %s (%s %s) -> %s/%s\n", world.c_str(), params.c_str(),
                setup.metric.c_str(), shortestNumber(metricValue(r, setup.metric)).c_str(),
                dir.c_str(), outcome.worldFiles[i].c_str());
  }
  if (noPlots) return;
  const std::vector<std::string> plots =
      writeSweepPlots(dir + "/plots", plan.paramNames, outcome.sorted, outcome.best);
  if (plots.empty() && plan.paramNames.size() > 2)
    std::printf("  plots: none (plots are drawn for one or two parameters)\n");
  for (const std::string& p : plots) std::printf("  plot: %s\n", p.c_str());
}

int runSweep(const SweepOptions& o) {
  SweepSetup setup;
  setup.samples = o.samples;
  setup.seed = o.seed;
  setup.metric = o.metric;
  setup.shard = parseShard(o.shard);
  for (const std::string& p : o.params) setup.params.push_back(parseSweepParam(p));
  const WorldLoadOptions options = worldLoadOptions();
  for (const std::string& path : o.worlds) setup.worlds.push_back(loadSweepWorld(path, options));
  const SweepPlan plan = planSweep(setup);
  checkSweep(setup, plan, options);  // a bad NAME or value stops here, before any run
  warnAboutMetric(setup.metric, plan.paramNames);

  std::size_t dropped = 0;
  std::vector<std::string> notes;
  std::vector<RunResult> rows = resumeSweep(o.out, setup, plan, &dropped, &notes);
  std::vector<SweepRun> pending;
  {
    std::set<std::string> done;
    for (const RunResult& r : rows) done.insert(runKey(r.run, plan.paramNames));
    for (const SweepRun& run : plan.runs)
      if (!done.count(runKey(run, plan.paramNames))) pending.push_back(run);
  }
  const unsigned jobs = o.jobs > 0 ? o.jobs : defaultWorkerThreads();
  std::printf("sweep: %zu runs", plan.runs.size());
  if (setup.shard.count > 1)
    std::printf(" (shard %d/%d of %zu)", setup.shard.index, setup.shard.count, plan.gridSize);
  std::printf(", %zu already done, %zu to run on %u job%s\n", rows.size(), pending.size(), jobs,
              jobs == 1 ? "" : "s");
  for (const std::string& note : notes) std::printf("  %s\n", note.c_str());
  if (dropped > 0)
    std::printf("  dropped %zu incomplete or foreign line%s of results.csv\n", dropped,
                dropped == 1 ? "" : "s");
  std::fflush(stdout);

  std::map<std::string, const SweepWorld*> worldByName;
  for (const SweepWorld& w : setup.worlds) worldByName[w.name] = &w;
  const auto began = std::chrono::steady_clock::now();
  {
    ResultsAppender appender(o.out);
    ProgressBar bar(pending.size());
    std::mutex mutex;
    std::size_t done = 0;
    std::vector<RunResult> fresh(pending.size());
    runInParallel(pending.size(), jobs, [&](std::size_t i) {
      RunResult r = runSweepConfiguration(*worldByName.at(pending[i].world), plan.paramNames,
                                          pending[i].values, options);
      appender.append(r);
      const std::lock_guard<std::mutex> lock(mutex);
      bar.update(++done);
      fresh[i] = std::move(r);
    });
    for (RunResult& r : fresh) rows.push_back(std::move(r));
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  if (!pending.empty())
    std::printf("  %zu runs in %.2f s wall (%.1f runs/s)\n", pending.size(), wall,
                static_cast<double>(pending.size()) / std::max(wall, 1e-9));
  checkInputsUnchanged(setup, o.out);
  const SweepOutcome outcome = finishSweep(o.out, setup, plan.paramNames, std::move(rows));
  report(o.out, setup, plan, outcome, o.noPlots);
  return kExitOk;
}

int mergeSweeps(const MergeOptions& o) {
  std::optional<SweepSetup> setup;
  std::vector<RunResult> rows;
  std::set<std::string> shards;
  for (const std::string& dir : o.dirs) {
    SweepSetup s = readManifest(dir + "/sweep.json");
    if (setup && !sameSweep(*setup, s))
      argumentError(dir, "is a shard of another sweep than " + o.dirs.front() +
                             " (worlds, parameters, samples or seed differ)");
    if (!setup) setup = s;
    shards.insert(std::to_string(s.shard.index) + "/" + std::to_string(s.shard.count));
    std::vector<std::string> names;
    for (const SweepParam& p : s.params) names.push_back(p.name);
    // a corrupt row is an error at its line and column, not a row silently lost
    const ResultsFile file = readResults(dir + "/results.csv", resultsHeader(names), true);
    if (!file.exists) argumentError(dir, "has no results.csv");
    const auto walls = readTimings(dir + "/timings.csv", names);
    for (RunResult r : file.rows) {
      if (const auto it = walls.find(runKey(r.run, names)); it != walls.end())
        r.wallSeconds = it->second;
      rows.push_back(std::move(r));
    }
  }
  if (!o.metric.empty()) setup->metric = o.metric;
  setup->shard = Shard{};
  const SweepPlan plan = planSweep(*setup);
  warnAboutMetric(setup->metric, plan.paramNames);
  // keep each run once; the same run in two shards must have the same row
  std::map<std::string, RunResult> byKey;
  for (RunResult& r : rows) {
    const std::string key = runKey(r.run, plan.paramNames);
    const auto [it, fresh] = byKey.emplace(key, r);
    if (!fresh && resultsLine(it->second) != resultsLine(r))
      argumentError(key, "appears in two shards with different results");
  }
  std::set<std::string> wanted;
  for (const SweepRun& run : plan.runs) wanted.insert(runKey(run, plan.paramNames));
  std::vector<RunResult> merged;
  for (auto& [key, r] : byKey)
    if (wanted.count(key)) merged.push_back(std::move(r));
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw std::runtime_error(o.out + ": cannot create the directory: " + ec.message());
  std::printf("sweep-merge: %zu director%s, %zu of %zu runs", o.dirs.size(),
              o.dirs.size() == 1 ? "y" : "ies", merged.size(), plan.gridSize);
  if (merged.size() < plan.gridSize) std::printf(" (%zu missing)", plan.gridSize - merged.size());
  std::printf("\n");
  const SweepOutcome outcome = finishSweep(o.out, *setup, plan.paramNames, std::move(merged));
  writeFileAtomically(o.out + "/sweep.json", manifestJson(*setup, plan));
  report(o.out, *setup, plan, outcome, o.noPlots);
  return kExitOk;
}

}  // namespace

Command addSweepCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep", "Run every combination of world-key values over worlds (parameter tuning)");
  auto o = std::make_shared<SweepOptions>();
  cmd->add_option("worlds", o->worlds, "World files (.yaml)")->required();
  cmd->add_option("--param", o->params,
                  "NAME=SPEC: a dotted world key (weights.turn, robots.Jay.priority) and its "
                  "values: a list 0,0.5,1, a range START:END:STEP, or random(LO,HI)")
      ->required();
  cmd->add_option("--out", o->out, "Output directory (results.csv, best.json, plots/)")->required();
  cmd->add_option("--jobs", o->jobs, "Runs in parallel (default: the number of cores)")
      ->check(CLI::Range(1u, 1024u));
  cmd->add_option("--metric", o->metric,
                  "What best.json minimises: makespan (default), path_length, idle_time, "
                  "performance_index, replans, dstar_expansions (performance_index is computed "
                  "with the coordination weights: a warning when they are swept)");
  cmd->add_option("--shard", o->shard, "K/N: run only the K-th of N disjoint slices");
  cmd->add_option("--samples", o->samples, "Draws of the random(LO,HI) parameters")
      ->check(CLI::Range(1, 10000000));
  cmd->add_option("--seed", o->seed, "Seed of the random(LO,HI) draws (default 1)");
  cmd->add_flag("--no-plots", o->noPlots, "Do not draw plots/*.png");
  return {cmd, [o] { return runSweep(*o); }};
}

Command addSweepMergeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep-merge", "Combine the output directories of sweep shards; redo best.json and plots");
  auto o = std::make_shared<MergeOptions>();
  cmd->add_option("dirs", o->dirs, "Shard output directories (each with sweep.json)")->required();
  cmd->add_option("--out", o->out, "Directory for the merged results")->required();
  cmd->add_option("--metric", o->metric, "Metric for best.json (default: the shards')");
  cmd->add_flag("--no-plots", o->noPlots, "Do not draw plots/*.png");
  return {cmd, [o] { return mergeSweeps(*o); }};
}

}  // namespace fleet::app
