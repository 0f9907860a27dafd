#pragma once

// The coordination diagram of a group as a graph for the same Stentz D* engine as the grid
// (docs/design.md "Coordination diagram"). Axis i is time-indexed progress of robot i: index k
// means robot i has walked min(k * speed_i * dt, L_i); a move advances any non-empty subset of
// the unfinished robots by one index (the others halt for that step), taking dt seconds.
// States are generated lazily (collision tests are read from per-pair tables of size
// (L_i + 1) x (L_j + 1)): the full product of path lengths is never allocated.

#include <cstdint>
#include <limits>
#include <vector>

#include "fleet/coordination/track.hpp"
#include "fleet/world/coordination_spec.hpp"

namespace fleet {

/// A group's coordination diagram.
class CoordinationDiagram {
 public:
  /// Dense-free state id: the index tuple packed with mixed radix.
  using State = std::uint64_t;
  /// Cost of an impossible move.
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  /// The diagram of `tracks` (at most 8 robots; product of axis sizes < 2^63) with time step
  /// `dt` seconds and the world's coordination weights.
  CoordinationDiagram(std::vector<RobotTrack> tracks, const CoordinationSpec& weights, double dt);

  /// Number of robots (dimensions).
  int dimensions() const { return static_cast<int>(tracks_.size()); }
  /// Largest index of axis i (the robot has arrived there).
  int axisEnd(int i) const { return ends_[i]; }
  /// The tracks, in axis order.
  const std::vector<RobotTrack>& tracks() const { return tracks_; }
  /// Seconds per move.
  double dt() const { return dt_; }

  /// Packs an index tuple.
  State encode(const std::vector<int>& index) const;
  /// Unpacks a state.
  std::vector<int> decode(State s) const;
  /// The all-zero corner (everyone at its start).
  State origin() const { return 0; }
  /// The corner where everyone has arrived.
  State goal() const;
  /// Robot i's position in state s.
  Vec2 positionOf(State s, int i) const;
  /// True when some pair of robots collides in state s (footprints + safety margin).
  bool isCollision(State s) const;

  /// Calls f(y, cost of x -> y) for every move out of x.
  template <class F>
  void forEachSuccessor(State x, F&& f) const;
  /// Calls f(y, cost of y -> x) for every move into x.
  template <class F>
  void forEachPredecessor(State x, F&& f) const;
  /// Focussed D*'s heuristic: a consistent lower bound on the cost of going from `robot` to
  /// x — the straight N-dimensional distance, plus the idle and give-way cost of the halts the
  /// index differences force (a robot k indices behind the one that advanced most halted at
  /// least k moves, unless it has arrived); +infinity when x is not reachable from `robot`.
  double focus(State robot, State x) const;
  /// Cost of the move from x to y that advances exactly the robots in `moved` (bit i = robot
  /// i advances): infinity if y is a collision state or two robots meet during the move.
  double moveCost(State x, State y, unsigned moved) const;

 private:
  std::vector<RobotTrack> tracks_;
  CoordinationSpec weights_;
  double dt_;
  std::vector<int> ends_;
  std::vector<State> radix_;                 // place value of each axis
  std::vector<std::vector<double>> walked_;  // walked_[i][k]: distance at index k
  std::vector<std::vector<Vec2>> places_;    // places_[i][k]: position at index k
  // per pair (i < j, row-major) and index pair (ki, kj): bit 0 = collision there, bits 1-3 =
  // collision while i alone / j alone / both advance from there (sizes sum of pair products)
  std::vector<std::vector<std::uint8_t>> pairTable_;

  // the table of pair (i, j), i < j
  const std::vector<std::uint8_t>& pairTable(int i, int j) const {
    return pairTable_[static_cast<std::size_t>(i * dimensions() + j)];
  }

  // index of axis i in state s
  int indexOf(State s, int i) const {
    return static_cast<int>((s / radix_[i]) % static_cast<State>(ends_[i] + 1));
  }
  // robots that can advance from s (forward) or retreat into s (backward), as a bit mask
  unsigned movableMask(State s, bool forward) const;
  // x shifted by +1 (or -1) on every axis in `mask`
  State shifted(State x, unsigned mask, bool forward) const;
};

/// What the diagram search chose for a group.
struct VelocityProfile {
  /// Per robot (axis order): the moves (0-based step indices) during which it halts.
  std::vector<std::vector<int>> haltedSteps;
  std::vector<CoordinationDiagram::State> states;  ///< the path through the diagram (exact)
  double performanceIndex = 0.0;                   ///< J: the sum of move costs
  bool found = false;                              ///< false when no monotone path exists
  bool limitReached = false;     ///< the search stopped at its expansion limit (found false)
  std::uint64_t expansions = 0;  ///< D* PROCESS-STATE calls spent
};

/// Searches the diagram with Focussed D* from the goal corner to `from` (default the origin)
/// and reads off the velocity profile; gives up after `limit` expansions (limitReached).
VelocityProfile planVelocityProfile(
    const CoordinationDiagram& diagram, CoordinationDiagram::State from = 0,
    std::uint64_t limit = std::numeric_limits<std::uint64_t>::max());

/// J of a given path through the diagram recomputed move by move (for tests and checks).
double profileCost(const CoordinationDiagram& diagram,
                   const std::vector<CoordinationDiagram::State>& states);

template <class F>
void CoordinationDiagram::forEachSuccessor(State x, F&& f) const {
  const unsigned movable = movableMask(x, true);
  for (unsigned sub = movable; sub != 0; sub = (sub - 1) & movable) {
    const State y = shifted(x, sub, true);
    f(y, moveCost(x, y, sub));
  }
}

template <class F>
void CoordinationDiagram::forEachPredecessor(State x, F&& f) const {
  const unsigned movable = movableMask(x, false);
  for (unsigned sub = movable; sub != 0; sub = (sub - 1) & movable) {
    const State y = shifted(x, sub, false);
    f(y, moveCost(y, x, sub));
  }
}

}  // namespace fleet
