// manifest.json and timings.json (src/app/run_manifest.cpp): called directly on a run
// directory made by hand (sorted files, frames counted per directory by their exact name,
// varying files apart, inputs hashed once), and as `fleet run` writes them.

#include "app/run_manifest.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/read_text.hpp"
#include "support/run_dir.hpp"
#include "support/run_fleet.hpp"

namespace fleet {
namespace {

using testing::CliRun;
using testing::readText;
using testing::runFleet;
using testing::runScratch;
using testing::writeText;

// a run directory with a world in `w/`: frames, a near-miss frame name, files at two depths
std::string handMadeRunDir() {
  const std::string dir = runScratch("manifest_unit");
  std::filesystem::create_directories(dir + "/w/frames");
  std::filesystem::create_directories(dir + "/empty/frames");
  for (const char* f : {"w/frames/frame_000000.png", "w/frames/frame_000001.png",
                        "w/frames/frame_1.png", "w/frame_000002.png", "summary.json", "w/trace.csv",
                        "timings.json", "manifest.json", "b.txt"})
    writeText(dir + "/" + f, "x");
  return dir;
}

TEST(RunManifest, ListsEveryFileSortedAndCountsFramesByTheirExactName) {
  const std::string dir = handMadeRunDir();
  const app::ManifestWorld w{"W", "w.yaml", "w", {{"w.yaml", std::string(64, 'a')}}};
  const app::ManifestWorld e{"E", "e.yaml", "empty", {}};
  const std::string text =
      app::manifestJson(dir, {"fleet", "run", "w.yaml"}, {w, e}, {"timings.json", "absent.json"});
  const auto ordered = nlohmann::ordered_json::parse(text);
  std::vector<std::string> keys;
  for (auto it = ordered.begin(); it != ordered.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"schema_version", "fleet_version", "command", "worlds",
                                            "files", "frames", "varying_files"}));
  const auto m = nlohmann::json::parse(text);
  EXPECT_EQ(m["schema_version"], 1);
  EXPECT_EQ(m["fleet_version"], FLEET_VERSION);
  EXPECT_EQ(m["command"], nlohmann::json::parse(R"(["fleet", "run", "w.yaml"])"));
  // manifest.json itself is never listed; frame_1.png and a frame outside frames/ are files
  EXPECT_EQ(m["files"], nlohmann::json::parse(R"(["b.txt", "summary.json",
      "w/frame_000002.png", "w/frames/frame_1.png", "w/trace.csv"])"));
  // a varying file is listed apart only when it is there
  EXPECT_EQ(m["varying_files"], nlohmann::json::parse(R"(["timings.json"])"));
  // a frames directory with no frame is listed with count 0
  EXPECT_EQ(m["frames"], nlohmann::json::parse(R"([
      {"dir": "empty/frames", "pattern": "frame_%06d.png", "count": 0},
      {"dir": "w/frames", "pattern": "frame_%06d.png", "count": 2}])"));
  EXPECT_EQ(m["worlds"], nlohmann::json::parse(R"([
      {"name": "W", "file": "w.yaml", "dir": "w", "inputs": [{"path": "w.yaml", "sha256": ")" +
                                               std::string(64, 'a') + R"("}]},
      {"name": "E", "file": "e.yaml", "dir": "empty", "inputs": []}])"));
}

TEST(RunManifest, IsTheSameTextForTheSameDirectory) {
  const std::string dir = handMadeRunDir();
  const std::string once = app::manifestJson(dir, {"fleet"}, {}, {});
  EXPECT_EQ(app::manifestJson(dir, {"fleet"}, {}, {}), once);
  EXPECT_EQ(once.back(), '\n');
}

TEST(RunManifest, NamesThatAreNotUtf8BecomeReplacementCharactersNotAnException) {
  const std::string dir = runScratch("manifest_utf8");
  const std::string name = "bad\xff";
  const std::string text = app::manifestJson(dir, {"fleet", name}, {{name, "f", ".", {}}}, {});
  const auto m = nlohmann::json::parse(text);
  EXPECT_EQ(m["command"][1], "bad\xef\xbf\xbd");
  EXPECT_EQ(m["worlds"][0]["name"], "bad\xef\xbf\xbd");
}

