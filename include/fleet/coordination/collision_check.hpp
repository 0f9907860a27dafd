#pragma once

// Collision check between timed paths (docs/design.md "Timed paths and collisions"): robots moving
// without halting from t = 0 at their fixed speeds, footprints as squares, exact on continuous
// positions.

#include <cstddef>
#include <utility>
#include <vector>

#include "fleet/coordination/track.hpp"

namespace fleet {

/// Teams at least this large find their candidate pairs by hashing space and time into
/// buckets (findCollisions here, the team coordination's meeting pairs); smaller teams check
/// every pair, which costs less than the hashing.
constexpr std::size_t kPairHashingFrom = 16;

/// A predicted collision between two robots.
struct CollisionFinding {
  /// What kind of meeting it is.
  enum class Kind {
    Vertex,     ///< the same cell at the same time (the report's case)
    Swap,       ///< the two exchange cells (head-on along the same edge)
    Footprint,  ///< footprints overlap between neighbouring cells
  };
  int robotA = 0;               ///< lower robot id
  int robotB = 0;               ///< higher robot id
  Kind kind = Kind::Footprint;  ///< classification
  double start = 0.0;           ///< first time the footprints overlap (s)
  double end = 0.0;             ///< last time they overlap (s); +infinity if they still overlap
                                ///< once both have arrived
  double deepest = 0.0;         ///< time of deepest overlap in [start, end] (s): the least
                                ///< Chebyshev distance of the centres (earliest if tied)
  Vec2 place;                   ///< midpoint of the two robots at `deepest` (cells)
};

/// Every pair of tracks whose footprints overlap at some time when both move at their speed
/// from t = 0 (a robot that has arrived stays at its last point); one finding per pair and
/// overlap interval, sorted by (robotA, robotB, start). Exact: relative motion is piecewise
/// linear, so each piece's overlap interval is solved in closed form.
std::vector<CollisionFinding> findCollisions(const std::vector<RobotTrack>& tracks,
                                             double safetyMargin);

/// The same check for one pair where robot b starts `delay` seconds late (a test helper for
/// "one robot waits" profiles and for the diagram).
std::vector<CollisionFinding> findPairCollisions(const RobotTrack& a, const RobotTrack& b,
                                                 double safetyMargin, double delayB = 0.0);

/// Groups of robots whose tracks interact (connected components of the pairwise-conflict
/// graph), each sorted by id, groups sorted by their lowest id; robots in no conflict form
/// groups of one.
std::vector<std::vector<int>> conflictGroups(int robotCount,
                                             const std::vector<CollisionFinding>& findings);

/// A box of space (cells) over a window of time (any unit) that an item stays inside.
struct SweptBox {
  Vec2 lo;          ///< lower corner
  Vec2 hi;          ///< upper corner
  double t0 = 0.0;  ///< window start
  double t1 = 0.0;  ///< window end (finite)
};

/// Spatial hashing for the conflict search: the pairs (i < j, ascending) of items whose boxes
/// (boxes[i], closed) share a bucket of `cell` x `cell` cells and `slot` time units. Every
/// pair with two boxes that intersect in space and time is among them (callers check the
/// candidates exactly): items far apart in space or time are never paired.
std::vector<std::pair<std::size_t, std::size_t>> nearPairs(
    const std::vector<std::vector<SweptBox>>& boxes, double cell, double slot);

/// Human-readable name of a kind (`vertex`, `swap`, `footprint`).
const char* toString(CollisionFinding::Kind kind);

}  // namespace fleet
