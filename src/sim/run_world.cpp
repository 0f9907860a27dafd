#include "fleet/sim/run_world.hpp"

#include <chrono>
#include <stdexcept>

namespace fleet {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

WorldRun runWorld(const WorldSpec& world, const RunWorldOptions& options) {
  if (options.progressEvery < 1) throw std::invalid_argument("runWorld: progressEvery < 1");
  WorldRun run;
  run.sim = std::make_unique<Simulation>(world, options.workerThreads);
  Simulation& sim = *run.sim;
  run.startThinking = sim.thinkingSeconds();
  sim.setRecordTrace(false);
  sim.setTraceSink(options.trace);
  std::unique_ptr<FrameSink> frames;
  const auto timed = [&](auto&& f) {
    const auto began = Clock::now();
    f();
    run.renderSeconds += secondsSince(began);
  };
  if (options.openFrames) timed([&] { frames = options.openFrames(sim); });
  run.framed = frames != nullptr;
  if (frames) timed([&] { frames->capture(false); });
  while (!sim.finished()) {
    sim.step();
    if (frames) timed([&] { frames->capture(sim.finished()); });
    if (options.progress && sim.steps() % options.progressEvery == 0)
      options.progress(sim, frames ? frames->framesRendered() : 0);
  }
  run.summary = sim.summary();
  if (frames) {
    timed([&] {
      run.summary.framesWritten = frames->finish();
      frames.reset();  // the sink goes before the simulation it draws
    });
  }
  sim.setTraceSink(nullptr);  // the caller's sink may not outlive the result
  return run;
}

}  // namespace fleet