TEST(RunManifest, InputsAreHashedOnceEachAndEmptyPathsDropped) {
  const std::string dir = runScratch("manifest_inputs");
  writeText(dir + "/a", "abc");
  writeText(dir + "/b", "");
  const auto inputs = app::hashInputs({dir + "/a", "", dir + "/b", dir + "/a"});
  ASSERT_EQ(inputs.size(), 2u);
  EXPECT_EQ(inputs[0].path, dir + "/a");
  // the SHA-256 test vectors of "abc" and of no bytes (FIPS 180-2)
  EXPECT_EQ(inputs[0].sha256, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(inputs[1].path, dir + "/b");
  EXPECT_EQ(inputs[1].sha256, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(RunManifest, PhaseSecondsAddPhaseByPhase) {
  app::PhaseSeconds a{1, 2, 3, 4, 5, 6};
  a += app::PhaseSeconds{0.5, 0.25, 0, 1, 2, 3};
  EXPECT_DOUBLE_EQ(a.load, 1.5);
  EXPECT_DOUBLE_EQ(a.plan, 2.25);
  EXPECT_DOUBLE_EQ(a.coordinate, 3.0);
  EXPECT_DOUBLE_EQ(a.simulate, 5.0);
  EXPECT_DOUBLE_EQ(a.render, 7.0);
  EXPECT_DOUBLE_EQ(a.write, 9.0);
}

TEST(RunManifest, TimingsGiveTheTotalThePhasesAndEachWorld) {
  const app::PhaseSeconds all{1, 2, 3, 4, 5, 6};
  const app::PhaseSeconds one{0.5, 1, 1.5, 2, 2.5, 3};
  const auto t = nlohmann::ordered_json::parse(
      app::timingsJson(21.5, all, {"A", "B", "C"}, {one, all}));  // C has no phases: left out
  const std::vector<std::string> keys = {"schema_version", "note",     "total",  "load",  "plan",
                                         "coordinate",     "simulate", "render", "write", "worlds"};
  std::vector<std::string> got;
  for (auto it = t.begin(); it != t.end(); ++it) got.push_back(it.key());
  EXPECT_EQ(got, keys);
  EXPECT_DOUBLE_EQ(t["total"].get<double>(), 21.5);
  EXPECT_DOUBLE_EQ(t["coordinate"].get<double>(), 3.0);
  ASSERT_EQ(t["worlds"].size(), 2u);
  EXPECT_EQ(t["worlds"][0]["name"], "A");
  EXPECT_DOUBLE_EQ(t["worlds"][0]["render"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(t["worlds"][1]["write"].get<double>(), 6.0);
}

TEST(FleetRunManifest, ManifestRecordsCommandVersionAndInputHashes) {
  const std::string dir = runScratch("manifest");
  const std::string world = dir + "/w.yaml";
  const std::string text =
      "name: hashed\ngrid: {width: 5, height: 3}\nrobots:\n  - {name: A, start: [0, 1], goal: "
      "[4, 1]}\n";
  writeText(world, text);
  const CliRun r = runFleet("run " + world + " --no-frames --out " + dir + "/R");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto m = nlohmann::json::parse(readText(dir + "/R/manifest.json"));
  EXPECT_EQ(m["fleet_version"], FLEET_VERSION);
  EXPECT_EQ(m["command"][1], "run");
  EXPECT_EQ(m["command"][2], world);
  ASSERT_EQ(m["worlds"][0]["inputs"].size(), 1u);
  // sha256 of the file's bytes, computed by coreutils for this text
  FILE* p = popen(("sha256sum " + world).c_str(), "r");
  char digest[65] = {};
  ASSERT_EQ(std::fread(digest, 1, 64, p), 64u);
  pclose(p);
  EXPECT_EQ(m["worlds"][0]["inputs"][0]["sha256"], std::string(digest));
  EXPECT_EQ(m["files"], nlohmann::json::parse(R"(["coordination.json", "paths.json",
      "schedule.json", "summary.json", "trace.csv"])"));
  EXPECT_EQ(m["varying_files"], nlohmann::json::parse(R"(["timings.json"])"));
  // timings.json splits the wall time into the phases
  const auto t = nlohmann::json::parse(readText(dir + "/R/timings.json"));
  double sum = 0.0;
  for (const char* phase : {"load", "plan", "coordinate", "simulate", "render", "write"}) {
    ASSERT_TRUE(t.contains(phase)) << phase;
    EXPECT_GE(t[phase].get<double>(), 0.0);
    sum += t[phase].get<double>();
  }
  EXPECT_GT(t["total"].get<double>(), 0.0);
  EXPECT_LE(sum, t["total"].get<double>() + 1e-3);
  EXPECT_GT(t["load"].get<double>(), 0.0);
  EXPECT_NE(r.out.find("wall time: "), std::string::npos) << r.out;
}

}  // namespace
}  // namespace fleet
