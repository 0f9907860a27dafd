#include "fleet/sweep/sweep_results.hpp"

#include <charconv>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fleet/core/diagnostic.hpp"
#include "fleet/sweep/sweep_params.hpp"

namespace fleet {
namespace {

constexpr int kMetricColumns = 9;  // status .. dstar_expansions

bool toDouble(const std::string& s, double& v) {
  return parseFullNumber(s, v);
}

template <class Int>
bool toInt(const std::string& s, Int& v) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc{} && ptr == s.data() + s.size() && !s.empty();
}

std::string runColumns(const SweepRun& run) {
  std::string line = csvField(run.world);
  for (const std::string& v : run.values) line += "," + csvField(v);
  return line;
}

std::string headerStart(const std::vector<std::string>& paramNames) {
  std::string h = "world";
  for (const std::string& n : paramNames) h += "," + csvField(n);
  return h;
}

}  // namespace

std::string runKey(const SweepRun& run, const std::vector<std::string>& paramNames) {
  std::string key = run.world;
  for (std::size_t i = 0; i < run.values.size(); ++i)
    key += "|" + (i < paramNames.size() ? paramNames[i] : "") + "=" + run.values[i];
  return key;
}

bool runLess(const SweepRun& a, const SweepRun& b) {
  if (a.world != b.world) return a.world < b.world;
  for (std::size_t i = 0; i < a.values.size() && i < b.values.size(); ++i) {
    if (a.values[i] == b.values[i]) continue;
    return valueLess(a.values[i], b.values[i]);
  }
  return a.values.size() < b.values.size();
}

Shard parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  Shard s;
  const auto bad = [&] {
    throw InputError(Diagnostic{{"fleet", 0, 0},
                                "--shard",
                                "expected K/N with 1 <= K <= N, e.g. 2/4, got \"" + text + "\""});
  };
  if (slash == std::string::npos) bad();
  if (!toInt(text.substr(0, slash), s.index) || !toInt(text.substr(slash + 1), s.count)) bad();
  if (s.count < 1 || s.index < 1 || s.index > s.count) bad();
  return s;
}

std::vector<SweepRun> shardRuns(const std::vector<SweepRun>& sorted, const Shard& shard) {
  std::vector<SweepRun> out;
  for (std::size_t i = static_cast<std::size_t>(shard.index - 1); i < sorted.size();
       i += static_cast<std::size_t>(shard.count))
    out.push_back(sorted[i]);
  return out;
}

const std::vector<std::string>& sweepMetrics() {
  static const std::vector<std::string> names{
      "makespan", "path_length", "idle_time", "performance_index", "replans", "dstar_expansions"};
  return names;
}

double metricValue(const RunResult& r, const std::string& name) {
  if (name == "makespan") return r.makespan;
  if (name == "path_length") return r.pathLength;
  if (name == "idle_time") return r.idleTime;
  if (name == "performance_index") return r.performanceIndex;
  if (name == "replans") return r.replans;
  return static_cast<double>(r.expansions);
}

bool eligible(const RunResult& r) {
  return r.status == "ok" && r.robotRobotContacts == 0;
}

std::string resultsHeader(const std::vector<std::string>& paramNames) {
  return headerStart(paramNames) +
         ",status,makespan,path_length,idle_time,performance_index,replans,"
         "robot_robot_contacts,robot_obstacle_contacts,dstar_expansions";
}

std::string resultsLine(const RunResult& r) {
  return runColumns(r.run) + "," + csvField(r.status) + "," + shortestNumber(r.makespan) + "," +
         shortestNumber(r.pathLength) + "," + shortestNumber(r.idleTime) + "," +
         shortestNumber(r.performanceIndex) + "," + std::to_string(r.replans) + "," +
         std::to_string(r.robotRobotContacts) + "," + std::to_string(r.robotObstacleContacts) +
         "," + std::to_string(r.expansions) + "\n";
}

std::string timingsHeader(const std::vector<std::string>& paramNames) {
  return headerStart(paramNames) + ",wall_seconds";
}

std::string timingsLine(const RunResult& r) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6f", r.wallSeconds);
  return runColumns(r.run) + "," + buffer + "\n";
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::optional<std::vector<std::string>> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  if (quoted) return std::nullopt;
  return fields;
}

ResultsFile readResults(const std::string& path, const std::string& header) {
  ResultsFile file;
  std::ifstream in(path, std::ios::binary);
  if (!in) return file;
  file.exists = true;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.empty()) return file;
  std::istringstream lines(text);
  std::string first;
  std::getline(lines, first);
  if (first != header)
    throw InputError(Diagnostic{{path, 1, 0},
                                "",
                                "written by a different sweep (header \"" + first +
                                    "\", expected \"" + header +
                                    "\"); use another --out or remove the directory"});
  const std::size_t paramCount =
      static_cast<std::size_t>(splitCsvLine(header)->size()) - 1 - kMetricColumns;
  const bool lastComplete = text.back() == '\n';
  std::vector<std::string> all;
  for (std::string line; std::getline(lines, line);) all.push_back(line);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto f = splitCsvLine(all[i]);
    RunResult r;
    bool ok = f && f->size() == 1 + paramCount + kMetricColumns &&
              !(i + 1 == all.size() && !lastComplete);
    if (ok) {
      r.run.world = (*f)[0];
      r.run.values.assign(f->begin() + 1, f->begin() + 1 + static_cast<long>(paramCount));
      const std::vector<std::string> m(f->begin() + 1 + static_cast<long>(paramCount), f->end());
      r.status = m[0];
      ok = !r.status.empty() && toDouble(m[1], r.makespan) && toDouble(m[2], r.pathLength) &&
           toDouble(m[3], r.idleTime) && toDouble(m[4], r.performanceIndex) &&
           toInt(m[5], r.replans) && toInt(m[6], r.robotRobotContacts) &&
           toInt(m[7], r.robotObstacleContacts) && toInt(m[8], r.expansions);
    }
    if (ok)
      file.rows.push_back(std::move(r));
    else
      ++file.tornLines;
  }
  return file;
}

std::map<std::string, double> readTimings(const std::string& path,
                                          const std::vector<std::string>& paramNames) {
  std::map<std::string, double> out;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line) || line != timingsHeader(paramNames)) return out;
  while (std::getline(in, line)) {
    const auto f = splitCsvLine(line);
    if (!f || f->size() != paramNames.size() + 2) continue;
    SweepRun run{(*f)[0], std::vector<std::string>(f->begin() + 1, f->end() - 1)};
    double wall = 0;
    if (toDouble(f->back(), wall)) out[runKey(run, paramNames)] = wall;
  }
  return out;
}

}  // namespace fleet
