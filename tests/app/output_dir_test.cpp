// `fleet run`'s output directory end to end: one run owns it (nothing stale), its manifest
// lists exactly what is there, concurrent runs never mix, names are never followed as paths,
// exit codes say what went wrong, and the frame options choose which frames are made.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "support/read_text.hpp"
#include "support/run_fleet.hpp"
#include "support/shipped_world.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fleet {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::runFleet;

using testing::kShippedWorlds;

using testing::readText;

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// a fresh, empty scratch directory for one test
std::string scratch(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "fleet_outdir_" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// every regular file under dir, relative, sorted
std::set<std::string> filesUnder(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), dir).generic_string());
  return out;
}

std::size_t framesIn(const std::string& dir) {
  if (!fs::is_directory(dir)) return 0;
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
  return n;
}

// the files the manifest accounts for: listed, varying, frames expanded, plus itself
std::set<std::string> manifestFiles(const nlohmann::json& m) {
  std::set<std::string> out = {"manifest.json"};
  for (const auto& f : m["files"]) out.insert(f.get<std::string>());
  for (const auto& f : m["varying_files"]) out.insert(f.get<std::string>());
  for (const auto& frames : m["frames"]) {
    char name[32];
    for (int i = 0; i < frames["count"].get<int>(); ++i) {
      std::snprintf(name, sizeof name, "frame_%06d.png", i);
      out.insert(frames["dir"].get<std::string>() + "/" + name);
    }
  }
  return out;
}

