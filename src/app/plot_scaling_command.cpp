// `fleet plot-scaling RESULTS.csv OUT.png`: the scaling benchmark's plot (× real time against
// robots, log-log, one line per strategy) from the CSV scripts/scaling_benchmark.sh writes.
// A malformed CSV is an InputError at file:line:col naming the column (exit 2).

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/commands.hpp"
#include "fleet/core/diagnostic.hpp"
#include "fleet/render/image.hpp"
#include "fleet/render/text.hpp"
#include "fleet/views/scaling_plot.hpp"
#include "fleet/world/input_file.hpp"

namespace fleet::app {
namespace {

struct PlotScalingOptions {
  std::string csv;
  std::string out;
  std::string title = "× real time against robots";
};

// one field of a CSV line and the 1-based column it starts at
struct Field {
  std::string text;
  int column = 1;
};

std::vector<Field> splitFields(const std::string& line) {
  std::vector<Field> fields{{"", 1}};
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == ',')
      fields.push_back({"", static_cast<int>(i) + 2});
    else
      fields.back().text += line[i];
  }
  return fields;
}

[[noreturn]] void csvError(const std::string& file, int line, int column, const std::string& field,
                           const std::string& message) {
  throw InputError(Diagnostic{{file, line, column}, field, message});
}

// the row values the plot needs
struct ScalingRow {
  int line = 0;
  int robots = 0;
  std::string strategy;
  bool ok = true;
  double realTime = 0.0;
  bool hasRealTime = false;
};

const char* const kRequired[] = {"robots", "strategy", "x_real_time"};

std::vector<ScalingRow> readScalingCsv(const std::string& path) {
  const std::string text = readInputFile(path);
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = end + 1;
  }
  if (lines.empty() || lines[0].empty())
    csvError(path, 1, 1, "", "expected a header line naming the columns (robots,strategy,...)");
  const std::vector<Field> header = splitFields(lines[0]);
  std::map<std::string, std::size_t> columnOf;
  for (std::size_t i = 0; i < header.size(); ++i) {
    const Field& h = header[i];
    if (h.text.empty()) csvError(path, 1, h.column, "", "empty column name in the header");
    if (!columnOf.emplace(h.text, i).second)
      csvError(path, 1, h.column, h.text, "column \"" + h.text + "\" appears twice in the header");
  }
  for (const char* name : kRequired)
    if (!columnOf.count(name))
      csvError(path, 1, 1, name,
               std::string("the header has no column \"") + name +
                   "\" (needed: robots, strategy, x_real_time; optional: status)");
  const auto status = columnOf.find("status");
  std::vector<ScalingRow> rows;
  std::map<std::pair<std::string, int>, int> seen;  // (strategy, robots) -> line
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const int lineNo = static_cast<int>(k) + 1;
    if (lines[k].empty()) continue;  // blank lines (a trailing one) are allowed
    const std::vector<Field> fields = splitFields(lines[k]);
    if (fields.size() != header.size())
      csvError(path, lineNo, fields.back().column + static_cast<int>(fields.back().text.size()), "",
               "expected " + std::to_string(header.size()) +
                   " comma-separated fields as in the "
                   "header, got " +
                   std::to_string(fields.size()));
    ScalingRow row;
    row.line = lineNo;
    const Field& robots = fields[columnOf["robots"]];
    const char* end = robots.text.data() + robots.text.size();
    const auto parsed = std::from_chars(robots.text.data(), end, row.robots);
    if (robots.text.empty() || parsed.ec != std::errc() || parsed.ptr != end || row.robots < 1)
      csvError(path, lineNo, robots.column, "robots",
               "expected a number of robots >= 1, got \"" + robots.text + "\"");
    const Field& strategy = fields[columnOf["strategy"]];
    row.strategy = strategy.text;
    if (row.strategy.empty())
      csvError(path, lineNo, strategy.column, "strategy", "expected a strategy name, got nothing");
    if (status != columnOf.end()) {
      const Field& s = fields[status->second];
      if (s.text.empty())
        csvError(path, lineNo, s.column, "status", "expected a status, got nothing");
      row.ok = s.text == "ok";
    }
    const Field& speed = fields[columnOf["x_real_time"]];
    if (!speed.text.empty()) {  // empty: the run gave no figure (it failed): not drawn
      const char* speedEnd = speed.text.data() + speed.text.size();
      const auto p = std::from_chars(speed.text.data(), speedEnd, row.realTime);
      if (p.ec != std::errc() || p.ptr != speedEnd || !std::isfinite(row.realTime) ||
          !(row.realTime > 0.0))
        csvError(path, lineNo, speed.column, "x_real_time",
                 "expected a positive number (simulated seconds per wall second) or nothing, "
                 "got \"" +
                     speed.text + "\"");
      row.hasRealTime = true;
    }
    const auto [it, fresh] = seen.emplace(std::make_pair(row.strategy, row.robots), lineNo);
    if (!fresh)
      csvError(path, lineNo, robots.column, "robots",
               std::to_string(row.robots) + " robots with strategy " + row.strategy +
                   " is also on line " + std::to_string(it->second) +
                   "; give each (strategy, robots) once");
    rows.push_back(row);
  }
  return rows;
}

int plotScaling(const PlotScalingOptions& o) {
  const std::vector<ScalingRow> rows = readScalingCsv(o.csv);
  LogLogPlot plot;
  plot.title = o.title;
  plot.xLabel = "robots";
  plot.yLabel = "× real time (simulated s per wall s)";
  plot.references.push_back({1.0, "real time"});
  std::map<std::string, std::size_t> seriesOf;  // in order of first appearance
  int drawn = 0;
  for (const ScalingRow& r : rows) {
    if (!r.hasRealTime) continue;
    auto it = seriesOf.find(r.strategy);
    if (it == seriesOf.end()) {
      it = seriesOf.emplace(r.strategy, plot.series.size()).first;
      plot.series.push_back({r.strategy, {}, {}, {}});
    }
    LogLogSeries& s = plot.series[it->second];
    s.x.push_back(r.robots);
    s.y.push_back(r.realTime);
    s.filled.push_back(r.ok);
    ++drawn;
  }
  if (drawn == 0)
    throw InputError(Diagnostic{{o.csv, 0, 0}, "x_real_time", "no row has an x_real_time to plot"});
  const TextPainter text;
  writePng(plotLogLog(plot, 900, 600, text), o.out);  // through a temporary file and a rename
  std::printf("%s: %d runs of %zu strateg%s\n", o.out.c_str(), drawn, plot.series.size(),
              plot.series.size() == 1 ? "y" : "ies");
  return kExitOk;
}

}  // namespace

Command addPlotScalingCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plot-scaling",
      "Draw the scaling benchmark's plot (x real time against robots, log-log, a line per "
      "strategy) from the CSV of scripts/scaling_benchmark.sh");
  auto o = std::make_shared<PlotScalingOptions>();
  cmd->add_option("csv", o->csv,
                  "Results CSV: a header naming robots, strategy, x_real_time (and optionally "
                  "status: anything but ok is drawn hollow), one run per line")
      ->required();
  cmd->add_option("png", o->out, "The PNG to write (replaced whole)")->required();
  cmd->add_option("--title", o->title, "The plot's title");
  return {cmd, [o] { return plotScaling(*o); }};
}

}  // namespace fleet::app
