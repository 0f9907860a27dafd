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
  /// Drawn last, over everything without the depth test (collision markers stay visible
  /// inside the robot that reaches them).
  bool overlay = false;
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
  /// Half the width in cells that must stay visible (top-down; 0: none): a view wider than
  /// tall shows at least halfHeight, a narrower one widens halfHeight to keep this in view.
  double halfWidth = 0.0;
  double nearPlane = 0.1;    ///< clip distance
  double farPlane = 1000.0;  ///< clip distance
};

/// A rectangle of an image in pixels: x from the left, y from the top.
struct PixelRect {
  int x = 0;       ///< left column
  int y = 0;       ///< top row
  int width = 0;   ///< columns
  int height = 0;  ///< rows

  /// True when it covers no pixel.
  bool empty() const { return width <= 0 || height <= 0; }
  /// One past the right column.
  int right() const { return x + width; }
  /// One past the bottom row.
  int bottom() const { return y + height; }
  /// True when pixel (px, py) is inside.
  bool contains(int px, int py) const {
    return px >= x && px < right() && py >= y && py < bottom();
  }
  /// True when the two share a pixel.
  bool intersects(const PixelRect& o) const {
    return !empty() && !o.empty() && x < o.right() && o.x < right() && y < o.bottom() &&
           o.y < bottom();
  }
  /// True when `o` lies wholly inside.
  bool encloses(const PixelRect& o) const {
    return o.x >= x && o.y >= y && o.right() <= right() && o.bottom() <= bottom();
  }
};

/// One robot as the HUD lists and labels it.
struct HudRobot {
  std::string name;     ///< UTF-8
  Rgba color;           ///< its swatch
  std::string state;    ///< `moving`, `replanning`, `halted`, `arrived`, ...
  PixelRect footprint;  ///< where the robot's box lands in the image (labels go beside it)
};

/// What the HUD shows and where (drawn on the image after rendering, see drawHud).
struct SceneHud {
  std::string title;                 ///< the world's name
  std::string time;                  ///< e.g. `t = 10.0 s`
  std::vector<HudRobot> robots;      ///< in id order
  PixelRect panel;                   ///< the panel beside the map view; empty: no HUD
  PixelRect mapView;                 ///< the map view (labels stay inside it)
  bool labels = false;               ///< label each robot next to it in the map view
  std::vector<PixelRect> keepClear;  ///< robots' and goals' pixels: labels never cover them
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
  SceneHud hud;                             ///< panel and labels (not drawn by Renderer)
  SceneCamera camera;                       ///< the view
  PixelRect viewport;                       ///< where the view goes; empty: the whole image
  /// The floor's height field (shared between frames); null: the flat floor at z = 0.
  std::shared_ptr<const SceneTerrain> terrain;
};

/// The camera for a W x H grid: the report's 3/4 view from the south-west, or top-down. The
/// perspective view also fits floor heights from `minZ` to `maxZ` (cells; terrain) into a
/// view of the given aspect (width / height); the top-down view fits any aspect.
SceneCamera defaultCamera(int gridWidth, int gridHeight, SceneCamera::Kind kind, double minZ = 0.0,
                          double maxZ = 0.0, double aspect = 1.0);

/// Column-major 4x4 projection * view matrix for an image of the given aspect (w / h);
/// the GL renderer loads exactly this, so tests can predict pixels.
Eigen::Matrix4d viewProjection(const SceneCamera& camera, double aspect);

/// Where a world point lands in a width x height image: (column, row from the top), in
/// pixels; z of the result is the depth in [-1, 1] (outside means clipped).
Eigen::Vector3d projectToPixel(const SceneCamera& camera, int width, int height,
                               const Eigen::Vector3d& point);
/// Where a world point lands in an image whose view occupies `viewport` (image pixels).
Eigen::Vector3d projectToPixel(const SceneCamera& camera, const PixelRect& viewport,
                               const Eigen::Vector3d& point);
/// The pixels a box covers in an image whose view occupies `viewport` (the bounding
/// rectangle of its projected corners, rounded outwards).
PixelRect boxFootprint(const SceneCamera& camera, const PixelRect& viewport, const SceneBox& box);

}  // namespace fleet
