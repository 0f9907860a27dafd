// trace.csv: streamed through a TraceSink as the simulation steps, byte for byte what the
// in-memory trace gives, with names quoted per RFC 4180 so every row parses back. The JSON
// outputs: each starts with schema_version, and docs/outputs.md names every key they write.

#include "fleet/sim/run_outputs.hpp"
#include "fleet/core/shortest_number.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fleet/core/output_schema.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"

#include "support/read_text.hpp"
#include "support/shipped_world.hpp"

namespace fleet {
namespace {

// RFC 4180 records of `text` (quoted fields may hold commas, doubled quotes and newlines)
std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    std::string& field = rows.back().back();
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"' && field.empty()) {
      quoted = true;
    } else if (c == ',') {
      rows.back().emplace_back();
    } else if (c == '\n') {
      rows.emplace_back(1);
    } else {
      field += c;
    }
  }
  if (rows.back().size() == 1 && rows.back()[0].empty()) rows.pop_back();
  return rows;
}

using testing::readText;

const std::string kNasty = "A,B\"x";

WorldSpec nastyWorld() {
  return parseWorld(
      "name: csv\ngrid: {width: 6, height: 3}\nrobots:\n"
      "  - {name: 'A,B\"x', start: [0, 0], goal: [5, 0]}\n"
      "  - {name: 'say \"hi\", ok', start: [0, 2], goal: [5, 2]}\n"
      "  - {name: plain, start: [5, 1], goal: [0, 1]}\n",
      "inline.yaml");
}

TEST(TraceCsv, NamesWithCommasAndQuotesParseBack) {
  const WorldSpec world = nastyWorld();
  ASSERT_EQ(world.robots[0].name, kNasty);
  Simulation sim(world, 1);
  sim.run();
  const std::string csv = traceCsv(sim);
  const auto rows = parseCsv(csv);
  ASSERT_EQ(rows.size(), sim.trace().size() + 1);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"t", "robot", "x", "y", "vx", "vy", "mode"}));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 7u) << i;
    const TraceRow& row = sim.trace()[i - 1];
    EXPECT_EQ(rows[i][1], world.robots[row.robot].name) << i;
    EXPECT_EQ(std::stod(rows[i][2]), row.position.x()) << i;
  }
  EXPECT_NE(csv.find("\"A,B\"\"x\""), std::string::npos);
}

TEST(TraceCsv, TheStreamedFileIsTheInMemoryTextAndNothingIsKept) {
  const WorldSpec world = nastyWorld();
  Simulation kept(world, 1);
  kept.run();
  const std::string path = ::testing::TempDir() + "trace_stream_test.csv";
  Simulation streamed(world, 1);
  std::vector<std::string> names;
  for (const RobotSpec& r : world.robots) names.push_back(r.name);
  {
    TraceCsvWriter writer(path, names);
    streamed.setRecordTrace(false);
    streamed.setTraceSink(&writer);
    streamed.run();
    writer.close();
  }
  EXPECT_TRUE(streamed.trace().empty());  // memory does not grow with steps x robots
  EXPECT_EQ(readText(path), traceCsv(kept));
  EXPECT_GT(kept.trace().size(), 10u);
}

// the reference for trace.csv numbers: core's shortest form (its own tests hold it to the
// smallest %.{6..17}g that reads back, and to fewer digits at powers of two and subnormals),
// which must read back exactly
std::string referenceNumber(double v) {
  const std::string text = formatShortest(v);
  if (std::isfinite(v)) {
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
  }
  return text;
}

TEST(TraceCsv, NumbersAreTheShortestGeneralFormThatReadsBack) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 12);
  std::vector<double> values = {0.0,        -0.0, 1.0,      0.1,
                                1.0 / 60.0, 1e-5, 123456.0, 1234567.0,
                                100000.0,   1e21, 5e-324,   1.7976931348623157e308,
                                267.9};
  for (int i = 0; i < 20000; ++i) values.push_back(unit(rng) * std::pow(10.0, exponent(rng)));
  for (int i = 0; i < 2000; ++i) values.push_back(static_cast<double>(i) / 60.0);
  for (double v : values) {
    TraceRow row;
    row.time = v;
    const std::string line = traceCsvLine(row, "r");
    EXPECT_EQ(line.substr(0, line.find(',')), referenceNumber(v)) << v;
  }
}

