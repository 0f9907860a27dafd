#pragma once

// One agent per robot: its own belief map, its own D*, its own velocity layer, and what it
// heard from the others. Agents share nothing but messages on the bus.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "fleet/comms/message_bus.hpp"
#include "fleet/control/path_follower.hpp"
#include "fleet/coordination/collision_check.hpp"
#include "fleet/coordination/track.hpp"
#include "fleet/core/grid.hpp"
#include "fleet/core/vec2.hpp"
#include "fleet/planning/grid_planner.hpp"
#include "fleet/sensing/sensor.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet {

/// What a robot is doing.
enum class RobotMode : std::uint8_t {
  Moving,       ///< following its path at its fixed speed
  Halted,       ///< stopped before its goal (waiting)
  Arrived,      ///< at its goal
  Unreachable,  ///< its goal cannot be reached on what it knows: halted for good
};

/// Lower-case name of a mode as written in trace.csv (`moving`, `halted`, ...).
const char* toString(RobotMode mode);

/// A path an agent adopted, and why.
struct PathRecord {
  double time = 0.0;             ///< simulated seconds when it was made
  std::string reason;            ///< `initial` or `sensed`
  std::vector<Cell> cells;       ///< from the cell it planned from to the goal
  double cost = 0.0;             ///< D* cost of the path
  std::uint64_t expansions = 0;  ///< D* expansions spent making it
};

/// One robot's planner, belief and velocity layer.
class RobotAgent {
 public:
  /// The agent of robot `id` of `world`, believing the prior map.
  RobotAgent(int id, const WorldSpec& world);

  /// Robot id (index in WorldSpec::robots).
  int id() const { return id_; }
  /// Plans from the start cell and broadcasts the timed path (seed steps 1-2).
  void planInitial(double time, MessageBus& bus);
  /// Senses at `position` and, if the world differs from its belief, calls MODIFY-COST on
  /// the changed cells, repairs its plan from where it is and broadcasts the new path.
  /// Returns true when it repaired.
  bool senseAndRepair(const WorldProbe& world, const Vec2& position, double time, MessageBus& bus);
  /// Takes the messages delivered to it (other robots' paths and proposals).
  void receive(MessageBus& bus);
  /// Coordination round 1: broadcasts its remaining path from `position` at `time`.
  void broadcastRemainingPath(const Vec2& position, double time, MessageBus& bus);
  /// Coordination round 2 (seed steps 2-5): from the paths it heard, finds collisions, builds
  /// its group's coordination diagram, searches it with D* and broadcasts the proposal.
  void propose(const Vec2& position, double time, const CoordinationSpec& weights, MessageBus& bus);
  /// Coordination round 3 (seed step 6): adopts the minimum-J proposal for its group (ties:
  /// lowest proposer id) and turns its halts into time intervals. Returns the adopted J
  /// (0 when alone).
  double adopt();
  /// The velocity for the step from `time` to `time + dt` (cells/s): zero while a halt of the
  /// adopted profile covers `time`; marks arrival when the path is done.
  Vec2 command(const Vec2& position, double time, double dt);
  /// Halt intervals (absolute seconds) of the adopted profile.
  const std::vector<std::pair<double, double>>& plannedHalts() const { return plannedHalts_; }
  /// The proposal it adopted last (empty group when it had nobody to coordinate with).
  const ProposalMessage& adopted() const { return adopted_; }
  /// Its own last proposal (for coordination.png/json).
  const ProposalMessage& ownProposal() const { return ownProposal_; }
  /// Collisions its last round predicted if nobody waited (times from that round's start).
  const std::vector<CollisionFinding>& predictedCollisions() const { return predicted_; }
  /// The tracks of its group in the last round, in group order (what the diagram was built of).
  const std::vector<RobotTrack>& groupTracks() const { return groupTracks_; }

  /// Current mode.
  RobotMode mode() const { return mode_; }
  /// Every path it adopted, oldest first.
  const std::vector<PathRecord>& paths() const { return paths_; }
  /// Its belief map (1 = blocked).
  const Grid<std::uint8_t>& belief() const { return belief_; }
  /// The latest path each other robot broadcast, by sender id.
  const std::map<int, PathMessage>& othersPaths() const { return othersPaths_; }
  /// Repairs made after sensed changes.
  int replans() const { return replans_; }
  /// The velocity layer (its progress along the current path).
  const PathFollower& follower() const { return follower_; }

 private:
  // adopts a planned path: follower from `position`, record, broadcast
  // the path still ahead (just `position` once arrived or stuck)
  std::vector<Vec2> remaining(const Vec2& position) const;
  void followPath(const GridPlan& plan, const Vec2& position, double time, const char* reason,
                  MessageBus& bus);

  int id_;
  RobotSpec spec_;
  SensorSpec sensor_;
  Grid<std::uint8_t> belief_;
  std::unique_ptr<GridPlanner> planner_;
  PathFollower follower_;
  RobotMode mode_ = RobotMode::Moving;
  std::vector<PathRecord> paths_;
  std::map<int, PathMessage> othersPaths_;
  std::map<int, ProposalMessage> proposals_;  // by proposer, from the current round
  ProposalMessage ownProposal_;
  std::vector<RobotTrack> groupTracks_;
  std::vector<CollisionFinding> predicted_;
  ProposalMessage adopted_;
  std::vector<std::pair<double, double>> plannedHalts_;
  int replans_ = 0;
};

}  // namespace fleet
