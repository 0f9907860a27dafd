#pragma once

// Turns the simulation's state into a Scene (plain data, no GL): the report's rviz figures.

#include <memory>
#include <string>
#include <vector>

#include "fleet/render/scene.hpp"
#include "fleet/sim/simulation.hpp"

namespace fleet {

/// Builds frames of one run. The static geometry (map, listed obstacles, terrain) is computed
/// once. On terrain (perspective view) everything stands on the ground; top-down the floor is
/// hill-shaded and everything stays at z = 0.
class SceneBuilder {
 public:
  /// A builder for `sim`'s world seen through `view`.
  SceneBuilder(const Simulation& sim, SceneCamera::Kind view);

  /// The scene at the simulation's current time: floor, obstacles (static, hidden ones
  /// translucent until a robot senses them, drops once dropped), goals as larger translucent
  /// cubes, robots as cubes (outlined when halted), each robot's current path and its
  /// superseded paths faded, and the HUD (world, time, each robot's state).
  Scene build() const;
  /// Height of the ground at (x, y) in cells as frames show it (0 unless perspective terrain).
  double groundAt(double x, double y) const;

 private:
  const Simulation& sim_;
  std::shared_ptr<const SceneTerrain> terrain_;  // null for flat worlds
  const SceneTerrain* raised_ = nullptr;         // terrain_ in perspective, else null
  SceneCamera camera_;
  std::vector<SceneBox> staticBoxes_;  // map cells and listed obstacles
};

/// A world colour as a scene colour with opacity `alpha`.
Rgba toRgba(const Rgb& c, float alpha = 1.0f);

}  // namespace fleet
