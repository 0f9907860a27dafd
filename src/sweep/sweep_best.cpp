#include "fleet/sweep/sweep_best.hpp"

#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "fleet/core/output_schema.hpp"
#include "fleet/sweep/sweep_params.hpp"

namespace fleet {
namespace {

using Json = nlohmann::ordered_json;

Json valueJson(const std::string& text) {
  double v = 0;
  if (parseFullNumber(text, v)) return v;
  return text;
}

Json paramsJson(const std::vector<std::string>& values, const std::vector<std::string>& names) {
  Json params = Json::object();
  for (std::size_t i = 0; i < values.size() && i < names.size(); ++i)
    params[names[i]] = valueJson(values[i]);
  return params;
}

Json metricsJson(const RunResult& r) {
  return {{"status", r.status},
          {"makespan", r.makespan},
          {"path_length", r.pathLength},
          {"idle_time", r.idleTime},
          {"performance_index", r.performanceIndex},
          {"replans", r.replans},
          {"robot_robot_contacts", r.robotRobotContacts},
          {"robot_obstacle_contacts", r.robotObstacleContacts},
          {"dstar_expansions", r.expansions}};
}

}  // namespace

SweepBest selectBest(const std::vector<RunResult>& sorted, const std::string& metric) {
  SweepBest best;
  best.metric = metric;
  std::set<std::string> worlds;
  for (const RunResult& r : sorted) worlds.insert(r.run.world);
  for (const std::string& w : worlds) {
    std::optional<std::size_t> win;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
      const RunResult& r = sorted[i];
      if (r.run.world != w || !eligible(r)) continue;
      if (!win || metricValue(r, metric) < metricValue(sorted[*win], metric)) win = i;
    }
    best.perWorld.emplace_back(w, win);
  }
  // overall: configurations in first-seen row order, eligible in every world
  std::vector<std::vector<std::string>> order;
  std::map<std::vector<std::string>, std::pair<int, double>> score;  // eligible worlds, sum
  std::map<std::vector<std::string>, bool> spoiled;
  for (const RunResult& r : sorted) {
    if (!score.count(r.run.values)) order.push_back(r.run.values);
    auto& s = score[r.run.values];
    if (eligible(r)) {
      ++s.first;
      s.second += metricValue(r, metric);
    } else {
      spoiled[r.run.values] = true;
    }
  }
  for (const auto& values : order) {
    const auto& [count, sum] = score[values];
    if (spoiled[values] || count != static_cast<int>(worlds.size())) continue;
    const double mean = sum / count;
    if (!best.overall || mean < best.overallMean) {
      best.overall = values;
      best.overallMean = mean;
    }
  }
  return best;
}

std::string bestJson(const SweepBest& best, const std::vector<RunResult>& sorted,
                     const std::vector<std::string>& paramNames,
                     const std::vector<std::string>& worldFiles) {
  Json out;
  out["schema_version"] = kOutputSchemaVersion;
  out["metric"] = best.metric;
  out["rule"] = "lowest " + best.metric + " among runs with status ok and no robot-robot contact";
  std::size_t ok = 0;
  for (const RunResult& r : sorted) ok += eligible(r) ? 1 : 0;
  out["runs"] = sorted.size();
  out["eligible_runs"] = ok;
  Json worlds = Json::array();
  for (std::size_t i = 0; i < best.perWorld.size(); ++i) {
    const auto& [name, index] = best.perWorld[i];
    std::size_t runs = 0;
    for (const RunResult& r : sorted) runs += r.run.world == name ? 1 : 0;
    Json w = {{"world", name}, {"runs", runs}};
    if (index) {
      w["params"] = paramsJson(sorted[*index].run.values, paramNames);
      w[best.metric] = metricValue(sorted[*index], best.metric);
      w["metrics"] = metricsJson(sorted[*index]);
      w["world_file"] = i < worldFiles.size() ? worldFiles[i] : "";
    } else {
      w["params"] = nullptr;
      w["reason"] = "no run with status ok and no robot-robot contact";
    }
    worlds.push_back(std::move(w));
  }
  out["worlds"] = std::move(worlds);
  if (best.overall) {
    out["overall"] = {{"params", paramsJson(*best.overall, paramNames)},
                      {"mean_" + best.metric, best.overallMean},
                      {"worlds", best.perWorld.size()}};
  } else {
    out["overall"] = nullptr;
  }
  return out.dump(2) + "\n";
}

}  // namespace fleet
