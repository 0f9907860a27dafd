#include "fleet/render/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fleet {
namespace {

TEST(Scene, CameraTargetProjectsToImageCentre) {
  for (auto kind : {SceneCamera::Kind::Perspective, SceneCamera::Kind::Top}) {
    const SceneCamera camera = defaultCamera(21, 21, kind);
    const Eigen::Vector3d p = projectToPixel(camera, 800, 600, camera.target);
    EXPECT_NEAR(p.x(), 400.0, 1e-6);
    EXPECT_NEAR(p.y(), 300.0, 1e-6);
    EXPECT_GT(p.z(), -1.0);
    EXPECT_LT(p.z(), 1.0);
  }
}

TEST(Scene, TopViewPutsRowZeroAtTheBottomAndColumnZeroLeft) {
  const SceneCamera camera = defaultCamera(21, 11, SceneCamera::Kind::Top);
  const Eigen::Vector3d first = projectToPixel(camera, 800, 800, {0, 0, 0});
  const Eigen::Vector3d last = projectToPixel(camera, 800, 800, {20, 10, 0});
  // Cell (0, 0): left, bottom rows; cell (W-1, H-1): right, upper rows.
  EXPECT_LT(first.x(), 100.0);
  EXPECT_GT(first.y(), 400.0);
  EXPECT_GT(last.x(), 700.0);
  EXPECT_LT(last.y(), 400.0);
  // The whole floor is visible with the 0.75-cell margin: halfWidth = 21/2 + 0.75 sets the
  // scale of a square image (halfHeight = 11/2 + 0.75 would cut the sides off).
  EXPECT_DOUBLE_EQ(camera.halfWidth, 11.25);
  EXPECT_DOUBLE_EQ(camera.halfHeight, 6.25);
  const Eigen::Vector3d corner = projectToPixel(camera, 800, 800, {-0.5, -0.5, 0});
  EXPECT_NEAR(corner.x(), 400.0 - 10.5 / 11.25 * 400.0, 1e-9);
  EXPECT_NEAR(corner.y(), 400.0 + 5.5 / 11.25 * 400.0, 1e-9);
}

TEST(Scene, TopViewFitsTheMapToAnyAspect) {
  const SceneCamera camera = defaultCamera(21, 11, SceneCamera::Kind::Top);
  // a wide 800 x 400 image: the height (11 + 1.5 cells) limits, cells are 400 / 12.5 px
  const Eigen::Vector3d a = projectToPixel(camera, 800, 400, {0, 0, 0});
  const Eigen::Vector3d b = projectToPixel(camera, 800, 400, {1, 1, 0});
  EXPECT_NEAR(b.x() - a.x(), 400 / 12.5, 1e-9);
  EXPECT_NEAR(a.y() - b.y(), 400 / 12.5, 1e-9);
  // a narrow 300 x 400 one: the width (21 + 1.5 cells) limits
  const Eigen::Vector3d c = projectToPixel(camera, 300, 400, {0, 0, 0});
  const Eigen::Vector3d d = projectToPixel(camera, 300, 400, {1, 1, 0});
  EXPECT_NEAR(d.x() - c.x(), 300 / 22.5, 1e-9);
  // a viewport offset within the image shifts pixels by its corner
  const Eigen::Vector3d e = projectToPixel(camera, PixelRect{50, 20, 300, 400}, {0, 0, 0});
  EXPECT_NEAR(e.x(), c.x() + 50, 1e-9);
  EXPECT_NEAR(e.y(), c.y() + 20, 1e-9);
}

TEST(Scene, PerspectiveViewFitsANarrowView) {
  const SceneCamera camera =
      defaultCamera(21, 21, SceneCamera::Kind::Perspective, 0.0, 0.0, 600.0 / 800.0);
  for (double x : {-0.5, 20.5})
    for (double y : {-0.5, 20.5}) {
      const Eigen::Vector3d p = projectToPixel(camera, 600, 800, {x, y, 0});
      EXPECT_GT(p.x(), 0.0);
      EXPECT_LT(p.x(), 600.0);
      EXPECT_GT(p.y(), 0.0);
      EXPECT_LT(p.y(), 800.0);
    }
  // fitted for a square view, the same corners fall outside the narrow one
  const SceneCamera square = defaultCamera(21, 21, SceneCamera::Kind::Perspective);
  bool outside = false;
  for (double x : {-0.5, 20.5})
    for (double y : {-0.5, 20.5}) {
      const Eigen::Vector3d p = projectToPixel(square, 600, 800, {x, y, 0});
      outside = outside || p.x() < 0.0 || p.x() > 600.0;
    }
  EXPECT_TRUE(outside);
}

TEST(Scene, BoxFootprintBoundsItsProjectedCorners) {
  const SceneCamera camera = defaultCamera(21, 21, SceneCamera::Kind::Top);
  SceneBox box;
  box.centre = {10, 10, 0.4};
  box.size = {0.8, 0.8, 0.8};
  const PixelRect view{100, 0, 450, 450};
  const PixelRect f = boxFootprint(camera, view, box);
  const double cell = 450 / 22.5;
  EXPECT_NEAR(f.width, 0.8 * cell, 1.01);
  EXPECT_NEAR(f.height, 0.8 * cell, 1.01);
  EXPECT_NEAR(f.x + f.width / 2.0, 100 + 225, 1.0);
  EXPECT_NEAR(f.y + f.height / 2.0, 225, 1.0);
}

TEST(Scene, PerspectiveViewFramesTheWholeGridFromTheSouthWest) {
  const SceneCamera camera = defaultCamera(21, 21, SceneCamera::Kind::Perspective);
  EXPECT_LT(camera.eye.x(), camera.target.x());  // west
  EXPECT_LT(camera.eye.y(), camera.target.y());  // south
  EXPECT_GT(camera.eye.z(), 5.0);                // above
  for (double x : {-0.5, 20.5}) {
    for (double y : {-0.5, 20.5}) {
      const Eigen::Vector3d p = projectToPixel(camera, 800, 800, {x, y, 0});
      EXPECT_GT(p.x(), 0.0);
      EXPECT_LT(p.x(), 800.0);
      EXPECT_GT(p.y(), 0.0);
      EXPECT_LT(p.y(), 800.0);
    }
  }
  // Starts (row 0) below goals (row 20); Jay's start left of Stella's.
  const Eigen::Vector3d jay = projectToPixel(camera, 800, 800, {0, 0, 0});
  const Eigen::Vector3d stella = projectToPixel(camera, 800, 800, {20, 0, 0});
  const Eigen::Vector3d goal = projectToPixel(camera, 800, 800, {20, 20, 0});
  EXPECT_LT(jay.x(), stella.x());
  EXPECT_GT(jay.y(), goal.y());
  EXPECT_GT(stella.y(), goal.y());
  // Nearer points have smaller depth.
  EXPECT_LT(jay.z(), goal.z());
}

TEST(Scene, ViewProjectionMatchesHandComputedOrthographic) {
  SceneCamera camera;
  camera.kind = SceneCamera::Kind::Top;
  camera.target = {2, 3, 0};
  camera.halfHeight = 5;
  camera.nearPlane = 1;
  camera.farPlane = 201;
  const Eigen::Matrix4d m = viewProjection(camera, 2.0);
  // x: (x - 2) / 10, y: (y - 3) / 5; eye 100 above the target, z_eye = z - 100, and
  // z_ndc = -2 / 200 * z_eye - 202 / 200.
  Eigen::Matrix4d expected;
  expected << 0.1, 0, 0, -0.2,  //
      0, 0.2, 0, -0.6,          //
      0, 0, -0.01, 1.0 - 1.01,  //
      0, 0, 0, 1;
  EXPECT_TRUE(m.isApprox(expected, 1e-12)) << m;
}

TEST(Scene, ViewProjectionMatchesHandComputedPerspective) {
  SceneCamera camera;
  camera.kind = SceneCamera::Kind::Perspective;
  camera.eye = {0, 0, 10};
  camera.target = {0, 0, 0};
  camera.up = {0, 1, 0};
  camera.fovYDegrees = 90;
  camera.nearPlane = 1;
  camera.farPlane = 3;
  const Eigen::Matrix4d m = viewProjection(camera, 2.0);
  // view: translate z by -10; projection: f = 1/tan(45) = 1, x scaled by f / aspect,
  // z: (far + near) / (near - far) = -2, 2 far near / (near - far) = -3, w = -z_eye.
  Eigen::Matrix4d expected;
  expected << 0.5, 0, 0, 0,    //
      0, 1, 0, 0,              //
      0, 0, -2, -2 * -10 - 3,  //
      0, 0, -1, 10;
  EXPECT_TRUE(m.isApprox(expected, 1e-12)) << m;
  // A point on the near plane maps to depth -1, on the far plane to +1.
  const Eigen::Vector4d nearPoint = m * Eigen::Vector4d(0, 0, 9, 1);
  const Eigen::Vector4d farPoint = m * Eigen::Vector4d(0, 0, 7, 1);
  EXPECT_NEAR(nearPoint.z() / nearPoint.w(), -1.0, 1e-12);
  EXPECT_NEAR(farPoint.z() / farPoint.w(), 1.0, 1e-12);
  // (2, 1, 0) is 10 in front: ndc (2 * 0.5 / 10, 1 / 10) -> pixels of a 200 x 100 image.
  const Eigen::Vector3d p = projectToPixel(camera, 200, 100, {2, 1, 0});
  EXPECT_NEAR(p.x(), (0.1 + 1) / 2 * 200, 1e-9);
  EXPECT_NEAR(p.y(), (1 - 0.1) / 2 * 100, 1e-9);
}

}  // namespace
}  // namespace fleet
