#pragma once

// Turns the simulation's state into a Scene (plain data, no GL): the report's rviz figures.

#include <memory>
#include <string>
#include <vector>

#include "fleet/render/hud.hpp"
#include "fleet/render/scene.hpp"
#include "fleet/sim/simulation.hpp"

namespace fleet {

/// Builds frames of one run. The static geometry (map, listed obstacles, terrain) is computed
/// once. On terrain (perspective view) everything stands on the ground; top-down the floor is
/// hill-shaded and everything stays at z = 0. The image is split once (frameLayout) into the
/// map view, whose camera fits it, and the HUD panel.
class SceneBuilder {
 public:
  /// A builder for `sim`'s world seen through `view` in width x height images (0: the
  /// world's render.width / render.height).
  SceneBuilder(const Simulation& sim, SceneCamera::Kind view, int width = 0, int height = 0);

  /// The scene at the simulation's current time: floor, obstacles (static, hidden ones
  /// translucent until a robot senses them, drops once dropped), goals as larger translucent
  /// cubes, robots as cubes (outlined when halted), each robot's current path and the
  /// superseded ones render.paths asks for (in render.old_path_color or the robot's colour
  /// faded), and the HUD data (world, time, each robot's name, colour, state and footprint).
  Scene build() const;
  /// Height of the ground at (x, y) in cells as frames show it (0 unless perspective terrain).
  double groundAt(double x, double y) const;
  /// The camera of the map view.
  const SceneCamera& camera() const { return camera_; }
  /// Where the map view sits in the image.
  const PixelRect& viewport() const { return layout_.view; }
  /// Where the HUD panel sits in the image.
  const PixelRect& panel() const { return layout_.panel; }

 private:
  const Simulation& sim_;
  std::shared_ptr<const SceneTerrain> terrain_;  // null for flat worlds
  const SceneTerrain* raised_ = nullptr;         // terrain_ in perspective, else null
  SceneCamera camera_;
  FrameLayout layout_;
  bool labels_ = false;                // name labels beside robots (render.labels)
  std::vector<SceneBox> staticBoxes_;  // map cells and listed obstacles
};

/// A world colour as a scene colour with opacity `alpha`.
Rgba toRgba(const Rgb& c, float alpha = 1.0f);

}  // namespace fleet
