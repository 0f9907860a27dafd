// Every JSON document the `fleet` binary writes starts with `schema_version` 1
// (kOutputSchemaVersion, docs/outputs.md): each file of a run directory, `fleet plan --json`,
// and a sweep's best.json and sweep.json.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fleet/core/output_schema.hpp"
#include "support/read_text.hpp"
#include "support/run_fleet.hpp"
#include "support/shipped_world.hpp"

namespace fleet {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::runFleet;

using testing::kShippedWorlds;

using testing::readText;

// a fresh scratch directory of this process
std::string schemaScratch(const std::string& name) {
  const std::string dir =
      ::testing::TempDir() + "fleet_schema_" + name + "_" + std::to_string(getpid());
  fs::remove_all(dir);
  return dir;
}

// `text` is a JSON object whose first key is schema_version, kOutputSchemaVersion
void expectSchemaVersionFirst(const std::string& text, const std::string& what) {
  SCOPED_TRACE(what);
  nlohmann::ordered_json j;
  ASSERT_NO_THROW(j = nlohmann::ordered_json::parse(text)) << text.substr(0, 200);
  ASSERT_TRUE(j.is_object());
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j.begin().key(), "schema_version");
  EXPECT_EQ(j.begin().value(), kOutputSchemaVersion);
  EXPECT_EQ(kOutputSchemaVersion, 1);
}

// the .json files under `dir`, relative, sorted
std::vector<std::string> jsonFilesUnder(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".json")
      out.push_back(fs::relative(e.path(), dir).generic_string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(OutputSchema, EveryJsonFileOfARunStartsWithSchemaVersion) {
  // two worlds into one --out: the per-world files and the shared manifest and timings
  const std::string out = schemaScratch("run");
  const CliRun r = runFleet("run " + kShippedWorlds + "three_robots.yaml " + kShippedWorlds +
                            "dead_end.yaml --no-frames --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> files = jsonFilesUnder(out);
  const std::vector<std::string> expected = {"dead_end/coordination.json",
                                             "dead_end/paths.json",
                                             "dead_end/schedule.json",
                                             "dead_end/summary.json",
                                             "manifest.json",
                                             "three_robots/coordination.json",
                                             "three_robots/paths.json",
                                             "three_robots/schedule.json",
                                             "three_robots/summary.json",
                                             "timings.json"};
  EXPECT_EQ(files, expected);
  for (const std::string& f : files) {
    const std::string text = readText(out + "/" + f);
    // the first line after `{`, as a reader skimming the file sees it
    EXPECT_EQ(text.rfind("{\n  \"schema_version\": 1,\n", 0), 0u) << f << ":\n"
                                                                  << text.substr(0, 80);
    expectSchemaVersionFirst(text, f);
  }
  // fleet check-schedule reads the schedule.json it wrote
  const CliRun check = runFleet("check-schedule " + kShippedWorlds + "three_robots.yaml " + out +
                                "/three_robots/schedule.json");
  EXPECT_EQ(check.status, 0) << check.out << check.err;
}

TEST(OutputSchema, PlanJsonStartsWithSchemaVersion) {
  const std::string map = FLEET_TEST_DATA_DIR "/movingai/random-32-32-20.map";
  for (const std::string& args :
       {"plan --map " + map + " --start 1,1 --goal 30,30 --json",
        "plan --map " + map + " --start 1,1 --goal 30,30 --block 10,10,12,12 --from 5,5 --json",
        "plan " + kShippedWorlds + "crossing.yaml --json"}) {
    const CliRun r = runFleet(args);
    ASSERT_EQ(r.status, 0) << args << "\n" << r.err;
    EXPECT_EQ(r.out.rfind("{\"schema_version\":1,", 0), 0u) << r.out.substr(0, 80);
    expectSchemaVersionFirst(r.out, args);
  }
}

TEST(OutputSchema, SweepJsonFilesStartWithSchemaVersion) {
  const std::string out = schemaScratch("sweep");
  const CliRun r = runFleet("sweep " + kShippedWorlds +
                            "crossing.yaml --param coordination.idle=1,2 --jobs 1 --no-plots "
                            "--out " +
                            out);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> expected = {"best.json", "sweep.json"};
  EXPECT_EQ(jsonFilesUnder(out), expected);
  for (const std::string& f : expected) expectSchemaVersionFirst(readText(out + "/" + f), f);
  // sweep-merge writes them again
  const std::string merged = schemaScratch("merged");
  const CliRun m = runFleet("sweep-merge " + out + " --no-plots --out " + merged);
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(jsonFilesUnder(merged), expected);
  for (const std::string& f : expected)
    expectSchemaVersionFirst(readText(merged + "/" + f), "merged " + f);
}

}  // namespace
}  // namespace fleet
