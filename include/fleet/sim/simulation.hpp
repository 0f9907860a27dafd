#pragma once

// The fixed-step loop that ties the agents, the Box2D world, sensing, drops and the bus
// together. Simulated time only: nothing here reads the wall clock.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fleet/comms/message_bus.hpp"
#include "fleet/physics/physics_world.hpp"
#include "fleet/sim/agent.hpp"
#include "fleet/sim/coordination_round.hpp"
#include "fleet/sim/run_summary.hpp"
#include "fleet/sim/schedule_recorder.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet {

/// One row of trace.csv: a robot's state at the end of a step.
struct TraceRow {
  double time = 0.0;                   ///< simulated seconds
  int robot = 0;                       ///< robot id
  Vec2 position;                       ///< cells
  Vec2 velocity;                       ///< cells/s: the body's actual velocity at the step's end
  RobotMode mode = RobotMode::Moving;  ///< mode after the step
};

/// Receives each trace row as the simulation produces it (e.g. a trace.csv file writer), so
/// a run need not keep its trace in memory.
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  /// One robot's state at the end of a step; rows come in step order, robots by id.
  virtual void row(const TraceRow& row) = 0;
};

/// Wall-clock seconds a simulation spent thinking, for timings.json only (never read by the
/// run itself, so results do not depend on them).
struct ThinkingSeconds {
  double plan = 0.0;        ///< initial D* plans, sensing and repairs
  double coordinate = 0.0;  ///< coordination rounds
};

/// The machine's hardware threads (at least 1).
unsigned defaultWorkerThreads();

/// A run of one world: construct, then step() until finished() (or call run()).
class Simulation {
 public:
  /// Builds the true world and one agent per robot; every agent plans and broadcasts.
  /// `workerThreads`: threads the agents think on while they coordinate (any number gives
  /// the same results; 1 for runs that are themselves run in parallel).
  /// `shareAnswers`: agents that ask the same pure question of the same messages get one
  /// answer from a memo the simulation owns (false: each computes its own; the results are
  /// the same, only slower — for tests that check exactly that).
  explicit Simulation(const WorldSpec& world, unsigned workerThreads = defaultWorkerThreads(),
                      bool shareAnswers = true);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// One fixed step: drops due (trapping the robots whose cell a drop blocks), message
  /// delivery, sensing and repair, then substeps() physics sub-steps of velocity commands,
  /// physics and arrivals. Does nothing once finished().
  void step();
  /// Steps until finished(); returns the summary.
  const RunSummary& run();
  /// True when every robot arrived or is unreachable, deadlocked or trapped, or sim.max_time
  /// was reached.
  bool finished() const { return finished_; }

  /// Simulated seconds (step count x dt).
  double time() const;
  /// Steps taken.
  std::uint64_t steps() const { return steps_; }
  /// Physics sub-steps per step (physicsSubsteps(): 1 for the default worlds).
  int substeps() const { return substeps_; }
  /// The world being run.
  const WorldSpec& world() const { return world_; }
  /// The true world.
  const PhysicsWorld& physics() const { return *physics_; }
  /// The agents, by robot id.
  const std::vector<std::unique_ptr<RobotAgent>>& agents() const { return agents_; }
  /// Drops that have happened (indices into WorldSpec::events), in order.
  const std::vector<int>& dropsDone() const { return dropsDone_; }
  /// The trace so far (one row per robot per step).
  const std::vector<TraceRow>& trace() const { return trace_; }
  /// The summary (complete once finished()).
  const RunSummary& summary() const { return summary_; }
  /// Coordination rounds run so far (one at t = 0, one after each repair).
  int coordinationRounds() const { return coordinationRounds_; }
  /// Every coordination round so far, oldest first (what each decided and why).
  const std::vector<CoordinationRound>& rounds() const { return rounds_; }
  /// Keep a trace row per robot per step (default on).
  void setRecordTrace(bool on) { recordTrace_ = on; }
  /// Hands every trace row to `sink` as it is made (nullptr: none); independent of
  /// setRecordTrace. The sink must outlive the stepping.
  void setTraceSink(TraceSink* sink) { traceSink_ = sink; }
  /// Wall-clock seconds spent planning and coordinating so far.
  const ThinkingSeconds& thinkingSeconds() const { return thinking_; }
  /// Each robot's executed motion so far as timed waypoints (schedule.json), closed at the
  /// current time and positions; recorded whether or not the trace is kept.
  std::vector<TimedPath> schedule() const;

 private:
  bool sense(bool force);
  void coordinate();
  // the record of the round coordinate() just ran; summary groups, waits_for, detours
  void recordRound(const std::vector<Vec2>& positions, double now);
  // waits_for of every robot from the halts of every round that were not superseded
  void updateWaitsFor();
  void finish(const std::string& status);
  // traps every robot standing in one of `cells` (just dropped); true if any was
  bool trapUnder(const std::vector<Cell>& cells);
  // runs f(i) for every agent index on up to workerThreads_ threads
  void forEachAgent(const std::function<void(std::size_t)>& f) const;
  std::string withNames(const std::string& text, const std::vector<int>& ids) const;

  WorldSpec world_;  // its own copy: the caller's may be a temporary
  std::unique_ptr<PhysicsWorld> physics_;
  std::unique_ptr<WorldProbe> probe_;
  MessageBus bus_;
  std::vector<std::unique_ptr<RobotAgent>> agents_;
  std::uint64_t steps_ = 0;
  std::uint64_t maxSteps_ = 0;
  int substeps_ = 1;
  std::uint64_t senseEvery_ = 1;
  std::size_t nextEvent_ = 0;
  std::vector<int> dropsDone_;
  std::vector<TraceRow> trace_;
  bool recordTrace_ = true;
  TraceSink* traceSink_ = nullptr;
  ThinkingSeconds thinking_;
  ScheduleRecorder schedule_;  // every step, trace or not
  unsigned workerThreads_ = 1;
  bool finished_ = false;
  int coordinationRounds_ = 0;
  RunSummary summary_;
  TeamMemos memos_;                // answers the agents share within a round
  std::vector<double> haltStart_;  // per robot: when the current halt began, <0 if moving

  std::vector<CoordinationRound> rounds_;  // every coordination round
  std::vector<RoundGroup> groupsInForce_;  // the groups whose plans are being followed
  std::vector<int> repairedNow_;           // robots that repaired in this step's sensing
};

}  // namespace fleet
