// The plan of a sweep, the checks before it runs, resuming and the final outputs, without
// the command line.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "fleet/core/content_hash.hpp"
#include "fleet/core/diagnostic.hpp"
#include "fleet/sweep/sweep_session.hpp"
#include "support/read_text.hpp"
#include "support/world_text.hpp"

namespace fleet {
namespace {

using testing::readText;

using testing::kTinyWorld;

SweepSetup setupWith(const std::vector<std::string>& params) {
  SweepSetup s;
  s.worlds.push_back({"tiny.yaml", "tiny", kTinyWorld, {}});
  for (const std::string& p : params) s.params.push_back(parseSweepParam(p));
  return s;
}

TEST(SweepSession, PlanSizeIsTheGridAndShardsSplitIt) {
  SweepSetup s = setupWith({"weights.turn=0:1:0.5", "coordination.idle=0,2"});
  s.worlds.push_back({"other.yaml", "other", kTinyWorld, {}});
  EXPECT_EQ(planSweep(s).runs.size(), 12u);
  s.shard = parseShard("2/5");
  const SweepPlan p = planSweep(s);
  EXPECT_EQ(p.gridSize, 12u);
  EXPECT_EQ(p.runs.size(), 3u);  // runs 2, 7, 12
}

TEST(SweepSession, RejectsDuplicateWorldsParamsAndMetrics) {
  SweepSetup s = setupWith({"weights.turn=0,1"});
  s.worlds.push_back(s.worlds.front());
  EXPECT_THROW(planSweep(s), InputError);
  EXPECT_THROW(planSweep(setupWith({"weights.turn=0", "weights.turn=1"})), InputError);
  SweepSetup m = setupWith({"weights.turn=0"});
  m.metric = "speed";
  EXPECT_THROW(planSweep(m), InputError);
}

TEST(SweepSession, ChecksEveryValueBeforeRunning) {
  const SweepSetup s = setupWith({"weights.turn=0,1,-2"});
  try {
    checkSweep(s, planSweep(s), {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--param weights.turn=-2"), std::string::npos);
  }
}

TEST(SweepSession, ResumeKeepsFinishedRunsAndFinishWritesSortedOutputs) {
  const std::string dir = ::testing::TempDir() + "sweep_session_resume";
  std::filesystem::remove_all(dir);
  const SweepSetup s = setupWith({"coordination.idle=0,1,2"});
  const SweepPlan plan = planSweep(s);
  ASSERT_TRUE(resumeSweep(dir, s, plan).empty());
  std::vector<RunResult> rows;
  {
    ResultsAppender appender(dir);
    for (std::size_t i = plan.runs.size(); i-- > 0;) {  // finish in reverse order
      rows.push_back(runSweepConfiguration(s.worlds[0], plan.paramNames, plan.runs[i].values, {}));
      appender.append(rows.back());
    }
  }
  std::size_t dropped = 0;
  EXPECT_EQ(resumeSweep(dir, s, plan, &dropped).size(), 3u);
  EXPECT_EQ(dropped, 0u);
  const SweepOutcome out = finishSweep(dir, s, plan.paramNames, rows);
  EXPECT_EQ(out.sorted.front().run.values[0], "0");
  const std::string csv = readText(dir + "/results.csv");
  EXPECT_LT(csv.find("\ntiny,0,"), csv.find("\ntiny,1,"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/best_tiny.yaml"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/best.json"));
  // another sweep in the same directory is refused
  const SweepSetup other = setupWith({"weights.turn=0,1"});
  EXPECT_THROW(resumeSweep(dir, other, planSweep(other)), InputError);
  std::filesystem::remove_all(dir);
}

TEST(SweepSession, WorldNamesThatGiveTheSameFileNamesAreRejected) {
  // `x y` and `x_y` both become best_x_y.yaml; `Tiny` and `tiny` are one file where the file
  // system ignores case
  for (const auto& [a, b] :
       {std::pair<std::string, std::string>{"x y", "x_y"}, {"Tiny", "tiny"}, {"a/b", "a:b"}}) {
    SweepSetup s = setupWith({"weights.turn=0"});
    s.worlds = {{"one.yaml", a, kTinyWorld, {}}, {"two.yaml", b, kTinyWorld, {}}};
    try {
      planSweep(s);
      ADD_FAILURE() << a << " / " << b << " accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("two.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find("one.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find("\"" + a + "\""), std::string::npos) << what;
      EXPECT_NE(what.find("\"" + b + "\""), std::string::npos) << what;
      EXPECT_NE(what.find("same output file names"), std::string::npos) << what;
    }
  }
  // names that stay apart are fine
  SweepSetup s = setupWith({"weights.turn=0"});
  s.worlds = {{"one.yaml", "x-y", kTinyWorld, {}}, {"two.yaml", "x_y", kTinyWorld, {}}};
  EXPECT_EQ(planSweep(s).runs.size(), 2u);
}

// a finished row for run `values` of world tiny (not simulated: only the keys matter here)
RunResult fakeRow(const std::string& value) {
  RunResult r;
  r.run = {"tiny", {value}};
  r.status = "ok";
  r.makespan = 7.5;
  return r;
}

TEST(SweepSession, ResumeRerunsAWorldWhoseInputFilesChanged) {
  const std::string dir = ::testing::TempDir() + "sweep_session_inputs_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  SweepSetup s = setupWith({"coordination.idle=0,1"});
  s.worlds[0].inputs = {{"map", "maps/a.map", "00000000000000aa"}};
  const SweepPlan plan = planSweep(s);
  ASSERT_TRUE(resumeSweep(dir, s, plan).empty());
  {
    ResultsAppender appender(dir);
    appender.append(fakeRow("0"));
    appender.append(fakeRow("1"));
  }
  // the same contents: both runs are kept, nothing noted
  std::vector<std::string> notes;
  EXPECT_EQ(resumeSweep(dir, s, plan, nullptr, &notes).size(), 2u);
  EXPECT_TRUE(notes.empty());
  EXPECT_NE(readText(dir + "/sweep.json").find("00000000000000aa"), std::string::npos);
  // the map was edited (same path, other bytes): none of the world's runs count as done
  SweepSetup edited = s;
  edited.worlds[0].inputs[0].hash = "00000000000000bb";
  std::size_t dropped = 0;
  EXPECT_TRUE(resumeSweep(dir, edited, plan, &dropped, &notes).empty());
  EXPECT_EQ(dropped, 0u);  // not torn or foreign lines: stale runs, said so in the note
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "tiny.yaml: maps/a.map changed since the runs in " + dir +
                          "; its 2 earlier runs are run again");
  EXPECT_EQ(readText(dir + "/results.csv"), resultsHeader(plan.paramNames) + "\n");
  // sweep.json now records the new contents; the next resume keeps what runs from here
  EXPECT_NE(readText(dir + "/sweep.json").find("00000000000000bb"), std::string::npos);
  {
    ResultsAppender appender(dir);
    appender.append(fakeRow("0"));
  }
  notes.clear();
  EXPECT_EQ(resumeSweep(dir, edited, plan, nullptr, &notes).size(), 1u);
  EXPECT_TRUE(notes.empty());
  // a manifest of a sweep written before hashes (no inputs) does not count as the same
  SweepSetup unhashed = s;
  unhashed.worlds[0].inputs.clear();
  EXPECT_FALSE(sameSweep(s, unhashed));
  EXPECT_FALSE(sameSweep(s, edited));
  EXPECT_TRUE(sameSweep(edited, readManifest(dir + "/sweep.json")));
  std::filesystem::remove_all(dir);
}

TEST(SweepSession, FileSafeNamesStayShortAndApart) {
  EXPECT_EQ(fileSafe("x y/../z"), "x_y_.._z");
  EXPECT_EQ(fileSafe(""), "_");
  const std::string a(300, 'a');
  const std::string b = std::string(299, 'a') + "b";
  EXPECT_EQ(fileSafe(a).size(), 96u);
  EXPECT_EQ(fileSafe(a).substr(0, 80), std::string(79, 'a') + "-");
  EXPECT_NE(fileSafe(a), fileSafe(b));                              // the hash tells them apart
  EXPECT_EQ(fileSafe(std::string(96, 'c')), std::string(96, 'c'));  // at the limit: as is
}

}  // namespace
}  // namespace fleet
