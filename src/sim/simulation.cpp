#include "fleet/sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "fleet/core/thread_pool.hpp"
#include "fleet/core/tolerances.hpp"
#include "fleet/physics/physics_probe.hpp"
#include "fleet/world/physics_substeps.hpp"

namespace fleet {
namespace {

bool stopped(RobotMode m) {
  return m == RobotMode::Halted || m == RobotMode::Unreachable || m == RobotMode::Deadlocked ||
         m == RobotMode::Trapped;
}

// a robot whose run is over: at its goal or halted for good
bool over(RobotMode m) {
  return m == RobotMode::Arrived || m == RobotMode::Unreachable || m == RobotMode::Deadlocked ||
         m == RobotMode::Trapped;
}

int clampedCount(std::uint64_t n) {
  return static_cast<int>(std::min<std::uint64_t>(n, std::numeric_limits<int>::max()));
}

// adds the wall-clock seconds of its scope to `total` (timings.json only)
class AddElapsed {
 public:
  explicit AddElapsed(double& total) : total_(total) {}
  ~AddElapsed() {
    total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - began_).count();
  }
  AddElapsed(const AddElapsed&) = delete;
  AddElapsed& operator=(const AddElapsed&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point began_ = std::chrono::steady_clock::now();
};

}  // namespace

unsigned defaultWorkerThreads() {
  return std::max(1u, std::thread::hardware_concurrency());
}

Simulation::Simulation(const WorldSpec& world, unsigned workerThreads, bool shareAnswers)
    : world_(world),
      physics_(std::make_unique<PhysicsWorld>(world_)),
      probe_(std::make_unique<PhysicsProbe>(*physics_)),
      bus_(static_cast<int>(world.robots.size())),
      workerThreads_(std::max(1u, workerThreads)) {
  const double dt = world_.sim.dt;
  // the loader rejects these worlds with a located error; this guards other callers
  if (const std::optional<std::string> why = substepProblem(world_))
    throw std::invalid_argument(*why);
  substeps_ = static_cast<int>(physicsSubsteps(world_));
  maxSteps_ = static_cast<std::uint64_t>(std::ceil(world_.sim.maxTime / dt - 1e-9));
  senseEvery_ = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(1.0 / (world_.sim.sensorRate * dt))));
  summary_.world = world_.name;
  haltStart_.assign(world_.robots.size(), -1.0);
  // one copy of the prior map and graphs for the whole team (issue 15)
  const auto priors = std::make_shared<const PriorMaps>(world_);
  for (std::size_t i = 0; i < world_.robots.size(); ++i) {
    agents_.push_back(std::make_unique<RobotAgent>(static_cast<int>(i), world_, priors));
    if (shareAnswers) agents_.back()->team().setMemos(&memos_);
    RobotSummary r;
    r.name = world_.robots[i].name;
    summary_.robots.push_back(r);
  }
  // seed steps 1-6 at t = 0: everyone plans, senses where it stands, and the team
  // coordinates over the bus (messages are delivered between the rounds)
  {
    const AddElapsed timer(thinking_.plan);
    for (auto& agent : agents_) agent->planInitial(0.0, bus_);
  }
  sense(true);
  coordinate();
  for (std::size_t i = 0; i < agents_.size(); ++i)
    if (stopped(agents_[i]->robot().mode())) haltStart_[i] = 0.0;
}

Simulation::~Simulation() = default;

double Simulation::time() const {
  return static_cast<double>(steps_) * world_.sim.dt;
}

bool Simulation::sense(bool force) {
  if (!force && steps_ % senseEvery_ != 0) return false;
  const AddElapsed timer(thinking_.plan);
  repairedNow_.clear();
  for (std::size_t i = 0; i < agents_.size(); ++i)
    if (agents_[i]->senseAndRepair(*probe_, physics_->position(static_cast<int>(i)), time(), bus_))
      repairedNow_.push_back(static_cast<int>(i));
  return !repairedNow_.empty();
}

