// runWorld (fleet/sim/run_world.hpp), the loop behind `fleet run` and fleet.run: the rows it
// hands on and the summary are a plain Simulation::run's, frames are captured once before the
// first step and after every step (the last one marked), progress comes every N steps.

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <vector>

#include "fleet/sim/run_outputs.hpp"
#include "fleet/sim/run_world.hpp"
#include "fleet/world/world_loader.hpp"
#include "support/world_text.hpp"

namespace fleet {
namespace {

struct Rows : TraceSink {
  void row(const TraceRow& r) override { rows.push_back(r); }
  std::vector<TraceRow> rows;
};

// what runWorld asked of its frames, and when (in simulation steps)
struct FrameLog {
  std::vector<std::uint64_t> capturedAtStep;
  std::vector<bool> last;
  int finished = 0;
  bool destroyed = false;
};

class FakeFrames final : public FrameSink {
 public:
  FakeFrames(const Simulation& sim, FrameLog& log) : sim_(sim), log_(log) {}
  ~FakeFrames() override { log_.destroyed = true; }
  void capture(bool last) override {
    log_.capturedAtStep.push_back(sim_.steps());
    log_.last.push_back(last);
  }
  int finish() override {
    ++log_.finished;
    return 1000 + static_cast<int>(log_.capturedAtStep.size());
  }
  int framesRendered() const override { return static_cast<int>(log_.capturedAtStep.size()); }

 private:
  const Simulation& sim_;
  FrameLog& log_;
};

WorldSpec twoRobots() {
  return parseWorld(testing::kTwoRobots, "inline.yaml");
}

TEST(RunWorld, HandsOnTheRowsAndSummaryOfAPlainRun) {
  const WorldSpec world = twoRobots();
  Simulation plain(world, 1);
  const RunSummary& expected = plain.run();

  Rows rows;
  RunWorldOptions how;
  how.workerThreads = 2;
  how.trace = &rows;
  const WorldRun done = runWorld(world, how);
  ASSERT_TRUE(done.sim->finished());
  EXPECT_TRUE(done.sim->trace().empty()) << "the rows go to the sink, none are kept";
  EXPECT_EQ(summaryJson(done.summary), summaryJson(expected));
  EXPECT_FALSE(done.framed);
  EXPECT_EQ(done.summary.framesWritten, 0);
  EXPECT_EQ(done.renderSeconds, 0.0);
  ASSERT_EQ(rows.rows.size(), plain.trace().size());
  ASSERT_GT(rows.rows.size(), 20u);
  for (std::size_t k = 0; k < rows.rows.size(); ++k) {
    const TraceRow &a = rows.rows[k], &b = plain.trace()[k];
    ASSERT_EQ(a.time, b.time) << k;
    ASSERT_EQ(a.robot, b.robot) << k;
    ASSERT_EQ(a.position, b.position) << k;
    ASSERT_EQ(a.velocity, b.velocity) << k;
    ASSERT_EQ(a.mode, b.mode) << k;
  }
  EXPECT_GE(done.startThinking.plan, 0.0);
  EXPECT_LE(done.startThinking.plan, done.sim->thinkingSeconds().plan);
}

TEST(RunWorld, CapturesBeforeTheFirstStepAndAfterEachMarkingTheLast) {
  FrameLog log;
  RunWorldOptions how;
  how.openFrames = [&log](const Simulation& sim) {
    EXPECT_EQ(sim.steps(), 0u) << "frames open once the simulation planned, before stepping";
    return std::make_unique<FakeFrames>(sim, log);
  };
  const WorldRun done = runWorld(twoRobots(), how);
  const std::uint64_t steps = done.sim->steps();
  ASSERT_GT(steps, 10u);
  ASSERT_EQ(log.capturedAtStep.size(), steps + 1);
  for (std::uint64_t k = 0; k <= steps; ++k) {
    EXPECT_EQ(log.capturedAtStep[k], k);
    EXPECT_EQ(log.last[k], k == steps) << k;
  }
  EXPECT_EQ(log.finished, 1);
  EXPECT_TRUE(log.destroyed) << "the sink is gone before the simulation is handed back";
  EXPECT_TRUE(done.framed);
  EXPECT_EQ(done.summary.framesWritten, 1000 + static_cast<int>(steps + 1));
  EXPECT_EQ(done.sim->summary().framesWritten, 0);  // the simulation's own summary is untouched
  EXPECT_GE(done.renderSeconds, 0.0);
}

TEST(RunWorld, ReportsProgressEveryNSteps) {
  FrameLog log;
  RunWorldOptions how;
  how.progressEvery = 7;
  how.openFrames = [&log](const Simulation& sim) { return std::make_unique<FakeFrames>(sim, log); };
  std::vector<std::uint64_t> at;
  how.progress = [&](const Simulation& sim, int frames) {
    at.push_back(sim.steps());
    EXPECT_EQ(frames, static_cast<int>(sim.steps() + 1));  // one before stepping, one per step
  };
  const WorldRun done = runWorld(twoRobots(), how);
  ASSERT_EQ(at.size(), done.sim->steps() / 7);
  for (std::size_t k = 0; k < at.size(); ++k) EXPECT_EQ(at[k], 7 * (k + 1));
}

TEST(RunWorld, NoSinkMeansNoFramesAndWhatOpeningThrowsIsThrown) {
  RunWorldOptions none;
  none.openFrames = [](const Simulation&) { return std::unique_ptr<FrameSink>(); };
  const WorldRun done = runWorld(twoRobots(), none);
  EXPECT_FALSE(done.framed);
  EXPECT_TRUE(done.sim->finished());

  RunWorldOptions failing;
  failing.openFrames = [](const Simulation&) -> std::unique_ptr<FrameSink> {
    throw std::runtime_error("no GL module");
  };
  EXPECT_THROW(runWorld(twoRobots(), failing), std::runtime_error);

  RunWorldOptions bad;
  bad.progressEvery = 0;
  EXPECT_THROW(runWorld(twoRobots(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace fleet
