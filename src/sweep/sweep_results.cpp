#include "fleet/sweep/sweep_results.hpp"

#include <charconv>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>

#include "fleet/core/csv.hpp"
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

namespace {

// the length of the valid UTF-8 sequence at text[i], or 0 if the bytes there are not one
std::size_t utf8Length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  std::uint32_t cp = 0;
  if ((c & 0xE0) == 0xC0) {
    n = 2;
    cp = c & 0x1F;
  } else if ((c & 0xF0) == 0xE0) {
    n = 3;
    cp = c & 0x0F;
  } else if ((c & 0xF8) == 0xF0) {
    n = 4;
    cp = c & 0x07;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  static constexpr std::uint32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < kMin[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

bool isControl(unsigned char c) {
  return c < 0x20 || c == 0x7F;
}

// the 0-based byte offset of the first control byte or invalid UTF-8 in `text`, if any
std::optional<std::size_t> firstUnprintable(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8Length(text, i);
    if (n == 0 || (n == 1 && isControl(static_cast<unsigned char>(text[i])))) return i;
    i += n;
  }
  return std::nullopt;
}

[[noreturn]] void rowError(const std::string& path, std::size_t line, std::size_t column,
                           const std::string& message) {
  throw InputError(
      Diagnostic{{path, static_cast<int>(line), static_cast<int>(column)}, "", message});
}

// one results.csv row: fills `r` or says what is wrong and at which 0-based byte of `line`
bool parseRow(const std::string& line, std::size_t paramCount, RunResult& r, std::string& why,
              std::size_t& at) {
  if (const std::optional<std::size_t> bad = firstUnprintable(line)) {
    at = *bad;
    why = "unprintable byte in \"" + printableText(line, 60) + "\"";
    return false;
  }
  const auto f = splitCsvLine(line);
  at = 0;
  if (!f) {
    why = "unterminated quoted field";
    return false;
  }
  const std::size_t want = 1 + paramCount + kMetricColumns;
  if (f->size() != want) {
    why = "has " + std::to_string(f->size()) + " fields, expected " + std::to_string(want);
    return false;
  }
  // byte offsets where each field starts (quotes are never part of a number field)
  std::vector<std::size_t> starts{0};
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"') quoted = !quoted;
    if (line[i] == ',' && !quoted) starts.push_back(i + 1);
  }
  r.run.world = (*f)[0];
  r.run.values.assign(f->begin() + 1, f->begin() + 1 + static_cast<long>(paramCount));
  const std::vector<std::string> m(f->begin() + 1 + static_cast<long>(paramCount), f->end());
  static const char* const kNames[] = {"status",
                                       "makespan",
                                       "path_length",
                                       "idle_time",
                                       "performance_index",
                                       "replans",
                                       "robot_robot_contacts",
                                       "robot_obstacle_contacts",
                                       "dstar_expansions"};
  r.status = m[0];
  const bool good[] = {!r.status.empty(),
                       toDouble(m[1], r.makespan),
                       toDouble(m[2], r.pathLength),
                       toDouble(m[3], r.idleTime),
                       toDouble(m[4], r.performanceIndex),
                       toInt(m[5], r.replans),
                       toInt(m[6], r.robotRobotContacts),
                       toInt(m[7], r.robotObstacleContacts),
                       toInt(m[8], r.expansions)};
  for (std::size_t k = 0; k < static_cast<std::size_t>(kMetricColumns); ++k) {
    if (good[k]) continue;
    const std::size_t field = 1 + paramCount + k;
    at = field < starts.size() ? starts[field] : 0;
    why = std::string(kNames[k]) + ": expected " +
          (k == 0  ? "a status"
           : k < 5 ? "a number"
                   : "an integer") +
          ", found \"" + printableText(m[k], 40) + "\"";
    return false;
  }
  return true;
}

}  // namespace

std::string printableText(std::string_view text, std::size_t maxBytes) {
  std::string out;
  std::size_t i = 0;
  for (; i < text.size() && i < maxBytes;) {
    const std::size_t n = utf8Length(text, i);
    const auto c = static_cast<unsigned char>(text[i]);
    if (n == 0 || (n == 1 && isControl(c))) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\x%02x", c);
      out += buffer;
      ++i;
    } else if (n == 1 && c == '\\') {
      out += "\\\\";
      ++i;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
  }
  if (i < text.size()) out += "...";
  return out;
}

ResultsFile readResults(const std::string& path, const std::string& header, bool strict) {
  ResultsFile file;
  std::ifstream in(path, std::ios::binary);
  if (!in) return file;
  file.exists = true;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.empty()) return file;
  std::istringstream lines(text);
  std::string first;
  std::getline(lines, first);
  if (first != header) {
    std::size_t column = 0;
    while (column < first.size() && column < header.size() && first[column] == header[column])
      ++column;
    throw InputError(Diagnostic{{path, 1, static_cast<int>(column + 1)},
                                "",
                                "written by a different sweep or corrupt (header \"" +
                                    printableText(first, 80) + "\", expected \"" + header +
                                    "\"); use another --out or remove the directory"});
  }
  const std::size_t paramCount =
      static_cast<std::size_t>(splitCsvLine(header)->size()) - 1 - kMetricColumns;
  const bool lastComplete = text.back() == '\n';
  std::vector<std::string> all;
  for (std::string line; std::getline(lines, line);) all.push_back(line);
  for (std::size_t i = 0; i < all.size(); ++i) {
    RunResult r;
    std::string why;
    std::size_t at = 0;
    const bool torn = i + 1 == all.size() && !lastComplete;  // a killed sweep's last line
    const bool ok = !torn && parseRow(all[i], paramCount, r, why, at);
    if (ok) {
      file.rows.push_back(std::move(r));
      continue;
    }
    if (strict && !torn) rowError(path, i + 2, at + 1, why);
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