void Simulation::coordinate() {
  // strategy none: every robot follows its own D* path; nothing is coordinated or recorded
  if (world_.coordination.strategy == CoordinationSpec::Strategy::None) return;
  const AddElapsed timer(thinking_.coordinate);
  const double now = time();
  std::vector<Vec2> positions;
  for (std::size_t i = 0; i < agents_.size(); ++i)
    positions.push_back(physics_->position(static_cast<int>(i)));
  const CoordinationSpec& weights = world_.coordination;
  const auto deliver = [&] {
    bus_.flush();
    for (auto& agent : agents_) agent->team().receive(bus_);
  };
  memos_.clear();
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    agents_[i]->team().clearOwnMemos();
    agents_[i]->broadcastRemainingPath(positions[i], now, bus_);
  }
  deliver();
  // seed steps 3-5: every agent finds the collisions, splits the team into what waiting
  // settles and what must be planned in space-time, and proposes; the agents think in
  // parallel (each touches only its own memory and the shared memo of identical answers)
  // after repairs only the robots that repaired are re-planned, among the others' schedules;
  // if they find no plan (every agent sees the same proposals), the whole team is
  double total = 0.0;
  for (bool full : {false, true}) {
    forEachAgent([&](std::size_t i) { agents_[i]->propose(positions[i], now, weights, full); });
    for (auto& agent : agents_) agent->sendProposal(bus_);
    deliver();
    total = 0.0;
    for (auto& agent : agents_) total += agent->adopt();
    if (!agents_.front()->team().round().wantsFullRound) break;
  }
  summary_.performanceIndex = total;
  ++coordinationRounds_;
  summary_.coordinationRounds = coordinationRounds_;
  recordRound(positions, now);
  for (std::size_t i = 0; i < agents_.size(); ++i) agents_[i]->rememberPlan(positions[i], now);
}

std::string withRobotNames(const std::string& text, const std::vector<int>& ids,
                           const std::vector<std::string>& names) {
  std::string out = text;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::string mark = "{" + std::to_string(k) + "}";
    const auto id = static_cast<std::size_t>(ids[k]);
    const std::string name = id < names.size() ? names[id] : mark;
    for (std::size_t at = out.find(mark); at != std::string::npos;
         at = out.find(mark, at + name.size()))
      out.replace(at, mark.size(), name);
  }
  return out;
}

std::string Simulation::withNames(const std::string& text, const std::vector<int>& ids) const {
  std::vector<std::string> names;
  for (const RobotSpec& r : world_.robots) names.push_back(r.name);
  return withRobotNames(text, ids, names);
}

void Simulation::forEachAgent(const std::function<void(std::size_t)>& f) const {
  runInParallel(agents_.size(), workerThreads_, f);
}

