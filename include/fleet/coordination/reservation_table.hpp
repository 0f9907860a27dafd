#pragma once

// The fixed schedules a space-time planner must keep clear of, indexed by cell: every linear
// piece of every schedule (and each robot parked at its end for good) is registered in the
// cells near which its footprint could touch another robot's. Queries answer, for a robot of
// a given size, when it may not stand at a point and when it may not start a straight move.

#include <cstdint>
#include <limits>
#include <vector>

#include "fleet/coordination/timed_path.hpp"
#include "fleet/core/cell.hpp"
#include "fleet/core/vec2.hpp"

namespace fleet {

/// +infinity as a time: the end of a parked piece or the last safe interval, and "no safe
/// departure" (what the table's queries return when there is none).
inline constexpr double kNever = std::numeric_limits<double>::infinity();

/// An open time interval (lo, hi); hi may be +infinity.
struct TimeInterval {
  double lo = 0.0;  ///< start (s)
  double hi = 0.0;  ///< end (s)
};

/// One linear piece of a fixed schedule: from `from` at t0 to `to` at t1 (t1 = +infinity and
/// from = to for a robot parked for good).
struct Reservation {
  int robot = 0;      ///< whose
  double size = 0.8;  ///< footprint side (cells)
  Vec2 from;          ///< position at t0
  Vec2 to;            ///< position at t1
  double t0 = 0.0;    ///< start (s)
  double t1 = 0.0;    ///< end (s), +infinity when parked
};

/// Fixed schedules by cell, with the collision predicate of the collision check (square
/// footprints plus `margin`, strict) and a time pad on every unsafe interval.
class ReservationTable {
 public:
  /// A table for a width x height grid; `maxSize` bounds every robot's size (the planned
  /// ones' too); `pad` seconds are added on both sides of every unsafe interval.
  ReservationTable(int width, int height, double margin, double maxSize, double pad);

  /// Registers a schedule (its pieces from its first waypoint on, and its parking after the
  /// last waypoint).
  void add(const TimedPath& path);
  /// Registers a schedule's pieces only (no parking after its last waypoint).
  void addUntilEnd(const TimedPath& path);

  /// Unsafe times (sorted, merged) for a robot of side `size` standing still at `q`.
  std::vector<TimeInterval> unsafeStanding(const Vec2& q, double size) const;
  /// Unsafe departure times (sorted, merged) for a robot of side `size` moving in a straight
  /// line from q0 to q1 in `duration` seconds, among departures in [from, until] (outside it
  /// the answer may be incomplete).
  std::vector<TimeInterval> unsafeDepartures(const Vec2& q0, const Vec2& q1, double duration,
                                             double size, double from = -1e300,
                                             double until = 1e300) const;
  /// The earliest departure in [lo, hi) for that move that is safe, +infinity if none (the
  /// same predicate as unsafeDepartures; scans the schedules in time order and stops early).
  double earliestDeparture(const Vec2& q0, const Vec2& q1, double duration, double size, double lo,
                           double hi) const;
  /// Robots whose schedules made some interval of the last queries unsafe (cleared by
  /// clearBlockers()).
  const std::vector<int>& blockers() const { return blockers_; }
  /// Queries from now on ignore the schedules of robot `robot` (its own); -1 ignores none.
  void setSelf(int robot) const { self_ = robot; }
  /// Forgets the recorded blockers.
  void clearBlockers() const;

  /// Safety margin (cells).
  double margin() const { return margin_; }
  /// Number of pieces registered.
  std::size_t size() const { return pieces_.size(); }

 private:
  void addPiece(const Reservation& r);
  // unsafe departures for the move against one piece, as (lo, hi) padded; false if none
  bool unsafeFor(const Reservation& r, const Vec2& q0, const Vec2& w, double duration, double size,
                 double& lo, double& hi) const;
  void note(int robot) const;
  int cellIndex(Cell c) const { return c.y * width_ + c.x; }
  bool inside(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }

  int width_;
  int height_;
  double margin_;
  double maxSize_;
  double pad_;
  std::vector<Reservation> pieces_;
  struct CellEntry {  // a piece near a cell, with its time span (for a tight scan)
    double t0;
    double t1;
    std::uint32_t piece;
  };
  std::vector<std::vector<CellEntry>> byCell_;            // pieces near each cell, by t0
  std::vector<std::vector<std::uint32_t>> parkedByCell_;  // robots parked for good near it
  std::vector<double> longest_;                           // longest finite piece per cell
  mutable std::vector<std::uint32_t> stamp_;              // per piece: query that saw it last
  mutable std::uint32_t query_ = 0;
  mutable std::vector<int> blockers_;
  mutable int self_ = -1;
  mutable std::vector<std::uint8_t> isBlocker_;  // per robot id
};

/// Merges intervals into sorted disjoint ones (touching intervals stay apart).
void mergeIntervals(std::vector<TimeInterval>& intervals);

}  // namespace fleet
