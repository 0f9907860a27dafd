// `fleet run`'s output directory (src/app/output_dir.cpp) end to end: one run owns it (nothing
// stale), a file or a foreign directory in the way is exit 3 before anything is simulated,
// the lock keeps concurrent runs from mixing; and OutputDirectory itself, linked directly.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "app/output_dir.hpp"
#include "support/read_text.hpp"
#include "support/run_dir.hpp"
#include "support/run_fleet.hpp"
#include "support/shipped_world.hpp"
#include "support/thrown_error.hpp"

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
using testing::writeText;

TEST(FleetRunOutputs, ASecondRunLeavesNothingOfTheFirst) {
  const std::string out = runScratch("stale") + "/R";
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

TEST(FleetRunOutputs, OutThatIsAFileFailsBeforeSimulating) {
  const std::string dir = runScratch("outfile");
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
  const std::string dir = runScratch("unwritable");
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
  const std::string dir = runScratch("lock");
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
  const std::string dir = runScratch("concurrent");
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

// --- OutputDirectory itself (linked directly): staging, swap, lock, refusals

// the entries of `dir` whose names start with `prefix`
std::set<std::string> entriesStartingWith(const std::string& dir, const std::string& prefix) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0) out.insert(name);
  }
  return out;
}

// what OutputDirectory's constructor throws for `target`
std::string outputDirError(const std::string& target) {
  return testing::thrownError<std::runtime_error>([&] { app::OutputDirectory d(target); });
}

TEST(OutputDirectory, StagesBesideTheTargetAndMovesItInPlaceOnCommit) {
  const std::string dir = runScratch("unit_fresh");
  const std::string target = dir + "/deeper/R";  // the parent is made
  {
    app::OutputDirectory out(target);
    EXPECT_EQ(out.target(), target);
    const std::string staging = fs::path(out.staging()).filename().string();
    EXPECT_EQ(staging.size(), std::string(".R.tmp-XXXXXX").size()) << staging;
    EXPECT_EQ(staging.rfind(".R.tmp-", 0), 0u) << staging;
    EXPECT_EQ(fs::path(out.staging()).parent_path(), fs::path(dir + "/deeper"));
    EXPECT_TRUE(fs::is_directory(out.staging()));
    EXPECT_TRUE(fs::exists(dir + "/deeper/.R.lock"));
    EXPECT_FALSE(fs::exists(target));  // nothing there before the commit
    writeText(out.staging() + "/summary.json", "{}");
    out.commit();
    EXPECT_EQ(readText(target + "/summary.json"), "{}");
  }
  EXPECT_EQ(entriesStartingWith(dir + "/deeper", ".R."), (std::set<std::string>{".R.lock"}));
}

TEST(OutputDirectory, ReplacesAnEarlierRunWhollyAndLeavesNoTemporaries) {
  const std::string dir = runScratch("unit_replace");
  const std::string target = dir + "/R";
  fs::create_directories(target + "/frames");
  writeText(target + "/manifest.json", "old");
  writeText(target + "/frames/frame_000000.png", "old");
  {
    app::OutputDirectory out(target);
    writeText(out.staging() + "/manifest.json", "new");
    EXPECT_EQ(readText(target + "/manifest.json"), "old");  // readers see the old until commit
    out.commit();
  }
  EXPECT_EQ(filesUnder(target), (std::set<std::string>{"manifest.json"}));
  EXPECT_EQ(readText(target + "/manifest.json"), "new");
  EXPECT_EQ(entriesStartingWith(dir, ".R."), (std::set<std::string>{".R.lock"}));
}

TEST(OutputDirectory, WithoutACommitTheTargetIsUntouchedAndTheStagingRemoved) {
  const std::string dir = runScratch("unit_abandon");
  const std::string target = dir + "/R";
  fs::create_directories(target);
  writeText(target + "/summary.json", "kept");
  std::string staging;
  {
    app::OutputDirectory out(target);
    staging = out.staging();
    writeText(staging + "/summary.json", "half-written");
  }
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_EQ(readText(target + "/summary.json"), "kept");
}

