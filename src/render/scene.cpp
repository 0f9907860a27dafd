#include "fleet/render/scene.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace fleet {

namespace {

// Top-down views look straight down from this height above the target (cells).
constexpr double kTopEyeHeight = 100.0;

// gluLookAt: x right, y up, looking down -z in eye space.
Eigen::Matrix4d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

// gluPerspective.
Eigen::Matrix4d perspective(double fovYDegrees, double aspect, double zNear, double zFar) {
  const double f = 1.0 / std::tan(fovYDegrees * std::numbers::pi / 360.0);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (zFar + zNear) / (zNear - zFar);
  m(2, 3) = 2.0 * zFar * zNear / (zNear - zFar);
  m(3, 2) = -1.0;
  return m;
}

// glOrtho.
Eigen::Matrix4d ortho(double left, double right, double bottom, double top, double zNear,
                      double zFar) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2.0 / (right - left);
  m(1, 1) = 2.0 / (top - bottom);
  m(2, 2) = -2.0 / (zFar - zNear);
  m(0, 3) = -(right + left) / (right - left);
  m(1, 3) = -(top + bottom) / (top - bottom);
  m(2, 3) = -(zFar + zNear) / (zFar - zNear);
  return m;
}

// True when every point projects inside [-margin, margin] in x and y and in front of the eye.
bool framesAll(const SceneCamera& camera, const std::array<Eigen::Vector3d, 8>& points,
               double margin, double aspect) {
  const Eigen::Matrix4d vp = viewProjection(camera, aspect);
  for (const auto& p : points) {
    const Eigen::Vector4d clip = vp * p.homogeneous();
    if (clip.w() <= camera.nearPlane) return false;
    const double x = clip.x() / clip.w();
    const double y = clip.y() / clip.w();
    if (std::abs(x) > margin || std::abs(y) > margin) return false;
  }
  return true;
}

}  // namespace

SceneCamera defaultCamera(int gridWidth, int gridHeight, SceneCamera::Kind kind, double minZ,
                          double maxZ, double aspect) {
  aspect = aspect > 0.0 ? aspect : 1.0;
  const double w = std::max(gridWidth, 1);
  const double h = std::max(gridHeight, 1);
  SceneCamera camera;
  camera.kind = kind;
  camera.target = Eigen::Vector3d((w - 1.0) / 2.0, (h - 1.0) / 2.0, 0.0);
  if (kind == SceneCamera::Kind::Top) {
    // The grid plus a small margin fits whatever the view's aspect (see viewProjection).
    camera.halfHeight = h / 2.0 + 0.75;
    camera.halfWidth = w / 2.0 + 0.75;
    camera.eye = camera.target + Eigen::Vector3d(0, 0, kTopEyeHeight);
    camera.up = Eigen::Vector3d(0, 1, 0);
    camera.nearPlane = 1.0;
    camera.farPlane = 2.0 * kTopEyeHeight;
    return camera;
  }
  // 3/4 view from the south-south-west, about 55 degrees above the floor (the report's rviz
  // figures): row 0 at the bottom of the picture, the goals' row at the top.
  camera.fovYDegrees = 40.0;
  camera.up = Eigen::Vector3d(0, 0, 1);
  const Eigen::Vector3d direction = Eigen::Vector3d(-0.22, -1.0, 1.45).normalized();
  // The floor's corners and the same corners 1.5 cells up (robots, goals) must fit.
  std::array<Eigen::Vector3d, 8> corners;
  for (int i = 0; i < 8; ++i) {
    corners[static_cast<std::size_t>(i)] = Eigen::Vector3d(
        (i & 1) ? w - 0.5 : -0.5, (i & 2) ? h - 0.5 : -0.5, (i & 4) ? maxZ + 1.5 : minZ);
  }
  // Bisect the distance at which the grid just fits with a small margin.
  double lo = 0.5;
  double hi = 8.0 * (w + h + (maxZ - minZ)) + 10.0;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    camera.eye = camera.target + direction * mid;
    camera.nearPlane = std::max(0.05, mid * 0.05);
    camera.farPlane = mid * 4.0;
    if (framesAll(camera, corners, 0.94, aspect)) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  camera.eye = camera.target + direction * hi;
  camera.nearPlane = std::max(0.05, hi * 0.05);
  camera.farPlane = hi * 4.0;
  return camera;
}

Eigen::Matrix4d viewProjection(const SceneCamera& camera, double aspect) {
  if (camera.kind == SceneCamera::Kind::Top) {
    // Straight down onto the target; eye and up are not used.
    const Eigen::Vector3d eye = camera.target + Eigen::Vector3d(0, 0, kTopEyeHeight);
    const Eigen::Matrix4d view = lookAt(eye, camera.target, Eigen::Vector3d(0, 1, 0));
    const double hh = std::max(camera.halfHeight, camera.halfWidth / aspect);
    return ortho(-hh * aspect, hh * aspect, -hh, hh, camera.nearPlane, camera.farPlane) * view;
  }
  return perspective(camera.fovYDegrees, aspect, camera.nearPlane, camera.farPlane) *
         lookAt(camera.eye, camera.target, camera.up);
}

Eigen::Vector3d projectToPixel(const SceneCamera& camera, int width, int height,
                               const Eigen::Vector3d& point) {
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  const Eigen::Vector4d clip = viewProjection(camera, aspect) * point.homogeneous();
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  // glViewport(0, 0, width, height), rows counted from the top.
  return Eigen::Vector3d((ndc.x() + 1.0) / 2.0 * width, (1.0 - ndc.y()) / 2.0 * height, ndc.z());
}

Eigen::Vector3d projectToPixel(const SceneCamera& camera, const PixelRect& viewport,
                               const Eigen::Vector3d& point) {
  const Eigen::Vector3d p = projectToPixel(camera, viewport.width, viewport.height, point);
  return Eigen::Vector3d(p.x() + viewport.x, p.y() + viewport.y, p.z());
}

PixelRect boxFootprint(const SceneCamera& camera, const PixelRect& viewport, const SceneBox& box) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  const Eigen::Vector3d half = box.size / 2.0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner =
        box.centre + Eigen::Vector3d((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                     (i & 4) ? half.z() : -half.z());
    const Eigen::Vector3d p = projectToPixel(camera, viewport, corner);
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  PixelRect r;
  r.x = static_cast<int>(std::floor(x0));
  r.y = static_cast<int>(std::floor(y0));
  r.width = static_cast<int>(std::ceil(x1)) - r.x;
  r.height = static_cast<int>(std::ceil(y1)) - r.y;
  return r;
}

}  // namespace fleet
