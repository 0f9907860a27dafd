#pragma once

// Reliable broadcast between agents: the only thing agents share.

#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "fleet/coordination/group_coordination.hpp"
#include "fleet/coordination/plan_method.hpp"
#include "fleet/coordination/timed_path.hpp"
#include "fleet/core/vec2.hpp"
#include "fleet/planning/grid_planner.hpp"

namespace fleet {

/// A waypoint of a timed path: where, and when the robot will be there moving at its fixed
/// speed (cumulative distance / speed, from the time the path was made).
struct TimedWaypoint {
  Vec2 position;      ///< cell units
  double time = 0.0;  ///< simulated seconds
};

/// "This is my path from now on" (seed step 2).
struct PathMessage {
  std::vector<TimedWaypoint> path;  ///< from the sender's current position to its goal
  double speed = 0.0;               ///< cells/s
  double size = 0.0;                ///< footprint side, cells
  double priority = 1.0;            ///< importance (give-way weight)
  bool replanned = false;           ///< true when it repairs an earlier path
  bool detourCandidate = false;     ///< an offered detour, not yet adopted
  // what a space-time planner needs to plan the sender (seed step 2, extended)
  Cell anchor;                            ///< the cell it plans from
  int heading = GridGraph::kNoHeading;    ///< the heading it enters `anchor` with
  bool movable = true;                    ///< false when it is halted for good (unreachable)
  std::shared_ptr<const CostToGo> model;  ///< its map and exact cost to go (immutable)
  TimedPath schedule;       ///< its plan from now on, halts included (what it will do)
  bool repaired = false;    ///< it repaired its path since the last coordination round
  bool onSchedule = false;  ///< its plan came from space-time planning (not waits only)
  bool touched = false;     ///< repaired or trapped since the last round, or deadlocked
  std::vector<int> group;   ///< robot ids it was coordinated with in the last round
};

/// "For my group, halt like this; it costs J" (seed steps 4-5): a velocity-profile proposal.
struct ProposalMessage {
  std::vector<int> group;                     ///< robot ids of the group, ascending
  bool found = false;                         ///< false when no collision-free profile exists
  double performanceIndex = 0.0;              ///< J of the profile
  double startTime = 0.0;                     ///< when step 0 of the profile begins (s)
  double stepSeconds = 0.0;                   ///< duration of one diagram move (s)
  std::vector<std::vector<int>> haltedSteps;  ///< per group member: the moves it halts in
  PlanMethod method = PlanMethod::Alone;      ///< which planner made it
  CoordinationMethod search = CoordinationMethod::None;  ///< the diagram's search (Diagram)
  std::string reason;  ///< why the fallback was taken (else empty); {k} = reasonRobots[k]
  std::vector<int> reasonRobots;     ///< robot ids the reason names (named only in outputs)
  bool deadlocked = false;           ///< the sender's group has no profile even after detours
  std::vector<TimedPath> schedules;  ///< space-time proposals: per group member, its schedule
  int ordersTried = 0;               ///< priority orders its space-time search tried
  bool abstained = false;            ///< the sender computed no proposal (not a proposer)
};

/// Any message on the bus.
using MessageBody = std::variant<PathMessage, ProposalMessage>;

/// A message with its sender and the time it was sent.
struct Envelope {
  int sender = 0;              ///< robot id
  double sentAt = 0.0;         ///< simulated seconds
  std::uint64_t sequence = 0;  ///< global send order (ties broken deterministically)
  /// The payload, immutable and shared by every receiver (a broadcast is not copied per
  /// receiver: a thousand robots hearing a thousand paths hold each path once).
  std::shared_ptr<const MessageBody> body;
};

/// A reliable broadcast bus: every message reaches every other agent, in send order, at the
/// next delivery (the next simulation step). Nothing is lost, duplicated or reordered.
class MessageBus {
 public:
  /// A bus for `agents` agents (ids 0..agents-1).
  explicit MessageBus(int agents);
  /// Queues a message from `sender` for every other agent; returns the shared payload (what
  /// every receiver will hold).
  std::shared_ptr<const MessageBody> broadcast(int sender, double time, MessageBody body);
  /// Makes everything broadcast so far deliverable (called once per step by the loop).
  void flush();
  /// Takes the delivered messages addressed to `receiver`, in send order.
  std::vector<Envelope> receive(int receiver);
  /// Messages broadcast so far.
  std::uint64_t sent() const { return sequence_; }

 private:
  int agents_;
  std::uint64_t sequence_ = 0;
  std::vector<Envelope> pending_;               // broadcast, not yet flushed
  std::vector<std::vector<Envelope>> inboxes_;  // per receiver, delivered
};

}  // namespace fleet