void Simulation::step() {
  if (finished_) return;
  const double dt = world_.sim.dt;
  const double now = time();
  // drops due by now appear before anyone senses
  bool dropped = false;
  bool trapped = false;
  while (nextEvent_ < world_.events.size() && world_.events[nextEvent_].at <= now + kTimeEpsilon) {
    physics_->dropObstacle(static_cast<int>(nextEvent_));
    dropsDone_.push_back(static_cast<int>(nextEvent_));
    trapped = trapUnder(world_.events[nextEvent_].obstacle.cells) || trapped;
    ++nextEvent_;
    dropped = true;
  }
  bus_.flush();
  for (auto& agent : agents_) agent->team().receive(bus_);
  // a repaired path is re-broadcast and its group re-coordinates from where everyone stands
  // (a robot alone too: its round is recorded with its trigger)
  // (also when a robot was trapped: it stands for good where the others may plan to pass)
  if (sense(dropped) || trapped) coordinate();
  // velocity layer, then physics, in `substeps_` sub-steps (physics_substeps.hpp): the
  // follower steers every sub-step and no robot moves more than a quarter of its size in one
  const double h = dt / substeps_;
  const double end = static_cast<double>(steps_ + 1) * dt;
  for (int k = 0; k < substeps_; ++k) {
    const double t = k == 0 ? now : now + k * h;
    const double tEnd = k + 1 == substeps_ ? end : now + (k + 1) * h;
    std::vector<Vec2> from(agents_.size());
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      const int id = static_cast<int>(i);
      from[i] = physics_->position(id);
      const Vec2 command = agents_[i]->robot().command(from[i], t, h);
      physics_->setVelocity(id, command);
      schedule_.record(t, id, from[i], command);
    }
    physics_->step(h);
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      const Vec2 at = physics_->position(static_cast<int>(i));
      RobotSummary& r = summary_.robots[i];
      r.pathLength += (at - from[i]).norm();
      agents_[i]->robot().settle(at);
      if (agents_[i]->robot().mode() == RobotMode::Arrived && !r.reachedGoal) {
        r.reachedGoal = true;
        r.arrivalTime = tEnd;
      }
    }
  }
  ++steps_;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const int id = static_cast<int>(i);
    const Vec2 after = physics_->position(id);
    RobotSummary& r = summary_.robots[i];
    const RobotMode mode = agents_[i]->robot().mode();
    // halts: intervals spent stopped before the goal
    if (stopped(mode) && haltStart_[i] < 0) haltStart_[i] = now;
    if (!stopped(mode) && haltStart_[i] >= 0) {
      r.halts.push_back({haltStart_[i], now});
      haltStart_[i] = -1.0;
    }
    if (recordTrace_ || traceSink_ != nullptr) {
      // the body's actual velocity at the end of the step (Box2D's after a contact)
      const TraceRow row{end, id, after, physics_->velocity(id), mode};
      if (traceSink_ != nullptr) traceSink_->row(row);
      if (recordTrace_) trace_.push_back(row);
    }
  }
  const bool allDone = std::all_of(agents_.begin(), agents_.end(),
                                   [](const auto& a) { return over(a->robot().mode()); });
  if (allDone) {
    const auto any = [&](RobotMode m) {
      return std::any_of(agents_.begin(), agents_.end(),
                         [m](const auto& a) { return a->robot().mode() == m; });
    };
    finish(any(RobotMode::Deadlocked)    ? "deadlock"
           : any(RobotMode::Trapped)     ? "trapped"
           : any(RobotMode::Unreachable) ? "unreachable"
                                         : "ok");
  } else if (steps_ >= maxSteps_) {
    finish("timeout");
  }
}

void Simulation::finish(const std::string& status) {
  finished_ = true;
  const double end = time();
  summary_.status = status;
  summary_.time = end;
  summary_.makespan = 0.0;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    RobotSummary& r = summary_.robots[i];
    if (haltStart_[i] >= 0) {
      r.halts.push_back({haltStart_[i], end});
      haltStart_[i] = -1.0;
    }
    r.unreachable = agents_[i]->robot().mode() == RobotMode::Unreachable;
    r.deadlocked = agents_[i]->robot().mode() == RobotMode::Deadlocked;
    r.trapped = agents_[i]->robot().mode() == RobotMode::Trapped;
    r.replans = agents_[i]->robot().replans();
    if (!r.reachedGoal) r.arrivalTime.reset();  // never arrived: no arrival time
    r.idleTime = 0.0;
    for (const HaltInterval& h : r.halts) r.idleTime += h.to - h.from;
    if (r.arrivalTime) summary_.makespan = std::max(summary_.makespan, *r.arrivalTime);
  }
  updateWaitsFor();
  summary_.robotRobotContacts = clampedCount(physics_->robotRobotContacts());
  summary_.robotObstacleContacts = clampedCount(physics_->robotObstacleContacts());
}

bool Simulation::trapUnder(const std::vector<Cell>& cells) {
  // trapped: the drop blocks the cell the robot's centre is in (its body is then mostly
  // inside the obstacle and it cannot leave); it halts for good and its body is held there
  bool any = false;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const int id = static_cast<int>(i);
    if (agents_[i]->robot().mode() == RobotMode::Trapped) continue;
    const Cell here = cellContaining(physics_->position(id));
    if (std::find(cells.begin(), cells.end(), here) == cells.end()) continue;
    agents_[i]->trap();
    physics_->freeze(id);
    if (haltStart_[i] < 0) haltStart_[i] = time();
    any = true;
  }
  return any;
}

std::vector<TimedPath> Simulation::schedule() const {
  std::vector<Vec2> positions;
  std::vector<double> sizes;
  for (std::size_t i = 0; i < world_.robots.size(); ++i) {
    positions.push_back(physics_->position(static_cast<int>(i)));
    sizes.push_back(world_.robots[i].size);
  }
  return schedule_.paths(time(), positions, sizes);
}

const RunSummary& Simulation::run() {
  while (!finished_) step();
  return summary_;
}

}  // namespace fleet