TEST(FleetRunOutputs, ASecondRunLeavesNothingOfTheFirst) {
  const std::string out = scratch("stale") + "/R";
  // the first run makes more frames (37 s) than the second (21 s)
  const CliRun first =
      runFleet("run " + kShippedWorlds + "single_dynamic.yaml --size 16x16 --out " + out);
  ASSERT_EQ(first.status, 0) << first.err;
  const std::size_t firstFrames = framesIn(out + "/frames");
  const CliRun second =
      runFleet("run " + kShippedWorlds + "crossing.yaml --size 16x16 --out " + out);
  ASSERT_EQ(second.status, 0) << second.err;
  const auto summary = nlohmann::json::parse(readText(out + "/summary.json"));
  const int frames = summary["frames_written"].get<int>();
  EXPECT_LT(static_cast<std::size_t>(frames), firstFrames);
  EXPECT_EQ(framesIn(out + "/frames"), static_cast<std::size_t>(frames));
  EXPECT_NE(second.out.find("frames: " + std::to_string(frames)), std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/coordination.png"));
  // the manifest lists exactly the files present
  const auto manifest = nlohmann::json::parse(readText(out + "/manifest.json"));
  EXPECT_EQ(manifestFiles(manifest), filesUnder(out));
  EXPECT_EQ(manifest["frames"][0]["count"], frames);
  EXPECT_EQ(manifest["worlds"][0]["name"], "crossing");
  // then --no-frames: no frames directory, no coordination.png left behind
  const CliRun third =
      runFleet("run " + kShippedWorlds + "single_static.yaml --no-frames --out " + out);
  ASSERT_EQ(third.status, 0) << third.err;
  EXPECT_FALSE(fs::exists(out + "/frames"));
  EXPECT_FALSE(fs::exists(out + "/coordination.png"));
  EXPECT_EQ(manifestFiles(nlohmann::json::parse(readText(out + "/manifest.json"))),
            filesUnder(out));
  // no staging or swapped-out directory remains beside it
  for (const auto& e : fs::directory_iterator(fs::path(out).parent_path()))
    EXPECT_TRUE(e.path().filename() == "R" || e.path().filename() == ".R.lock") << e.path();
}

TEST(FleetRunOutputs, ManifestRecordsCommandVersionAndInputHashes) {
  const std::string dir = scratch("manifest");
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

TEST(FleetRunOutputs, SameNamedWorldsAreAnErrorNamingBothFiles) {
  const std::string dir = scratch("samename");
  const std::string body =
      "grid: {width: 5, height: 3}\nrobots:\n  - {name: A, start: [0, 1], "
      "goal: [4, 1]}\n";
  writeText(dir + "/one.yaml", "name: twin\n" + body);
  writeText(dir + "/two.yaml", "name: twin\n" + body);
  const CliRun r =
      runFleet("run " + dir + "/one.yaml " + dir + "/two.yaml --no-frames --out " + dir + "/R");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(dir + "/one.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(dir + "/two.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("twin"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/R"));
}

TEST(FleetRunOutputs, AnEscapingWorldNameStaysInsideOut) {
  const std::string dir = scratch("escape");
  const std::string body =
      "grid: {width: 5, height: 3}\nrobots:\n  - {name: A, start: [0, 1], "
      "goal: [4, 1]}\n";
  // a name that is a path is refused at load (world_limits_test); one that starts with dots
  // and holds a space is made a safe directory name
  writeText(dir + "/path.yaml", "name: \"../../escaped_world\"\n" + body);
  const CliRun refused = runFleet("run " + dir + "/path.yaml --no-frames --out " + dir + "/P");
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("name: must not contain '/'"), std::string::npos) << refused.err;
  writeText(dir + "/a.yaml", "name: \"..escaped world\"\n" + body);
  writeText(dir + "/b.yaml", "name: \"x y\"\n" + body);
  writeText(dir + "/c.yaml", "name: x_y\n" + body);
  fs::create_directories(dir + "/deep/er");
  const std::string out = dir + "/deep/er/R";
  const CliRun r = runFleet("run " + dir + "/a.yaml " + dir + "/b.yaml " + dir +
                            "/c.yaml --no-frames --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/escaped_world"));
  EXPECT_FALSE(fs::exists(dir + "/P"));
  std::set<std::string> dirs;
  for (const auto& e : fs::directory_iterator(out))
    if (e.is_directory()) dirs.insert(e.path().filename().string());
  ASSERT_EQ(dirs.size(), 3u);  // `x y` and `x_y` do not collide
  EXPECT_EQ(dirs.count("x_y"), 1u);
  for (const std::string& d : dirs) {
    EXPECT_TRUE(fs::exists(out + "/" + d + "/summary.json")) << d;
    EXPECT_EQ(d.find('/'), std::string::npos);
    EXPECT_NE(d.front(), '.');
  }
  const auto m = nlohmann::json::parse(readText(out + "/manifest.json"));
  EXPECT_EQ(manifestFiles(m), filesUnder(out));
  EXPECT_EQ(m["worlds"][0]["name"], "..escaped world");
}

TEST(FleetRunOutputs, OutThatIsAFileFailsBeforeSimulating) {
  const std::string dir = scratch("outfile");
  // a world that would run for a long time (a robot that cannot arrive, max_time 1e5 s)
  writeText(dir + "/long.yaml",
            "name: long\ngrid: {width: 5, height: 3}\nobstacles: [{rect: [2, 0, 2, 2]}]\n"
            "robots:\n  - {name: A, start: [0, 1], goal: [4, 1]}\nsim: {max_time: 100000, "
            "dt: 0.01}\n");
  writeText(dir + "/file", "not a directory");
  const auto began = std::chrono::steady_clock::now();
  const CliRun r = runFleet("run " + dir + "/long.yaml --no-frames --out " + dir + "/file");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find(dir + "/file: is not a directory"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");  // no summary: nothing was simulated
  EXPECT_LT(seconds, 5.0);
  EXPECT_EQ(readText(dir + "/file"), "not a directory");
}

TEST(FleetRunOutputs, UnwritableOutAndJunitExitWith3) {
  const std::string dir = scratch("unwritable");
  const std::string world = kShippedWorlds + "single_static.yaml";
  writeText(dir + "/blocker", "x");
  const CliRun under = runFleet("run " + world + " --no-frames --out " + dir + "/blocker/R");
  EXPECT_EQ(under.status, 3) << under.err;
  EXPECT_NE(under.err.find(dir + "/blocker/R"), std::string::npos) << under.err;
  EXPECT_EQ(under.out, "");
  const CliRun junit = runFleet("run " + world + " --no-frames --out " + dir + "/R --junit " + dir +
                                "/missing/junit.xml");
  EXPECT_EQ(junit.status, 3) << junit.err;
  EXPECT_NE(junit.err.find(dir + "/missing/junit.xml"), std::string::npos) << junit.err;
  EXPECT_EQ(junit.out, "");
  EXPECT_FALSE(fs::exists(dir + "/R"));
  fs::create_directories(dir + "/isdir.xml");
  const CliRun junitDir =
      runFleet("run " + world + " --no-frames --out " + dir + "/R --junit " + dir + "/isdir.xml");
  EXPECT_EQ(junitDir.status, 3) << junitDir.err;
  // a directory that fleet did not write is never replaced
  fs::create_directories(dir + "/mine");
  writeText(dir + "/mine/notes.txt", "keep me");
  const CliRun foreign = runFleet("run " + world + " --no-frames --out " + dir + "/mine");
  EXPECT_EQ(foreign.status, 3) << foreign.err;
  EXPECT_EQ(readText(dir + "/mine/notes.txt"), "keep me");
}

TEST(FleetRunOutputs, AHeldLockIsExit3AndTouchesNothing) {
  const std::string dir = scratch("lock");
  const std::string world = kShippedWorlds + "single_static.yaml";
  ASSERT_EQ(runFleet("run " + world + " --no-frames --out " + dir + "/R").status, 0);
  const std::string before = readText(dir + "/R/summary.json");
  const int fd = ::open((dir + "/.R.lock").c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX | LOCK_NB), 0);
  const CliRun r =
      runFleet("run " + kShippedWorlds + "crossing.yaml --no-frames --out " + dir + "/R");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("another fleet run is writing"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  ::close(fd);
  EXPECT_EQ(readText(dir + "/R/summary.json"), before);
  // released: the next run goes ahead
  EXPECT_EQ(
      runFleet("run " + kShippedWorlds + "crossing.yaml --no-frames --out " + dir + "/R").status,
      0);
}

TEST(FleetRunOutputs, ConcurrentRunsIntoOneOutNeverMix) {
  const std::string dir = scratch("concurrent");
  const std::string out = dir + "/R";
  // both at once, in the background; each either completes or is refused with exit 3
  const std::string cmd = std::string(FLEET_BINARY) + " run " + kShippedWorlds +
                          "crossing.yaml --no-frames --out " + out + " >/dev/null 2>&1; echo $? >" +
                          dir + "/a.rc & " + FLEET_BINARY + " run " + kShippedWorlds +
                          "three_robots.yaml --no-frames --out " + out +
                          " >/dev/null 2>&1; echo $? >" + dir + "/b.rc; wait";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const int a = std::stoi(readText(dir + "/a.rc"));
  const int b = std::stoi(readText(dir + "/b.rc"));
  EXPECT_TRUE(a == 0 || a == 3) << a;
  EXPECT_TRUE(b == 0 || b == 3) << b;
  EXPECT_TRUE(a == 0 || b == 0);
  // whichever finished last owns the directory, wholly
  const auto summary = nlohmann::json::parse(readText(out + "/summary.json"));
  const std::string world = summary["world"];
  const std::string trace = readText(out + "/trace.csv");
  std::istringstream lines(trace);
  std::set<std::string> robots;
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line))
    robots.insert(
        line.substr(line.find(',') + 1, line.find(',', line.find(',') + 1) - line.find(',') - 1));
  std::set<std::string> expected;
  for (const auto& r : summary["robots"]) expected.insert(r["name"].get<std::string>());
  EXPECT_EQ(robots, expected) << world;
  const auto m = nlohmann::json::parse(readText(out + "/manifest.json"));
  EXPECT_EQ(m["worlds"][0]["name"], world);
}

TEST(FleetRunOutputs, AtRendersOneFrameAndTheOutputs) {
  const std::string dir = scratch("at");
  const CliRun r =
      runFleet("run " + kShippedWorlds + "crossing.yaml --at 9.5 --size 16x16 --out " + dir + "/R");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(framesIn(dir + "/R/frames"), 1u);
  EXPECT_TRUE(fs::exists(dir + "/R/frames/frame_000000.png"));
  EXPECT_TRUE(fs::exists(dir + "/R/summary.json"));
  const auto summary = nlohmann::json::parse(readText(dir + "/R/summary.json"));
  EXPECT_EQ(summary["frames_written"], 1);
  EXPECT_EQ(summary["status"], "ok");  // the run still goes to its end
}

TEST(FleetRunOutputs, FromToAndFpsChooseTheFrames) {
  const std::string dir = scratch("window");
  // crossing at 10 fps: frames at 5.0, 5.1, ..., 6.0 -> 11; at 20 fps -> 21
  const CliRun ten = runFleet("run " + kShippedWorlds +
                              "crossing.yaml --from 5 --to 6 --size 16x16 --out " + dir + "/A");
  ASSERT_EQ(ten.status, 0) << ten.err;
  EXPECT_EQ(framesIn(dir + "/A/frames"), 11u);
  const CliRun twenty = runFleet("run " + kShippedWorlds +
                                 "crossing.yaml --from 5 --to 6 --fps 20 "
                                 "--size 16x16 --out " +
                                 dir + "/B");
  ASSERT_EQ(twenty.status, 0) << twenty.err;
  EXPECT_EQ(framesIn(dir + "/B/frames"), 21u);
  // --fps alone: a whole run at 2 frames per second (21 s: 43 frames, the last at the end)
  const CliRun fps =
      runFleet("run " + kShippedWorlds + "crossing.yaml --fps 2 --size 16x16 --out " + dir + "/D");
  ASSERT_EQ(fps.status, 0) << fps.err;
  EXPECT_EQ(framesIn(dir + "/D/frames"), 43u);
  // the first frame of the window is the state at t = 5: the frame a whole run makes there
  ASSERT_GT(readText(dir + "/A/frames/frame_000000.png").size(), 100u);
  EXPECT_EQ(readText(dir + "/A/frames/frame_000000.png"),
            readText(dir + "/D/frames/frame_000010.png"));
}

TEST(FleetRunOutputs, FrameOptionsAreValidated) {
  const std::string world = kShippedWorlds + "crossing.yaml";
  const std::string out = scratch("badframes") + "/R";
  const std::vector<std::pair<std::string, std::string>> cases = {{"--at x", "--at"},
                                                                  {"--at -1", "--at"},
                                                                  {"--at 1000", "--at"},
                                                                  {"--from 5 --to 4", "--to"},
                                                                  {"--fps 0", "--fps"},
                                                                  {"--fps 5000", "--fps"},
                                                                  {"--at 3 --from 2", "--at"},
                                                                  {"--at 3 --no-frames", "--at"},
                                                                  {"--fps 5 --no-frames", "--fps"}};
  for (const auto& [args, option] : cases) {
    const CliRun r = runFleet("run " + world + " " + args + " --out " + out);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find(option), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(r.out, "") << args;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(FleetRunOutputs, ParamOverridesAWorldKeyAsSweepDoes) {
  const std::string dir = scratch("param");
  const CliRun r = runFleet("run " + kShippedWorlds +
                            "crossing.yaml --no-frames --param sim.max_time=5 --param "
                            "robots.Jay.speed=2 --out " +
                            dir + "/R");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(readText(dir + "/R/summary.json"));
  EXPECT_EQ(summary["status"], "timeout");
  EXPECT_DOUBLE_EQ(summary["time"].get<double>(), 5.0);
  // Jay at 2 cells/s covers 10 cells in 5 s
  EXPECT_NEAR(summary["robots"][0]["path_length"].get<double>(), 10.0, 0.1);
  for (const auto& [args, needle] : std::vector<std::pair<std::string, std::string>>{
           {"--param sim.max_time=-5", "--param sim.max_time=-5"},
           {"--param nosuch.key=1", "--param nosuch.key=1"},
           {"--param sim.dt=0.1,0.2", "--param sim.dt"},
           {"--param robots.Nobody.speed=1", "Nobody"},
           {"--param noequals", "--param noequals"}}) {
    const CliRun bad = runFleet("run " + kShippedWorlds + "crossing.yaml --no-frames " + args +
                                " --out " + dir + "/bad");
    EXPECT_EQ(bad.status, 2) << args << ": " << bad.err;
    EXPECT_NE(bad.err.find(needle), std::string::npos) << args << ": " << bad.err;
  }
  EXPECT_FALSE(fs::exists(dir + "/bad"));
}

TEST(FleetRunOutputs, JunitTimeIsWallSecondsWithTheSimulatedTimeAsAProperty) {
  const std::string dir = scratch("junit");
  const CliRun r = runFleet("run " + kShippedWorlds + "crossing.yaml --no-frames --out " + dir +
                            "/R --junit " + dir + "/R/junit.xml");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string xml = readText(dir + "/R/junit.xml");
  const auto summary = nlohmann::json::parse(readText(dir + "/R/summary.json"));
  EXPECT_NE(xml.find("<property name=\"simulated_time\" value=\"21\"/>"), std::string::npos) << xml;
  const auto at = xml.find("<testcase ");
  ASSERT_NE(at, std::string::npos);
  const auto time = xml.find("time=\"", at);
  const double seconds = std::stod(xml.substr(time + 6));
  EXPECT_LT(seconds, 10.0);  // wall seconds of a 0.1 s run, not the 21 simulated seconds
  EXPECT_NE(seconds, summary["time"].get<double>());
  // inside --out: kept by the swap and listed as varying in the manifest
  const auto m = nlohmann::json::parse(readText(dir + "/R/manifest.json"));
  EXPECT_EQ(manifestFiles(m), filesUnder(dir + "/R"));
  EXPECT_NE(m["varying_files"].dump().find("junit.xml"), std::string::npos);
}

TEST(FleetPlan, JsonGivesMicrosForThePlanAndTheRepair) {
  const CliRun r = runFleet("plan --map " FLEET_TEST_DATA_DIR
                            "/movingai/Berlin_1_256.map --start 0,0 --goal 255,255 --block "
                            "10,10,14,14 --from 5,5 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("micros")) << r.out;
  ASSERT_TRUE(j["replan"].contains("micros")) << r.out;
  // the first plan expands ~47k states, the repair ~60: the repair is the quicker
  EXPECT_GT(j["micros"].get<long long>(), 0);
  EXPECT_GE(j["replan"]["micros"].get<long long>(), 0);
  EXPECT_LT(j["replan"]["micros"].get<long long>(), j["micros"].get<long long>());
  const auto w =
      nlohmann::json::parse(runFleet("plan " + kShippedWorlds + "crossing.yaml --json").out);
  ASSERT_EQ(w["robots"].size(), 2u);
  for (const auto& robot : w["robots"]) EXPECT_TRUE(robot.contains("micros")) << robot.dump();
}

TEST(FleetHelp, DocumentsTheExitCodes) {
  const CliRun r = runFleet("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* text :
       {"0 success", "1 an expectation failed", "2 bad input", "3 outputs could not be written"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
}

}  // namespace
}  // namespace fleet