// every magnitude: random bit patterns, %g's switch between fixed and scientific notation,
// 6..17 significant digits, three-digit exponents and the non-finite values
TEST(TraceCsv, NumbersOfEveryMagnitudeMatchTheReference) {
  std::mt19937_64 rng(11);
  std::vector<double> values = {
      std::numeric_limits<double>::infinity(),  -std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::denorm_min(),
      std::numeric_limits<double>::min(),       -std::numeric_limits<double>::max()};
  for (int i = 0; i < 10000; ++i) values.push_back(std::bit_cast<double>(rng()));
  for (double base : {1e-5, 1e-4, 1e-3, 1.0, 1e5, 1e6, 1e15, 1e16, 1e17, 1e100, 1e-100})
    for (double f : {0.999999, 0.9999995, 1.0, 1.000001, 1.2345678901234567, 9.999999999999999}) {
      values.push_back(base * f);
      values.push_back(-base * f);
    }
  for (int i = 0; i < 2000; ++i) values.push_back(static_cast<double>(i) * 1e5 + 0.5);
  for (double v : values) {
    TraceRow row;
    row.position = Vec2(v, -v);
    const std::string line = traceCsvLine(row, "r");
    const auto fields = parseCsv(line);
    ASSERT_EQ(fields.size(), 1u);
    EXPECT_EQ(fields[0][2], referenceNumber(v)) << v;
    EXPECT_EQ(fields[0][3], referenceNumber(-v)) << -v;
  }
}

// --trace-every N: the rows of steps N, 2N, ... and of the last step, each once
TEST(TraceCsv, EveryNthStepAndTheLastAreWritten) {
  const WorldSpec world = nastyWorld();
  Simulation kept(world, 1);
  kept.run();
  const std::size_t robots = world.robots.size();
  const std::size_t steps = kept.trace().size() / robots;
  ASSERT_GT(steps, 20u);
  ASSERT_NE(steps % 7, 0u);
  std::vector<std::string> names;
  for (const RobotSpec& r : world.robots) names.push_back(r.name);
  for (const std::size_t every : {std::size_t{1}, std::size_t{7}, steps, steps + 5}) {
    std::string expected = traceCsvHeader();
    for (std::size_t k = 1; k <= steps; ++k) {
      if (k % every != 0 && k != steps) continue;
      for (std::size_t r = 0; r < robots; ++r) {
        const TraceRow& row = kept.trace()[(k - 1) * robots + r];
        expected += traceCsvLine(row, world.robots[static_cast<std::size_t>(row.robot)].name);
      }
    }
    const std::string path = ::testing::TempDir() + "trace_every_test.csv";
    Simulation streamed(world, 1);
    TraceCsvWriter writer(path, names, static_cast<int>(every));
    streamed.setRecordTrace(false);
    streamed.setTraceSink(&writer);
    streamed.run();
    writer.close();
    EXPECT_EQ(readText(path), expected) << "every " << every;
    if (every == 1) {
      EXPECT_EQ(expected, traceCsv(kept));
    }
  }
  EXPECT_THROW(TraceCsvWriter(::testing::TempDir() + "trace_every_0.csv", names, 0),
               std::invalid_argument);
}

TEST(TraceCsv, AWriterThatCannotCreateItsFileSaysWhere) {
  try {
    TraceCsvWriter writer("/nonexistent/dir/trace.csv", {"A"});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/trace.csv"), std::string::npos);
  }
}

TEST(TraceCsv, WriteErrorsAreReportedByClose) {
  // /dev/full accepts the open and fails every write
  TraceCsvWriter writer("/dev/full", {"A"});
  TraceRow row;
  for (int i = 0; i < 5000; ++i) writer.row(row);
  EXPECT_THROW(writer.close(), std::runtime_error);
}

// ---- the JSON outputs: schema_version first, every key documented in docs/outputs.md ----

using testing::shippedWorld;

