#pragma once

// Checking a team schedule (timed waypoints, linear motion in between) against itself and a
// grid map, exactly on the continuous motion: what `fleet check-schedule` runs.

#include <cstdint>
#include <optional>
#include <vector>

#include "fleet/coordination/timed_path.hpp"
#include "fleet/core/cell.hpp"
#include "fleet/core/grid.hpp"
#include "fleet/core/vec2.hpp"

namespace fleet {

/// The earliest thing wrong with a schedule.
struct ScheduleViolation {
  /// What went wrong.
  enum class Kind {
    Collision,  ///< two footprints (grown by the margin) overlap
    Blocked,    ///< a footprint overlaps a blocked cell
    Outside,    ///< a footprint leaves the grid
  };
  Kind kind = Kind::Collision;  ///< what went wrong
  int robotA = 0;               ///< TimedPath::robot of the (first) robot
  int robotB = -1;              ///< the other robot of a collision, else -1
  double time = 0.0;            ///< seconds: the earliest instant (infimum) it happens
  Vec2 place = Vec2::Zero();    ///< cells: the robot's centre, or both centres' midpoint
  Cell cell;                    ///< Blocked: the cell overlapped
};

/// The earliest violation of `robots` on `blocked` (1 = blocked; cell (x, y) is the square
/// [x-0.5, x+0.5] x [y-0.5, y+0.5]), or nullopt when there is none. Collisions are
/// firstOverlap(a, b, margin) for every pair; a robot's footprint (side `size`, no margin)
/// must never strictly overlap a blocked cell or reach outside the grid. Times start at 0:
/// before its first waypoint a robot stands on it, after its last it stays there. Ties go to
/// map violations (by robot order) before collisions (by pair order).
std::optional<ScheduleViolation> checkSchedule(const Grid<std::uint8_t>& blocked,
                                               const std::vector<TimedPath>& robots, double margin);

/// The earliest instant in [0, infinity) at which `robot` strictly overlaps a blocked cell
/// or leaves the grid, or nullopt (the map part of checkSchedule, for one robot).
std::optional<ScheduleViolation> firstMapViolation(const Grid<std::uint8_t>& blocked,
                                                   const TimedPath& robot);

}  // namespace fleet
