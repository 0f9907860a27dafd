#pragma once

// A frame as plain data: what to draw, not how (testable without OpenGL). World units are
// cells: x right, y up (the world's axes), z up out of the floor; cell (x, y) is the unit
// square centred on (x, y) at z = 0.

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace fleet {

struct SceneTerrain;  // fleet/render/terrain.hpp

/// A colour with opacity, each channel 0..1.
struct Rgba {
  float r = 0, g = 0, b = 0;  ///< colour
  float a = 1;                ///< opacity (1 = opaque)
};

/// An axis-aligned box (robots, goals, obstacles, collision markers).
struct SceneBox {
  Eigen::Vector3d centre{0, 0, 0};  ///< cells
  Eigen::Vector3d size{1, 1, 1};    ///< full extents along x, y, z (cells)
  Rgba color;                       ///< fill; a < 1 is drawn translucent after opaque things
  bool outlined = false;            ///< draw dark edges too (halted robots use a ring)
};

/// A polyline slightly above the floor (paths).
struct SceneLine {
  std::vector<Eigen::Vector3d> points;  ///< cells
  Rgba color;                           ///< a < 1 for faded (superseded) paths
  float width = 3.0f;                   ///< pixels at 800x800, scaled with the image
};

/// How the scene is seen.
struct SceneCamera {
  /// Projection kinds.
  enum class Kind { Perspective, Top };
  Kind kind = Kind::Perspective;    ///< 3/4 perspective (the report's rviz view) or top-down
  Eigen::Vector3d eye{0, 0, 10};    ///< camera position (perspective)
  Eigen::Vector3d target{0, 0, 0};  ///< point looked at
  Eigen::Vector3d up{0, 0, 1};      ///< up direction (perspective)
  double fovYDegrees = 40.0;        ///< vertical field of view (perspective)
  double halfHeight = 10.0;         ///< half the visible height in cells (top-down)
  double nearPlane = 0.1;           ///< clip distance
  double farPlane = 1000.0;         ///< clip distance
};

/// Everything a frame shows.
struct Scene {
  int gridWidth = 0;                        ///< floor cells along x
  int gridHeight = 0;                       ///< floor cells along y
  Rgba background{0.18f, 0.19f, 0.21f, 1};  ///< outside the floor
  Rgba floor{0.86f, 0.87f, 0.88f, 1};       ///< floor cells
  Rgba gridLine{0.62f, 0.64f, 0.67f, 1};    ///< lines between cells
  std::vector<SceneBox> boxes;              ///< drawn opaque first, then translucent
  std::size_t staticBoxCount = 0;           ///< boxes[0, n) are the same every frame (cached)
  std::vector<SceneLine> lines;             ///< drawn after opaque boxes
  std::vector<std::string> hud;             ///< text lines, top-left, first line larger
  SceneCamera camera;                       ///< the view
  /// The floor's height field (shared between frames); null: the flat floor at z = 0.
  std::shared_ptr<const SceneTerrain> terrain;
};

/// The camera for a W x H grid: the report's 3/4 view from the south-west, or top-down. The
/// perspective view also fits floor heights from `minZ` to `maxZ` (cells; terrain).
SceneCamera defaultCamera(int gridWidth, int gridHeight, SceneCamera::Kind kind, double minZ = 0.0,
                          double maxZ = 0.0);

/// Column-major 4x4 projection * view matrix for an image of the given aspect (w / h);
/// the GL renderer loads exactly this, so tests can predict pixels.
Eigen::Matrix4d viewProjection(const SceneCamera& camera, double aspect);

/// Where a world point lands in a width x height image: (column, row from the top), in
/// pixels; z of the result is the depth in [-1, 1] (outside means clipped).
Eigen::Vector3d projectToPixel(const SceneCamera& camera, int width, int height,
                               const Eigen::Vector3d& point);

}  // namespace fleet