// a drop traps Ana where she stands (a `trapped` round), Ben arrives
WorldSpec trappingWorld() {
  return parseWorld(
      "name: trap2\ngrid: {width: 11, height: 11}\nevents:\n"
      "  - {at: 2.0, drop: {rect: [1, 4, 2, 6]}}\n  - {at: 2.0, drop: {rect: [2, 5, 3, 6]}}\n"
      "robots:\n  - {name: Ana, start: [0, 5], goal: [10, 5]}\n"
      "  - {name: Ben, start: [0, 0], goal: [10, 0]}\n",
      "trap2.yaml");
}

// the JSON documents of one run, by file name
std::vector<std::pair<std::string, std::string>> jsonOutputs(const WorldSpec& world) {
  Simulation sim(world, 1);
  const RunSummary& summary = sim.run();
  return {{"summary.json", summaryJson(summary)},
          {"paths.json", pathsJson(sim)},
          {"coordination.json", coordinationJson(sim)},
          {"schedule.json", scheduleJson(sim)}};
}

// every object key anywhere in `j` (the keys of `halted_steps` are robot names, not keys)
void collectKeys(const nlohmann::ordered_json& j, std::set<std::string>& keys) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      keys.insert(key);
      if (key != "halted_steps") collectKeys(value, keys);
    }
  } else if (j.is_array()) {
    for (const auto& item : j) collectKeys(item, keys);
  }
}

const char* const kWorldsWithEveryKey[] = {"three_robots", "dead_end", "single_dynamic",
                                           "corner_swap"};

TEST(JsonOutputs, EachStartsWithTheSchemaVersion) {
  ASSERT_EQ(kOutputSchemaVersion, 1);
  for (const char* name : kWorldsWithEveryKey) {
    for (const auto& [file, text] : jsonOutputs(shippedWorld(name))) {
      SCOPED_TRACE(std::string(name) + "/" + file);
      EXPECT_EQ(text.rfind("{\n  \"schema_version\": 1,\n", 0), 0u) << text.substr(0, 80);
      const auto j = nlohmann::ordered_json::parse(text);
      ASSERT_FALSE(j.empty());
      EXPECT_EQ(j.begin().key(), "schema_version");
      EXPECT_EQ(j["schema_version"], kOutputSchemaVersion);
    }
  }
  EXPECT_EQ(scheduleJson({}, {}), "{\n  \"schema_version\": 1,\n  \"robots\": []\n}\n");
}

TEST(JsonOutputs, DocsOutputsMdNamesEveryKeyTheRunsWrite) {
  const std::string doc = readText(FLEET_SOURCE_DIR "/docs/outputs.md");
  ASSERT_FALSE(doc.empty());
  std::vector<WorldSpec> worlds;
  for (const char* name : kWorldsWithEveryKey) worlds.push_back(shippedWorld(name));
  worlds.push_back(trappingWorld());
  std::map<std::string, std::set<std::string>> keysByFile;
  for (const WorldSpec& world : worlds)
    for (const auto& [file, text] : jsonOutputs(world))
      collectKeys(nlohmann::ordered_json::parse(text), keysByFile[file]);
  // the shipped worlds write every top-level key of summary.json and coordination.json
  EXPECT_EQ(keysByFile["summary.json"].count("deadlock"), 1u);
  EXPECT_EQ(keysByFile["coordination.json"].count("unreachable"), 1u);  // a repair round
  EXPECT_EQ(keysByFile["coordination.json"].count("trapped"), 1u);      // a trapped round
  EXPECT_EQ(keysByFile["coordination.json"].count("halted_steps"), 1u);
  for (const auto& [file, keys] : keysByFile)
    for (const std::string& key : keys)
      EXPECT_NE(doc.find("`" + key + "`"), std::string::npos)
          << file << ": key \"" << key << "\" is not in docs/outputs.md";
  // and every value of the enumerations a reader switches on
  for (const char* value :
       {"`team`",        "`repaired`", "`groups`",    "`start`",     "`repair`",
        "`trapped`",     "`diagram`",  "`spacetime`", "`fallback`",  "`exact`",
        "`prioritised`", "`vertex`",   "`swap`",      "`footprint`", "`initial`",
        "`sensed`",      "`waits`",    "`ok`",        "`deadlock`",  "`unreachable`",
        "`timeout`",     "`moving`",   "`halted`",    "`arrived`",   "`deadlocked`"})
    EXPECT_NE(doc.find(value), std::string::npos) << value << " is not in docs/outputs.md";
}

}  // namespace
}  // namespace fleet
