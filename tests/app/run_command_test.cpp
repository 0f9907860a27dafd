// `fleet run` (src/app/run_command.cpp) end to end: run the built binary, check its outputs
// and exit status as a user or a script would.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "support/read_text.hpp"
#include "support/run_dir.hpp"
#include "support/run_fleet.hpp"
#include "support/shipped_world.hpp"
#include "support/text_lines.hpp"

namespace fleet {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::filesUnder;
using testing::framesIn;
using testing::kShippedWorlds;
using testing::manifestFiles;
using testing::readText;
using testing::runFleet;
using testing::runScratch;
using testing::splitLines;
using testing::writeText;

TEST(FleetRun, WritesSummaryTraceAndPaths) {
  const std::string out = ::testing::TempDir() + "fleet_run_single_dynamic";
  const CliRun r =
      runFleet(std::string("run ") +
               FLEET_SOURCE_DIR "/worlds/single_dynamic.yaml --no-frames --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(readText(out + "/summary.json"));
  EXPECT_EQ(summary["world"], "single_dynamic");
  EXPECT_EQ(summary["status"], "ok");
  for (const char* key : {"time", "makespan", "robot_robot_contacts", "robot_obstacle_contacts",
                          "performance_index", "frames_written", "robots"})
    EXPECT_TRUE(summary.contains(key)) << key;
  const auto& jay = summary["robots"][0];
  EXPECT_EQ(jay["name"], "Jay");
  EXPECT_TRUE(jay["reached_goal"].get<bool>());
  EXPECT_GE(jay["replans"].get<int>(), 1);
  const auto trace = splitLines(readText(out + "/trace.csv"));
  ASSERT_GT(trace.size(), 100u);
  EXPECT_EQ(trace[0], "t,robot,x,y,vx,vy,mode");
  EXPECT_EQ(trace[1].rfind("0.0166666", 0), 0u) << trace[1];
  const auto paths = nlohmann::json::parse(readText(out + "/paths.json"));
  EXPECT_GE(paths["robots"][0]["paths"].size(), 2u);
  EXPECT_EQ(paths["robots"][0]["paths"][0]["reason"], "initial");
  // a second run gives byte-identical files
  const std::string again = out + "_again";
  ASSERT_EQ(runFleet(std::string("run ") +
                     FLEET_SOURCE_DIR "/worlds/single_dynamic.yaml --no-frames --out " + again)
                .status,
            0);
  for (const char* file : {"/summary.json", "/trace.csv", "/paths.json"})
    EXPECT_EQ(readText(out + file), readText(again + file)) << file;
}

TEST(FleetRun, ATimeoutSaysHowManyAreEnRouteAndHowToGiveMoreTime) {
  const std::string out = ::testing::TempDir() + "fleet_run_timeout";
  const CliRun r = runFleet(
      std::string("run ") +
      FLEET_SOURCE_DIR "/worlds/single_dynamic.yaml --no-frames --param sim.max_time=5 --out " +
      out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("single_dynamic: timeout at t = 5.00 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  timeout: 1 robot still en route at sim.max_time (5 s); give more time "
                       "with sim: {max_time: S} in the world file or --param sim.max_time=S\n"),
            std::string::npos)
      << r.out;
  // a run that ends otherwise says nothing of it
  const CliRun ok =
      runFleet(std::string("run ") +
               FLEET_SOURCE_DIR "/worlds/single_dynamic.yaml --no-frames --out " + out);
  EXPECT_EQ(ok.out.find("  timeout:"), std::string::npos) << ok.out;
}

// --trace-every N: trace.csv keeps steps N, 2N, ... and the last; the summary is unchanged
TEST(FleetRun, TraceEveryKeepsEveryNthStepAndTheLast) {
  const std::string world = FLEET_SOURCE_DIR "/worlds/single_dynamic.yaml";
  const std::string all = ::testing::TempDir() + "fleet_run_trace_every_1";
  const std::string some = ::testing::TempDir() + "fleet_run_trace_every_25";
  ASSERT_EQ(runFleet("run " + world + " --no-frames --out " + all).status, 0);
  const CliRun r = runFleet("run " + world + " --no-frames --trace-every 25 --out " + some);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto every = splitLines(readText(all + "/trace.csv"));
  const auto kept = splitLines(readText(some + "/trace.csv"));
  ASSERT_GT(every.size(), 100u);
  const std::size_t steps = every.size() - 1;  // one robot
  std::vector<std::string> expected = {every[0]};
  for (std::size_t k = 1; k <= steps; ++k)
    if (k % 25 == 0 || k == steps) expected.push_back(every[k]);
  EXPECT_EQ(kept, expected);
  EXPECT_EQ(readText(all + "/summary.json"), readText(some + "/summary.json"));
  for (const char* bad : {"0", "-3", "two", "1.5", ""}) {
    const CliRun e = runFleet("run " + world + " --no-frames --trace-every '" + bad + "' --out " +
                              some + "_bad");
    EXPECT_EQ(e.status, 2) << bad;
    EXPECT_NE(e.err.find("--trace-every"), std::string::npos) << bad << ": " << e.err;
  }
}

TEST(FleetRun, CoordinationJsonRecordsTheCollisionAndTheWait) {
  const std::string out = ::testing::TempDir() + "fleet_run_crossing";
  const CliRun r = runFleet(std::string("run ") +
                            FLEET_SOURCE_DIR "/worlds/crossing.yaml --no-frames --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(readText(out + "/coordination.json"));
  ASSERT_EQ(j["collisions_if_nobody_waits"].size(), 1u);
  EXPECT_EQ(j["collisions_if_nobody_waits"][0]["kind"], "vertex");
  EXPECT_NEAR(j["collisions_if_nobody_waits"][0]["place"][0].get<double>(), 10.0, 0.5);
  ASSERT_EQ(j["groups"].size(), 1u);
  const auto& g = j["groups"][0];
  EXPECT_EQ(g["robots"], nlohmann::json::parse(R"(["Jay", "Stella"])"));
  EXPECT_EQ(g["diagram"]["dimensions"], 2);
  EXPECT_TRUE(g["halted_steps"]["Jay"].empty());
  EXPECT_EQ(g["halted_steps"]["Stella"], nlohmann::json::parse("[9]"));
  const auto summary = nlohmann::json::parse(readText(out + "/summary.json"));
  EXPECT_DOUBLE_EQ(summary["performance_index"].get<double>(),
                   g["performance_index"].get<double>());
}

TEST(FleetRun, CheckFailsWithAReadableListAndJunit) {
  const std::string dir = ::testing::TempDir();
  const std::string world = dir + "too_strict.yaml";
  std::FILE* f = std::fopen(world.c_str(), "w");
  std::fputs(
      "name: too_strict\ngrid: {width: 10, height: 3}\nrobots:\n"
      "  - {name: Ana, start: [0, 1], goal: [9, 1]}\n"
      "expect: {max_makespan: 5, robots: {Ana: {min_replans: 1}}}\n",
      f);
  std::fclose(f);
  const std::string junit = dir + "too_strict_junit.xml";
  const CliRun r =
      runFleet("run " + world + " --no-frames --check --out " + dir + "ts --junit " + junit);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("makespan: expected <= 5, got 9"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("robots.Ana.replans: expected >= 1, got 0"), std::string::npos) << r.out;
  const std::string xml = readText(junit);
  EXPECT_NE(xml.find("<failure"), std::string::npos) << xml;
  EXPECT_NE(xml.find("too_strict"), std::string::npos);
}

TEST(FleetRun, FramesAtTheRequestedSizeAndViewAreCounted) {
  const std::string out = ::testing::TempDir() + "fleet_run_frames";
  const CliRun r =
      runFleet(std::string("run ") +
               FLEET_SOURCE_DIR "/worlds/single_static.yaml --size 96x64 --view top --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(readText(out + "/summary.json"));
  const int frames = summary["frames_written"].get<int>();
  EXPECT_GE(frames, 307);  // 10 per simulated second over 30.63 s, plus the final state
  const std::string last = out + "/frames/frame_" +
                           std::string(6 - std::to_string(frames - 1).size(), '0') +
                           std::to_string(frames - 1) + ".png";
  const std::string png = readText(last);
  ASSERT_GT(png.size(), 24u) << last;
  // PNG IHDR: width and height, big-endian, at bytes 16..23
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 96);
  EXPECT_EQ(be32(20), 64);
  EXPECT_NE(r.out.find("frames: " + std::to_string(frames)), std::string::npos) << r.out;
}

TEST(FleetRun, VideoSaysPlainlyWhenFfmpegIsMissing) {
  const std::string out = ::testing::TempDir() + "fleet_run_novideo";
  const CliRun r =
      runFleet(std::string("run ") +
                   FLEET_SOURCE_DIR "/worlds/single_static.yaml --size 32x32 --video --out " + out,
               "env PATH=/nonexistent ");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("ffmpeg is not installed"), std::string::npos) << r.out;
  EXPECT_EQ(readText(out + "/run.mp4"), "");
}

TEST(FleetRun, VideoIsAnMp4WhereFfmpegExists) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg here";
  const std::string out = ::testing::TempDir() + "fleet_run_video";
  const CliRun r =
      runFleet(std::string("run ") +
               FLEET_SOURCE_DIR "/worlds/single_static.yaml --size 64x64 --video --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string mp4 = readText(out + "/run.mp4");
  ASSERT_GT(mp4.size(), 1000u);
  EXPECT_EQ(mp4.substr(4, 4), "ftyp");  // an ISO media file
}

TEST(FleetRun, BadSizeOrViewExitsWith2) {
  const std::string world = std::string(FLEET_SOURCE_DIR) + "/worlds/single_static.yaml";
  const CliRun size = runFleet("run " + world + " --size 800by600 --out /tmp/never");
  EXPECT_EQ(size.status, 2);
  EXPECT_NE(size.err.find("--size"), std::string::npos) << size.err;
  const CliRun view = runFleet("run " + world + " --view sideways --out /tmp/never");
  EXPECT_EQ(view.status, 2);
  EXPECT_NE(view.err.find("--view"), std::string::npos) << view.err;
}

TEST(FleetRun, AnUnwritableOutputDirectoryIsReportedWithThePathAndTheOsError) {
  // a regular file where the output directory should go: no signal, the path and the reason,
  // exit 3 (could not write outputs)
  const std::string blocker = ::testing::TempDir() + "fleet_run_blocker";
  { std::ofstream(blocker) << "not a directory"; }
  const std::string world = std::string(FLEET_SOURCE_DIR) + "/worlds/single_static.yaml";
  for (const char* frames : {" --no-frames", ""}) {
    const CliRun r = runFleet("run " + world + frames + " --size 32x32 --out " + blocker + "/x");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_NE(r.err.find(blocker + "/x"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("Not a directory"), std::string::npos) << r.err;
  }
}

TEST(FleetRun, BadWorldIsRejectedBeforeAnythingRuns) {
  const std::string out = ::testing::TempDir() + "fleet_run_never";
  const CliRun r =
      runFleet(std::string("run ") +
               FLEET_SOURCE_DIR "/worlds/showcase.yaml /nonexistent.yaml --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent.yaml: cannot open"), std::string::npos) << r.err;
  EXPECT_EQ(readText(out + "/showcase/summary.json"), "");
}

TEST(FleetRun, SameNamedWorldsAreAnErrorNamingBothFiles) {
  const std::string dir = runScratch("samename");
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

TEST(FleetRun, AnEscapingWorldNameStaysInsideOut) {
  const std::string dir = runScratch("escape");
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

TEST(FleetRun, AtRendersOneFrameAndTheOutputs) {
  const std::string dir = runScratch("at");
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

TEST(FleetRun, FromToAndFpsChooseTheFrames) {
  const std::string dir = runScratch("window");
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

TEST(FleetRun, FrameOptionsAreValidated) {
  const std::string world = kShippedWorlds + "crossing.yaml";
  const std::string out = runScratch("badframes") + "/R";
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

TEST(FleetRun, ParamOverridesAWorldKeyAsSweepDoes) {
  const std::string dir = runScratch("param");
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

TEST(FleetRun, JunitTimeIsWallSecondsWithTheSimulatedTimeAsAProperty) {
  const std::string dir = runScratch("junit");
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

TEST(FleetHelp, DocumentsTheExitCodes) {
  const CliRun r = runFleet("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* text :
       {"0 success", "1 an expectation failed", "2 bad input", "3 outputs could not be written"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
}

}  // namespace
}  // namespace fleet
