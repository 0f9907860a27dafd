#pragma once

// How a world's robots coordinate (`coordination`): the move-cost weights of the coordination
// diagram, the search limits and the strategy. All that coordination reads of a world.

namespace fleet {

/// Weights of the coordination-diagram move cost (docs/design.md "Coordination diagram").
struct CoordinationSpec {
  double obstacle = 0.0;       ///< penalty next to collision states
  double distance = 1.0;       ///< weight of the N-dimensional step length
  double idle = 1.0;           ///< weight of halted-robot time
  double giveway = 0.0;        ///< weight of priority-weighted halted time
  double safetyMargin = 0.1;   ///< cells added to each footprint in the collision check
  int maxExactRobots = 4;      ///< larger groups use prioritised coordination
  int maxExpansions = 100000;  ///< an exact search stopped here falls back to prioritised
  /// How conflicts are resolved: waiting, detouring, whichever is cheaper, or not at all
  /// (`None`: every robot follows its own D* path; no messages, no coordination rounds).
  enum class Strategy { Combined, VelocityOnly, DetourOnly, None };
  Strategy strategy = Strategy::Combined;  ///< `strategy`: combined | velocity | detour | none
  double waitBound = 0.25;  ///< plan in space-time when waits stretch a group's makespan more
  int maxOrders = 32;       ///< `max_orders`: priority orders a space-time proposer tries
  int proposers = 2;        ///< `proposers`: agents per group that propose a space-time plan
};

}  // namespace fleet
