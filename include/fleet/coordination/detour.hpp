#pragma once

// Detour + velocity control (DESIGN.md "Detour + velocity control"): which robot of a group
// that waiting cannot serve (no profile) or serves badly (long waits) should re-plan around
// the others' paths.

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fleet/coordination/team_coordination.hpp"

namespace fleet {

/// A detour to try: `robot` re-plans its path avoiding the paths of `avoid`.
struct DetourChoice {
  int robot = -1;          ///< who detours
  std::vector<int> avoid;  ///< whose paths it avoids (ascending ids)
  std::string reason;      ///< `no_profile`, `long_wait` or `conflict` (strategy detour)
  bool operator==(const DetourChoice&) const = default;
};

/// The next detour to try in `plan` (built from `tracks`), skipping robots in `tried`: the
/// first group (by lowest id) that has no profile, or (strategy combined) whose waits stretch
/// its makespan by more than weights.waitBound, or (strategy detour) any conflict. Its
/// blocking pair is the first predicted collision whose two robots have no profile on their
/// own (else the first collision of its most-halted robot); the lower-priority robot of the
/// pair detours first (ties: the higher id), then the other. Nothing with strategy velocity.
std::optional<DetourChoice> chooseDetour(const TeamPlan& plan,
                                         const std::vector<RobotTrack>& tracks,
                                         const CoordinationSpec& weights,
                                         const std::set<int>& tried);

/// Whether the plan with a detour (`candidate`) replaces `current`: strategy combined, the
/// better plan (fewer blocked robots, then lower J); strategy detour, also whenever it leaves
/// fewer robots in conflict.
bool acceptDetour(const TeamPlan& candidate, const TeamPlan& current,
                  const CoordinationSpec& weights);

/// The team plan with the robots of blocked groups parked where they stand (tracks of one
/// point), repeated until every group has a profile (or nothing more can be parked);
/// `blocked` receives the groups that had no profile, as they were before parking; `cache`
/// as for coordinateTeam.
TeamPlan planWithDeadlocksParked(std::vector<RobotTrack> tracks, const CoordinationSpec& weights,
                                 std::vector<TeamGroup>& blocked, GroupCache* cache = nullptr);

}  // namespace fleet
