#pragma once

// The answers every agent of a run computes from the same messages, computed once per round
// and shared (a pure function of its key: sharing changes no result, only the work).

#include <cstdint>
#include <string>
#include <vector>

#include "fleet/coordination/collision_check.hpp"
#include "fleet/coordination/grid_fallback.hpp"
#include "fleet/coordination/local_round.hpp"
#include "fleet/coordination/spacetime_team.hpp"
#include "fleet/coordination/track.hpp"
#include "fleet/core/grid.hpp"
#include "fleet/core/memo.hpp"

namespace fleet {

/// The waits-only team plan of strategy `velocity` (robots of groups without a profile parked).
struct VelocityPlan {
  std::vector<CollisionFinding> predicted;  ///< collisions if nobody waited
  TeamPlan plan;                            ///< planWithDeadlocksParked of every track
  std::vector<TeamGroup> blocked;           ///< the groups that had no profile
};

/// What the whole team's fallback is planned from, as the round's messages give it: every
/// movable robot, and the cells the robots' maps block (or robots halted for good stand in).
struct FallbackInputs {
  std::vector<FallbackRobot> robots;  ///< the movable robots, in track order
  Grid<std::uint8_t> others;          ///< cells some robot's map blocks or a halted robot holds
  Grid<std::uint8_t> blocked;         ///< those cells or the shared prior's
  std::string key;                    ///< the robots' bytes (for the plan's memo key)
};

/// Answers every agent computes from the same messages, computed once per round (a pure
/// function of its key: sharing it changes no result, only the work). Keys are exact: the
/// bytes of every input, or the identity of the immutable bus payloads the inputs are (one
/// payload is one content: agents that heard the same messages ask with the same key).
struct TeamMemos {
  SharedMemo<std::vector<RobotTrack>> tracks;  ///< every robot's track, from the round's paths
  SharedMemo<TeamSplit> splits;                ///< the waits-only plan and the space-time group
  SharedMemo<VelocityPlan> velocity;           ///< strategy velocity's team plan
  SharedMemo<FallbackPlan> fallbacks;          ///< the complete fallback for the whole team
  SharedMemo<FallbackInputs> fallbackInputs;   ///< what the fallback is planned from
  SharedMemo<TeamPlan> parked;    ///< the waits-only plan with a deadlocked group parked
  SharedMemo<LocalRound> locals;  ///< the scope of a round after repairs and its plan
  /// Forgets every answer (at the start of a round).
  void clear() {
    tracks.clear();
    splits.clear();
    velocity.clear();
    fallbacks.clear();
    fallbackInputs.clear();
    parked.clear();
    locals.clear();
  }
};

}  // namespace fleet