TEST(OutputDirectory, AFileOrAForeignDirectoryInTheWayIsRefusedNamingIt) {
  const std::string dir = runScratch("unit_refuse");
  writeText(dir + "/file", "x");
  EXPECT_EQ(outputDirError(dir + "/file"),
            dir +
                "/file: is not a directory (a file is in the way); remove it or give another "
                "--out");
  fs::create_directories(dir + "/mine");
  writeText(dir + "/mine/notes.txt", "keep me");
  EXPECT_EQ(outputDirError(dir + "/mine"),
            dir +
                "/mine: exists and was not written by fleet run (no manifest.json or "
                "summary.json); not replacing it: remove it or give another --out");
  EXPECT_EQ(readText(dir + "/mine/notes.txt"), "keep me");
  EXPECT_FALSE(fs::exists(dir + "/.mine.lock"));  // refused before the lock is taken
  EXPECT_EQ(outputDirError(dir + "/file/R")
                .rfind(dir + "/file/R: cannot create the output "
                             "directory: ",
                       0),
            0u);
  EXPECT_EQ(outputDirError("/"), "/: cannot be replaced (give a directory of its own)");
}

TEST(OutputDirectory, ASeveralWorldRunWithAJunitReportIsReplaceable) {
  // a run of several worlds: one subdirectory each with its summary, and a --junit file
  const std::string dir = runScratch("unit_several");
  fs::create_directories(dir + "/R/a");
  fs::create_directories(dir + "/R/b");
  writeText(dir + "/R/a/summary.json", "{}");
  writeText(dir + "/R/b/manifest.json", "{}");
  writeText(dir + "/R/junit.xml", "<x/>");
  EXPECT_EQ(outputDirError(dir + "/R"), "no error");
  fs::create_directories(dir + "/R/c");  // a subdirectory no run wrote
  EXPECT_NE(outputDirError(dir + "/R").find("was not written by fleet run"), std::string::npos);
}

TEST(OutputDirectory, TheLockRefusesASecondWriterUntilTheFirstIsDone) {
  const std::string dir = runScratch("unit_lock");
  const std::string target = dir + "/R";
  {
    app::OutputDirectory first(target);
    EXPECT_EQ(outputDirError(target),
              target + ": another fleet run is writing this directory (it holds " + dir +
                  "/.R.lock); wait for it or give another --out");
  }
  EXPECT_EQ(outputDirError(target), "no error");
}

TEST(OutputDirectory, TemporariesOfACrashedRunAreRemovedOthersKept) {
  const std::string dir = runScratch("unit_leftovers");
  for (const char* d : {".R.tmp-abc123", ".R.old-XYZ789", ".R.tmp-toolong1", ".Q.tmp-abc123"})
    fs::create_directories(dir + "/" + d);
  writeText(dir + "/.R.tmp-file00", "a file, not a directory: kept");
  app::OutputDirectory out(dir + "/R");
  std::set<std::string> left = entriesStartingWith(dir, ".");
  left.erase(fs::path(out.staging()).filename().string());
  EXPECT_EQ(left, (std::set<std::string>{".Q.tmp-abc123", ".R.lock", ".R.tmp-file00",
                                         ".R.tmp-toolong1"}));
}

TEST(OutputDirectory, ASymlinkedTargetKeepsItsLinkAndTheLockIsBesideTheRealDirectory) {
  const std::string dir = runScratch("unit_symlink");
  fs::create_directories(dir + "/real");
  writeText(dir + "/real/manifest.json", "old");
  fs::create_directory_symlink(dir + "/real", dir + "/link");
  EXPECT_EQ(app::lockFilePath(dir + "/link"), dir + "/.real.lock");
  {
    app::OutputDirectory out(dir + "/link");
    EXPECT_EQ(fs::path(out.staging()).parent_path(), fs::path(dir));
    writeText(out.staging() + "/manifest.json", "new");
    out.commit();
  }
  EXPECT_TRUE(fs::is_symlink(dir + "/link"));
  EXPECT_EQ(readText(dir + "/real/manifest.json"), "new");
}

TEST(OutputDirectory, TheLockFileIsBesideTheTargetWhateverItsSpelling) {
  const std::string dir = runScratch("unit_lockpath");
  EXPECT_EQ(app::lockFilePath(dir + "/R"), dir + "/.R.lock");
  EXPECT_EQ(app::lockFilePath(dir + "/R/"), dir + "/.R.lock");
  EXPECT_EQ(app::lockFilePath(dir + "/x/../R"), dir + "/.R.lock");
}

}  // namespace
}  // namespace fleet
