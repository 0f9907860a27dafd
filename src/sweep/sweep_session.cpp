#include "fleet/sweep/sweep_session.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "fleet/core/atomic_file.hpp"
#include "fleet/core/content_hash.hpp"
#include "fleet/core/diagnostic.hpp"
#include "fleet/core/output_schema.hpp"
#include "fleet/world/world_overrides.hpp"

namespace fleet {
namespace {

using Json = nlohmann::ordered_json;

[[noreturn]] void optionError(const std::string& option, const std::string& message) {
  throw InputError(Diagnostic{{"fleet", 0, 0}, option, message});
}

std::string worldFileName(const std::string& world) {
  return "best_" + fileSafe(world) + ".yaml";
}

}  // namespace

std::string fileSafe(const std::string& name) {
  std::string out;
  for (const char c : name)
    out +=
        (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  if (out.empty()) return "_";
  // a long name keeps its start and gets a hash of the whole name: best_<world>.yaml and
  // plots/<world>_<metric>.png stay far below the 255-byte file name limit
  constexpr std::size_t kMaxFileSafe = 96;
  if (out.size() > kMaxFileSafe)
    out = out.substr(0, kMaxFileSafe - 17) + "-" + sha256Hex(name).substr(0, 16);
  return out;
}

SweepPlan planSweep(const SweepSetup& setup) {
  SweepPlan plan;
  std::set<std::string> names;
  for (const SweepParam& p : setup.params) {
    if (!names.insert(p.name).second) optionError("--param " + p.name, "is given twice");
    plan.paramNames.push_back(p.name);
  }
  const auto& metrics = sweepMetrics();
  if (std::find(metrics.begin(), metrics.end(), setup.metric) == metrics.end()) {
    std::string list;
    for (const std::string& m : metrics) list += (list.empty() ? "" : ", ") + m;
    optionError("--metric", "unknown metric \"" + setup.metric + "\"; one of " + list);
  }
  std::map<std::string, std::string> worldPaths;
  for (const SweepWorld& w : setup.worlds) {
    const auto [it, fresh] = worldPaths.emplace(w.name, w.path);
    if (!fresh)
      optionError(w.path, "has the same world name \"" + printableText(w.name) + "\" as " +
                              it->second + " (runs are keyed by world name)");
  }
  // world names become file names (best_<world>.yaml, plots/<world>_<metric>.png): two names
  // that the sanitising or a case-insensitive file system makes one would overwrite each other
  std::map<std::string, const SweepWorld*> fileNames;
  for (const SweepWorld& w : setup.worlds) {
    std::string folded = fileSafe(w.name);
    for (char& c : folded) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const auto [it, fresh] = fileNames.emplace(folded, &w);
    if (!fresh && it->second->name != w.name)
      optionError(w.path, "world name \"" + printableText(w.name) + "\" and world name \"" +
                              printableText(it->second->name) + "\" of " + it->second->path +
                              " give the same output file names (" + worldFileName(w.name) +
                              "; names keep letters, digits, '-', '_' and '.', other characters "
                              "become '_', and file systems may ignore case); rename one");
  }
  if (setup.params.empty()) optionError("--param", "give at least one NAME=SPEC");
  const auto configs = expandConfigurations(setup.params, setup.samples, setup.seed);
  std::vector<SweepRun> all;
  for (const SweepWorld& w : setup.worlds)
    for (const auto& values : configs) all.push_back({w.name, values});
  std::stable_sort(all.begin(), all.end(), runLess);
  // random draws may repeat a configuration: keep each run once
  all.erase(std::unique(all.begin(), all.end(),
                        [](const SweepRun& a, const SweepRun& b) {
                          return a.world == b.world && a.values == b.values;
                        }),
            all.end());
  plan.gridSize = all.size();
  plan.runs = shardRuns(all, setup.shard);
  return plan;
}

void checkSweep(const SweepSetup& setup, const SweepPlan& plan, const WorldLoadOptions& options) {
  // each value on its own first, so the message names the parameter that is wrong
  for (const SweepWorld& w : setup.worlds) {
    for (std::size_t i = 0; i < plan.paramNames.size(); ++i) {
      std::set<std::string> seen;
      for (const SweepRun& run : plan.runs) {
        if (run.world != w.name || !seen.insert(run.values[i]).second) continue;
        parseWorldWithOverrides(w.text, w.path, {{plan.paramNames[i], run.values[i]}}, options);
      }
    }
  }
  // then every combination (limits that join several keys, e.g. sim.dt <= sim.max_time)
  for (const SweepWorld& w : setup.worlds)
    for (const SweepRun& run : plan.runs)
      if (run.world == w.name)
        parseWorldWithOverrides(w.text, w.path, sweepOverrides(plan.paramNames, run.values),
                                options);
}

std::vector<RunResult> resumeSweep(const std::string& dir, const SweepSetup& setup,
                                   const SweepPlan& plan, std::size_t* droppedLines,
                                   std::vector<std::string>* notes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the directory: " + ec.message());
  const std::string manifestPath = dir + "/sweep.json";
  std::set<std::string> changedWorlds;
  if (fs::exists(manifestPath)) {
    const SweepSetup before = readManifest(manifestPath);
    bool same =
        before.worlds.size() == setup.worlds.size() && before.params.size() == setup.params.size();
    for (std::size_t i = 0; same && i < setup.worlds.size(); ++i)
      same = before.worlds[i].name == setup.worlds[i].name &&
             before.worlds[i].text == setup.worlds[i].text;
    for (std::size_t i = 0; same && i < setup.params.size(); ++i)
      same = before.params[i].name == setup.params[i].name;
    if (!same)
      optionError("--out " + dir,
                  "holds a sweep of other worlds or parameters (see its sweep.json); use another "
                  "--out or remove the directory");
    // the run key includes the contents of every file a world reads: a world whose map,
    // heightmap or scenario changed since has none of its runs done
    for (std::size_t i = 0; i < setup.worlds.size(); ++i)
      if (!sameInputs(before.worlds[i].inputs, setup.worlds[i].inputs))
        changedWorlds.insert(setup.worlds[i].name);
  }
  const std::string resultsPath = dir + "/results.csv";
  const ResultsFile file = readResults(resultsPath, resultsHeader(plan.paramNames));
  const std::map<std::string, double> walls = readTimings(dir + "/timings.csv", plan.paramNames);
  std::set<std::string> wanted;
  for (const SweepRun& run : plan.runs) wanted.insert(runKey(run, plan.paramNames));
  std::vector<RunResult> kept;
  std::set<std::string> seen;
  std::size_t dropped = file.tornLines;
  std::map<std::string, std::size_t> stale;
  for (RunResult r : file.rows) {
    const std::string key = runKey(r.run, plan.paramNames);
    if (changedWorlds.count(r.run.world)) {
      ++stale[r.run.world];
      continue;
    }
    if (!wanted.count(key) || !seen.insert(key).second) {
      ++dropped;
      continue;
    }
    if (const auto it = walls.find(key); it != walls.end()) r.wallSeconds = it->second;
    kept.push_back(std::move(r));
  }
  if (droppedLines) *droppedLines = dropped;
  if (notes) {
    for (const SweepWorld& w : setup.worlds) {
      if (!changedWorlds.count(w.name)) continue;
      std::string files;
      for (const SweepInput& in : w.inputs) files += (files.empty() ? "" : ", ") + in.path;
      const std::size_t n = stale.count(w.name) ? stale.at(w.name) : 0;
      notes->push_back(w.path + ": " + (files.empty() ? "its input files" : files) +
                       " changed since the runs in " + dir + "; its " + std::to_string(n) +
                       " earlier run" + (n == 1 ? "" : "s") + " are run again");
    }
  }
  std::string results = resultsHeader(plan.paramNames) + "\n";
  std::string timings = timingsHeader(plan.paramNames) + "\n";
  for (const RunResult& r : kept) {
    results += resultsLine(r);
    timings += timingsLine(r);
  }
  writeFileAtomically(resultsPath, results);
  writeFileAtomically(dir + "/timings.csv", timings);
  writeFileAtomically(manifestPath, manifestJson(setup, plan));
  return kept;
}

ResultsAppender::ResultsAppender(const std::string& dir) : dir_(dir) {
  results_ = std::fopen((dir + "/results.csv").c_str(), "ab");
  timings_ = std::fopen((dir + "/timings.csv").c_str(), "ab");
  if (results_ == nullptr || timings_ == nullptr) {
    const std::string why = std::strerror(errno);
    if (results_) std::fclose(results_);
    if (timings_) std::fclose(timings_);
    throw std::runtime_error(dir + "/results.csv: cannot append: " + why);
  }
}

ResultsAppender::~ResultsAppender() {
  std::fclose(results_);
  std::fclose(timings_);
}

void ResultsAppender::append(const RunResult& r) {
  const std::string line = resultsLine(r);
  const std::string timing = timingsLine(r);
  const std::lock_guard<std::mutex> lock(mutex_);
  // one write per line, flushed at once: a kill leaves whole lines and at most one torn one
  if (std::fwrite(line.data(), 1, line.size(), results_) != line.size() ||
      std::fflush(results_) != 0)
    throw std::runtime_error(dir_ + "/results.csv: cannot append: " + std::strerror(errno));
  std::fwrite(timing.data(), 1, timing.size(), timings_);
  std::fflush(timings_);
}

SweepOutcome finishSweep(const std::string& dir, const SweepSetup& setup,
                         const std::vector<std::string>& paramNames, std::vector<RunResult> rows) {
  SweepOutcome out;
  std::stable_sort(rows.begin(), rows.end(),
                   [](const RunResult& a, const RunResult& b) { return runLess(a.run, b.run); });
  std::string results = resultsHeader(paramNames) + "\n";
  std::string timings = timingsHeader(paramNames) + "\n";
  for (const RunResult& r : rows) {
    results += resultsLine(r);
    timings += timingsLine(r);
  }
  writeFileAtomically(dir + "/results.csv", results);
  writeFileAtomically(dir + "/timings.csv", timings);
  out.best = selectBest(rows, setup.metric);
  for (const auto& [world, index] : out.best.perWorld) {
    std::string file;
    if (index) {
      for (const SweepWorld& w : setup.worlds) {
        if (w.name != world) continue;
        file = worldFileName(world);
        writeFileAtomically(
            dir + "/" + file,
            applyWorldOverrides(w.text, w.path, sweepOverrides(paramNames, rows[*index].run.values),
                                dir));
      }
    }
    out.worldFiles.push_back(file);
  }
  writeFileAtomically(dir + "/best.json", bestJson(out.best, rows, paramNames, out.worldFiles));
  out.sorted = std::move(rows);
  return out;
}

std::string manifestJson(const SweepSetup& setup, const SweepPlan& plan) {
  Json worlds = Json::array();
  for (const SweepWorld& w : setup.worlds) {
    Json inputs = Json::array();
    for (const SweepInput& in : w.inputs)
      inputs.push_back({{"role", in.role}, {"path", in.path}, {"hash", in.hash}});
    worlds.push_back({{"name", w.name}, {"path", w.path}, {"yaml", w.text}, {"inputs", inputs}});
  }
  Json params = Json::array();
  for (const SweepParam& p : setup.params) params.push_back({{"name", p.name}, {"spec", p.spec}});
  Json m = {{"schema_version", kOutputSchemaVersion},
            {"fleet_sweep", 1},
            {"worlds", worlds},
            {"params", params},
            {"samples", setup.samples},
            {"seed", setup.seed},
            {"metric", setup.metric},
            {"shard", std::to_string(setup.shard.index) + "/" + std::to_string(setup.shard.count)},
            {"grid_runs", plan.gridSize},
            {"shard_runs", plan.runs.size()}};
  return m.dump(2) + "\n";
}

SweepSetup readManifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(Diagnostic{{path, 0, 0}, "", "cannot open file"});
  SweepSetup s;
  try {
    const Json m = Json::parse(in);
    for (const Json& w : m.at("worlds")) {
      SweepWorld world{w.at("path").get<std::string>(),
                       w.at("name").get<std::string>(),
                       w.at("yaml").get<std::string>(),
                       {}};
      // sweeps written before input hashes have none: a world with inputs then differs
      if (w.contains("inputs"))
        for (const Json& input : w.at("inputs"))
          world.inputs.push_back({input.at("role").get<std::string>(),
                                  input.at("path").get<std::string>(),
                                  input.at("hash").get<std::string>()});
      s.worlds.push_back(std::move(world));
    }
    for (const Json& p : m.at("params")) {
      s.params.push_back(
          parseSweepParam(p.at("name").get<std::string>() + "=" + p.at("spec").get<std::string>()));
    }
    s.samples = m.at("samples").get<int>();
    s.seed = m.at("seed").get<std::uint64_t>();
    s.metric = m.at("metric").get<std::string>();
    s.shard = parseShard(m.at("shard").get<std::string>());
  } catch (const Json::exception& e) {
    throw InputError(
        Diagnostic{{path, 0, 0}, "", "not a sweep manifest: " + printableText(e.what(), 200)});
  }
  return s;
}

bool sameSweep(const SweepSetup& a, const SweepSetup& b) {
  if (a.worlds.size() != b.worlds.size() || a.params.size() != b.params.size() ||
      a.samples != b.samples || a.seed != b.seed)
    return false;
  for (std::size_t i = 0; i < a.worlds.size(); ++i)
    if (a.worlds[i].name != b.worlds[i].name || a.worlds[i].text != b.worlds[i].text ||
        !sameInputs(a.worlds[i].inputs, b.worlds[i].inputs))
      return false;
  for (std::size_t i = 0; i < a.params.size(); ++i)
    if (a.params[i].name != b.params[i].name || a.params[i].spec != b.params[i].spec) return false;
  return true;
}

}  // namespace fleet
