#pragma once

// How many physics sub-steps a simulation step takes, and when a world needs too many.
//
// No robot may move more than kSubstepFraction of its size (its size capped at
// kSubstepSizeCap, so the move stays at most half a cell) during one physics sub-step: then a
// robot cannot jump over an obstacle (at least a cell thick) or another robot between two
// sub-steps, Box2D sees every contact, and the path follower, which steers every sub-step,
// never cuts a corner by more than that. Each sim step is split into
//   n = max over robots of ceil(speed * dt / (kSubstepFraction * min(size, kSubstepSizeCap)))
// equal sub-steps (at least 1). The default worlds (dt = 1/60, speed ~1, size 0.8) need n = 1.
// Header-only so the world loader can reject a world at load (it does not link the sim).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <sstream>
#include <string>

#include "fleet/world/world_spec.hpp"

namespace fleet {

/// Most of its size a robot may move in one physics sub-step.
inline constexpr double kSubstepFraction = 0.25;
/// Sizes above this count as this much when sub-stepping (moves stay <= half a cell).
inline constexpr double kSubstepSizeCap = 2.0;
/// Most physics sub-steps per simulation step; a world that needs more is rejected.
inline constexpr double kMaxSubsteps = 1000.0;
/// Most physics sub-steps of a whole run (steps x sub-steps), the loader's step limit.
inline constexpr double kMaxPhysicsSteps = 1e8;

/// Sub-steps robot `r` needs per step of `dt` seconds (>= 1; may exceed kMaxSubsteps).
inline double substepsNeeded(const RobotSpec& r, double dt) {
  const double move = r.speed * dt;
  const double limit = kSubstepFraction * std::min(r.size, kSubstepSizeCap);
  if (!(move > 0.0) || !(limit > 0.0)) return 1.0;
  return std::max(1.0, std::ceil(move / limit - 1e-9));
}

/// The robot (index) that needs the most sub-steps, or -1 with no robots.
inline int substepDrivingRobot(const WorldSpec& world) {
  int worst = -1;
  double most = 0.0;
  for (std::size_t i = 0; i < world.robots.size(); ++i) {
    const double n = substepsNeeded(world.robots[i], world.sim.dt);
    if (n > most) {
      most = n;
      worst = static_cast<int>(i);
    }
  }
  return worst;
}

/// Sub-steps per simulation step for `world` (the most any robot needs, >= 1).
inline double physicsSubsteps(const WorldSpec& world) {
  const int worst = substepDrivingRobot(world);
  return worst < 0 ? 1.0
                   : substepsNeeded(world.robots[static_cast<std::size_t>(worst)], world.sim.dt);
}

/// Why `world`'s sim.dt is too coarse for its fastest robot (it would need more than
/// kMaxSubsteps sub-steps per step, or more than kMaxPhysicsSteps in sim.max_time), naming
/// dt and the robot's speed and size; nullopt when it is fine.
inline std::optional<std::string> substepProblem(const WorldSpec& world) {
  const int worst = substepDrivingRobot(world);
  if (worst < 0) return std::nullopt;
  const RobotSpec& r = world.robots[static_cast<std::size_t>(worst)];
  const double n = substepsNeeded(r, world.sim.dt);
  const double steps = std::ceil(world.sim.maxTime / world.sim.dt - 1e-9);
  if (n <= kMaxSubsteps && steps * n <= kMaxPhysicsSteps) return std::nullopt;
  std::ostringstream out;
  out.precision(6);
  out << "sim.dt " << world.sim.dt << " is too coarse for robot \"" << r.name << "\" (speed "
      << r.speed << ", size " << r.size << "): it moves " << r.speed * world.sim.dt
      << " cells per step and may move at most " << kSubstepFraction << " of its size per "
      << "physics sub-step, so each step would need " << n << " sub-steps";
  if (n > kMaxSubsteps)
    out << " (at most " << kMaxSubsteps << ")";
  else
    out << ", " << steps * n << " in sim.max_time (at most " << kMaxPhysicsSteps << ")";
  out << "; lower sim.dt or the robot's speed";
  return out.str();
}

}  // namespace fleet
