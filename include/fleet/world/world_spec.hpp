#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fleet/core/cell.hpp"
#include "fleet/core/grid.hpp"
#include "fleet/world/color.hpp"
#include "fleet/world/coordination_spec.hpp"
#include "fleet/world/grid_cost_spec.hpp"

namespace fleet {

/// Fixed-step simulation settings.
struct SimSpec {
  double dt = 1.0 / 60.0;    ///< seconds per physics step
  double maxTime = 300.0;    ///< seconds of simulated time before status `timeout`
  double sensorRate = 10.0;  ///< sensing passes per simulated second (and at every drop)
};

/// Expectations about one robot's run (`expect.robots.NAME`); unset fields are not checked.
struct RobotExpectSpec {
  std::string name;                      ///< robot name (must exist)
  std::optional<bool> reachesGoal;       ///< `reaches_goal`
  std::optional<double> maxArrivalTime;  ///< `max_arrival_time`, seconds
  std::optional<double> maxIdleTime;     ///< `max_idle_time`, seconds
  std::optional<int> minReplans;         ///< `min_replans`
  std::optional<int> maxReplans;         ///< `max_replans`
};

/// A closed interval [lo, hi] of an expectation (`[lo, hi]` in the file, lo <= hi).
struct ExpectRange {
  double lo = 0.0;  ///< lower bound, inclusive
  double hi = 0.0;  ///< upper bound, inclusive
};

/// `expect.halts[i]`: the robot has a halt starting within `from` and lasting within `duration`.
struct HaltExpectSpec {
  std::string robot;                    ///< robot name (must exist)
  std::optional<ExpectRange> from;      ///< `from`: start time, seconds (unset: any)
  std::optional<ExpectRange> duration;  ///< `duration`: seconds (unset: any)
};

/// `expect.arrives`: the robot reaches its goal, at a time within [after, before].
struct ArrivalExpectSpec {
  std::string robot;             ///< robot name (must exist)
  std::optional<double> before;  ///< `before`: arrival time at most this, seconds
  std::optional<double> after;   ///< `after`: arrival time at least this, seconds
};

/// `expect.waits_for.NAME`: the robot's summary `waits_for` holds exactly these robots.
struct WaitsForExpectSpec {
  std::string robot;                ///< robot name (must exist)
  std::vector<std::string> robots;  ///< the robots it yields to (any order; empty: nobody)
};

/// `expect.detours.NAME`: the robot's summary `detours` count lies in [min, max].
struct DetourExpectSpec {
  std::string robot;  ///< robot name (must exist)
  int min = 0;        ///< at least this many
  int max = 0;        ///< at most this many
};

/// A world's regression expectations (`expect:`), checked by `fleet run --check`.
struct ExpectSpec {
  bool present = false;                         ///< true when the world has an `expect:` block
  std::optional<std::string> status;            ///< `status`: ok|timeout|unreachable|deadlock
  std::optional<bool> allArrive;                ///< `all_arrive`
  std::optional<double> maxMakespan;            ///< `max_makespan`, seconds
  std::optional<int> maxRobotRobotContacts;     ///< `robot_robot_contacts` (at most)
  std::optional<int> maxRobotObstacleContacts;  ///< `robot_obstacle_contacts` (at most)
  std::vector<RobotExpectSpec> robots;          ///< per-robot expectations, in file order
  std::vector<HaltExpectSpec> halts;            ///< `halts`, in file order
  std::vector<ArrivalExpectSpec> arrives;       ///< `arrives`, in file order
  std::vector<WaitsForExpectSpec> waitsFor;     ///< `waits_for`, in file order
  std::vector<DetourExpectSpec> detours;        ///< `detours`, in file order
};

/// Frame output settings.
struct RenderSpec {
  int width = 800;                   ///< pixels
  int height = 800;                  ///< pixels
  double fps = 10.0;                 ///< frames per simulated second
  std::string view = "perspective";  ///< `perspective` or `top`
  /// `old_path_color`: superseded paths' colour; none: each robot's own colour, faded.
  std::optional<Rgb> oldPathColor;
  /// `paths`: which of a robot's paths frames draw: `first_and_current` (its first path, faded,
  /// and the current one), `all` (every superseded path too) or `current`.
  std::string paths = "first_and_current";
  /// `labels`: a name label beside each robot: `auto` (top view, at most 30 robots), `true`,
  /// `false`.
  std::string labels = "auto";
};

/// A set of obstacle cells with a display colour.
struct ObstacleSpec {
  std::vector<Cell> cells;   ///< cells covered, in the order listed (rect: row-major)
  Rgb color{128, 128, 128};  ///< display colour
};

/// An obstacle that appears (is dropped) at a simulated time.
struct DropEvent {
  double at = 0.0;        ///< seconds after the start
  ObstacleSpec obstacle;  ///< what appears
};

/// One robot of the team.
struct RobotSpec {
  std::string name;          ///< unique name
  Rgb color;                 ///< display colour
  Cell start;                ///< start cell
  Cell goal;                 ///< goal cell
  double speed = 1.0;        ///< cells per second, > 0
  double size = 0.8;         ///< side of the square footprint, cells, > 0
  double priority = 1.0;     ///< importance; higher gives way less; >= 0
  double sensorRange = 3.0;  ///< cells, >= 0
  bool lineOfSight = true;   ///< `line_of_sight`: cells behind obstacles are not sensed
};

/// A validated world: immutable once loaded (docs/design.md "World file").
struct WorldSpec {
  std::string name;                     ///< world name (defaults to the file's stem)
  std::string sourcePath;               ///< file it was loaded from
  std::string mapPath;                  ///< resolved MovingAI map path, empty if none
  std::string heightmapPath;            ///< resolved terrain.heightmap.png path, empty if none
  std::string scenarioPath;             ///< resolved MovingAI .scen path, empty if none
  double cellSize = 1.0;                ///< metres per cell, > 0
  Grid<std::uint8_t> blocked;           ///< prior map: 1 where the map or `obstacles` block a cell
  std::vector<ObstacleSpec> obstacles;  ///< listed static obstacles (prior map)
  std::vector<ObstacleSpec> hiddenObstacles;  ///< true world only, to be sensed
  std::vector<DropEvent> events;              ///< obstacles dropped mid-run, sorted by time
  Grid<double> elevation;         ///< metres per cell, same shape as `blocked`; zeros if none
  std::vector<RobotSpec> robots;  ///< in file order; robot id = index
  GridWeights weights;            ///< grid cost weights
  CoordinationSpec coordination;  ///< coordination cost weights
  SimSpec sim;                    ///< simulation settings
  RenderSpec render;              ///< frame settings
  ExpectSpec expect;              ///< regression expectations (may be absent)

  /// Grid width in cells.
  int width() const { return blocked.width(); }
  /// Grid height in cells.
  int height() const { return blocked.height(); }
};

}  // namespace fleet
