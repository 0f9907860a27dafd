#include "fleet/render/renderer.hpp"

// GL 3.0 entry points (framebuffer objects, blit) are exported by libOSMesa itself, so the
// prototypes from <GL/glext.h> link directly; no OSMesaGetProcAddress needed.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "fleet/render/terrain.hpp"

namespace fleet {

namespace {

constexpr int kSamples = 4;               // MSAA samples per pixel
constexpr double kReferenceHeight = 800;  // line widths are given for 800-pixel-high images
constexpr double kEdgeLift = 0.02;        // outlines move this far toward the eye (cells)

// One vertex in clip coordinates (transformed on the CPU) with its colour.
struct Vertex {
  float x, y, z, w;
  float r, g, b, a;
};

// Everything needed to turn world points into clip coordinates and pixel offsets.
struct View {
  Eigen::Matrix4d matrix;
  SceneCamera camera;
  int width = 0;
  int height = 0;

  Eigen::Vector4d clip(const Eigen::Vector3d& p) const { return matrix * p.homogeneous(); }
  // Unit vector from p toward the camera (straight up for the top-down view).
  Eigen::Vector3d toEye(const Eigen::Vector3d& p) const {
    if (camera.kind == SceneCamera::Kind::Top) return Eigen::Vector3d(0, 0, 1);
    return (camera.eye - p).normalized();
  }
  // Distance used to sort translucent boxes back to front (top-down: lower is farther).
  double distance(const Eigen::Vector3d& p) const {
    if (camera.kind == SceneCamera::Kind::Top) return -p.z();
    return (camera.eye - p).norm();
  }
};

// llvmpipe records the draw calls of a frame in 64 kB blocks that it frees once the frame is
// drawn, and every change of blending, stencil reference or depth state stores a 33 kB state
// record, a block of its own: a 100-robot frame (an old and a current path per robot, each a
// draw call) takes ~10 MB. glibc gives the top of its heap back to the kernel once more than
// 128 kB there are free, and maps allocations above 128 kB (the PNG buffer) on their own, so
// every frame faulted those pages in again (frames_bench, 100 robots, top view: 263,000 page
// faults and 37.8 ms of CPU per frame; with these thresholds 31,000 and 27.5 ms). Freed
// memory now stays in the heap for the next frame. Process-wide (glibc only), set once by the
// first Renderer; outputs are unaffected.
void keepFreedMemoryMapped() {
#if defined(__GLIBC__)
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_TRIM_THRESHOLD, 64 << 20);  // keep up to 64 MB free at the top of the heap
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest: below it, allocate from the heap
  });
#endif
}

Rgba scaled(const Rgba& c, double factor) {
  const auto f = static_cast<float>(factor);
  return Rgba{c.r * f, c.g * f, c.b * f, c.a};
}

void push(std::vector<Vertex>& out, const Eigen::Vector4d& p, const Rgba& c) {
  out.push_back(Vertex{static_cast<float>(p.x()), static_cast<float>(p.y()),
                       static_cast<float>(p.z()), static_cast<float>(p.w()), c.r, c.g, c.b, c.a});
}

void pushQuad(std::vector<Vertex>& out, const std::array<Eigen::Vector4d, 4>& q, const Rgba& c) {
  for (int i : {0, 1, 2, 0, 2, 3}) push(out, q[static_cast<std::size_t>(i)], c);
}

// Box faces, counter-clockwise seen from outside; corner bits: 1 = max x, 2 = max y, 4 = max z.
struct Face {
  Eigen::Vector3d normal;
  std::array<int, 4> corners;
  double shade;  // fixed directional light, computed once here (deterministic)
};
const std::array<Face, 6> kFaces = {{
    {{0, 0, 1}, {4, 5, 7, 6}, 1.0},    // top
    {{0, -1, 0}, {0, 1, 5, 4}, 0.8},   // south (toward -y)
    {{-1, 0, 0}, {2, 0, 4, 6}, 0.65},  // west (toward -x)
    {{1, 0, 0}, {1, 3, 7, 5}, 0.6},    // east
    {{0, 1, 0}, {3, 2, 6, 7}, 0.55},   // north
    {{0, 0, -1}, {0, 2, 3, 1}, 0.45},  // bottom
}};
// Edges as corner pairs, with the two faces (indices into kFaces) that meet there.
struct Edge {
  int a, b, faceA, faceB;
};
const std::array<Edge, 12> kEdges = {{
    {4, 5, 0, 1},
    {5, 7, 0, 3},
    {7, 6, 0, 4},
    {6, 4, 0, 2},  // top ring
    {0, 1, 5, 1},
    {1, 3, 5, 3},
    {3, 2, 5, 4},
    {2, 0, 5, 2},  // bottom ring
    {0, 4, 1, 2},
    {1, 5, 1, 3},
    {3, 7, 3, 4},
    {2, 6, 4, 2},  // verticals
}};

std::array<Eigen::Vector3d, 8> boxCorners(const SceneBox& box) {
  std::array<Eigen::Vector3d, 8> corners;
  const Eigen::Vector3d half = box.size / 2.0;
  for (int i = 0; i < 8; ++i) {
    corners[static_cast<std::size_t>(i)] =
        box.centre + Eigen::Vector3d((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                     (i & 4) ? half.z() : -half.z());
  }
  return corners;
}

// Two vertices on the same point of the image (the same x, y and w as GL gets them).
bool samePoint(const Vertex& a, const Vertex& b) {
  return a.x == b.x && a.y == b.y && a.w == b.w;
}

void addBoxFaces(const View& view, const SceneBox& box, std::vector<Vertex>& out) {
  const auto corners = boxCorners(box);
  for (const Face& face : kFaces) {
    std::array<Eigen::Vector4d, 4> q;
    for (std::size_t i = 0; i < 4; ++i) {
      q[i] = view.clip(corners[static_cast<std::size_t>(face.corners[i])]);
    }
    const Rgba color = scaled(box.color, face.shade);
    // the quad's two triangles, as pushQuad; one with two vertices on one point has no area
    // and covers no sample (a box's sides in the top view): left out, not set up by llvmpipe
    for (const std::array<std::size_t, 3>& t : {std::array<std::size_t, 3>{0, 1, 2}, {0, 2, 3}}) {
      const std::size_t at = out.size();
      for (std::size_t i : t) push(out, q[i], color);
      if (samePoint(out[at], out[at + 1]) || samePoint(out[at + 1], out[at + 2]) ||
          samePoint(out[at], out[at + 2])) {
        out.resize(at);
      }
    }
  }
}

// Corners of the regular polygon that stands for a disc of `radiusPx`: the fewest whose
// edges stay within kDiscTolerancePx of the circle (the sagitta r (1 - cos(pi / n))),
// between 6 and 32. Each corner costs llvmpipe a triangle to set up, and a path's joints
// and ends are discs: 8 corners for a 3.5-unit path at 800 px, where "6 per pixel of
// radius" gave 17, for edges that move by less than the samples' spacing.
int discCorners(double radiusPx) {
  constexpr double kDiscTolerancePx = 0.25;  // half the spacing of the 4x MSAA samples
  if (!(radiusPx > kDiscTolerancePx)) return 6;
  const double n = std::numbers::pi / std::acos(1.0 - kDiscTolerancePx / radiusPx);
  return std::clamp(static_cast<int>(std::ceil(n)), 6, 32);
}

// A thick polyline in screen space: one quad per segment plus a disc at every point (round
// joins and caps), so widths are in pixels whatever the depth. Points are clipped against
// the near plane first; GL clips the rest.
void addRibbon(const View& view, const std::vector<Eigen::Vector3d>& points, double widthPx,
               double lift, const Rgba& color, std::vector<Vertex>& out) {
  if (points.empty()) return;
  const double half = widthPx / 2.0;
  const double sx = 2.0 / view.width;  // pixels -> NDC
  const double sy = 2.0 / view.height;
  auto clipOf = [&](const Eigen::Vector3d& p) {
    return view.clip(lift != 0.0 ? Eigen::Vector3d(p + view.toEye(p) * lift) : p);
  };
  auto offset = [&](const Eigen::Vector4d& c, double px, double py) {
    return Eigen::Vector4d(c.x() + px * sx * c.w(), c.y() + py * sy * c.w(), c.z(), c.w());
  };
  const int discSegments = discCorners(half);
  // The disc is the regular polygon of discSegments corners, as N - 2 triangles fanned from
  // its first corner (not N from its centre: fewer triangles for llvmpipe to set up, the
  // same polygon, and every vertex at the centre's depth: the same samples and values).
  std::array<Eigen::Vector4d, 32> ring;
  auto disc = [&](const Eigen::Vector4d& c) {
    for (int i = 0; i < discSegments; ++i) {
      const double t = 2.0 * std::numbers::pi * i / discSegments;
      ring[static_cast<std::size_t>(i)] = offset(c, half * std::cos(t), half * std::sin(t));
    }
    for (std::size_t i = 1; i + 1 < static_cast<std::size_t>(discSegments); ++i) {
      push(out, ring[0], color);
      push(out, ring[i], color);
      push(out, ring[i + 1], color);
    }
  };
  auto inFront = [](const Eigen::Vector4d& c) { return c.z() + c.w() >= 0.0 && c.w() > 0.0; };

  Eigen::Vector4d previous = clipOf(points[0]);
  if (inFront(previous)) disc(previous);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Eigen::Vector4d current = clipOf(points[i]);
    Eigen::Vector4d a = previous;
    Eigen::Vector4d b = current;
    previous = current;
    // Near plane: z_clip >= -w_clip.
    const double da = a.z() + a.w();
    const double db = b.z() + b.w();
    if (da < 0.0 && db < 0.0) continue;
    if (da < 0.0) a = a + (b - a) * (da / (da - db));
    if (db < 0.0) b = b + (a - b) * (db / (db - da));
    if (a.w() <= 0.0 || b.w() <= 0.0) continue;
    if (inFront(current)) disc(b);
    const double dx = (b.x() / b.w() - a.x() / a.w()) / sx;  // pixels
    const double dy = (b.y() / b.w() - a.y() / a.w()) / sy;
    const double length = std::hypot(dx, dy);
    if (length < 1e-9) continue;
    const double nx = -dy / length * half;
    const double ny = dx / length * half;
    pushQuad(out, {offset(a, nx, ny), offset(b, nx, ny), offset(b, -nx, -ny), offset(a, -nx, -ny)},
             color);
  }
}

// The polyline without its straight joints (points on the segment between their neighbours):
// the discs there lie inside the segments' quads, so the line covers the same pixels with
// far fewer triangles (a path is one point per cell).
std::vector<Eigen::Vector3d> withoutStraightJoints(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector3d> out{points.front()};
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const Eigen::Vector3d in = points[i] - out.back();
    const Eigen::Vector3d on = points[i + 1] - points[i];
    const bool straight = in.cross(on).norm() <= 1e-9 * in.norm() * on.norm() && in.dot(on) > 0.0;
    if (!straight) out.push_back(points[i]);
  }
  out.push_back(points.back());
  return out;
}

// Dark edges of a box where at least one adjacent face looks toward the camera.
void addBoxOutline(const View& view, const SceneBox& box, double widthPx,
                   std::vector<Vertex>& out) {
  const auto corners = boxCorners(box);
  std::array<bool, 6> front{};
  for (std::size_t f = 0; f < kFaces.size(); ++f) {
    const Eigen::Vector3d& p = corners[static_cast<std::size_t>(kFaces[f].corners[0])];
    front[f] = view.toEye(p).dot(kFaces[f].normal) > 1e-9;
  }
  const Rgba dark = scaled(box.color, 0.3);
  for (const Edge& e : kEdges) {
    if (!front[static_cast<std::size_t>(e.faceA)] && !front[static_cast<std::size_t>(e.faceB)]) {
      continue;
    }
    addRibbon(view,
              {corners[static_cast<std::size_t>(e.a)], corners[static_cast<std::size_t>(e.b)]},
              widthPx, kEdgeLift, dark, out);
  }
}

void setBlend(bool on) {
  if (on) {
    glEnable(GL_BLEND);
  } else {
    glDisable(GL_BLEND);
  }
}

void draw(const std::vector<Vertex>& vertices) {
  if (vertices.empty()) return;
  glVertexPointer(4, GL_FLOAT, sizeof(Vertex), &vertices[0].x);
  glColorPointer(4, GL_FLOAT, sizeof(Vertex), &vertices[0].r);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
}

bool same(const Rgba& a, const Rgba& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

bool same(const SceneBox& a, const SceneBox& b) {
  return a.centre == b.centre && a.size == b.size && same(a.color, b.color) &&
         a.outlined == b.outlined;
}

bool same(const SceneCamera& a, const SceneCamera& b) {
  return a.kind == b.kind && a.eye == b.eye && a.target == b.target && a.up == b.up &&
         a.fovYDegrees == b.fovYDegrees && a.halfHeight == b.halfHeight &&
         a.halfWidth == b.halfWidth && a.nearPlane == b.nearPlane && a.farPlane == b.farPlane;
}

bool same(const SceneLine& a, const SceneLine& b) {
  return a.points == b.points && same(a.color, b.color) && a.width == b.width;
}

// Can the translucent lines be drawn into the static layer, before the opaque per-frame
// geometry instead of in scene order among it, with the same samples? Yes when every
// opaque thing drawn per frame (boxes past the static ones, box outlines, opaque lines) is
// strictly nearer the eye than every translucent line wherever both cover a sample: then
// an opaque fragment wins the depth test in either order and leaves its own colour and
// depth, and where none covers a sample the translucent lines blend in scene order onto
// the same static layer (the boxes and overlays drawn after the lines keep their place).
// Shown here for views whose projection drops z from x and y and maps it to depth alone
// (the top view: a box's sides are edge-on, zero-area, its top a plane of one depth; a
// line's ribbon has its points' depth) without terrain: the translucent lines' highest
// point lies below every such box's top and every opaque line's lowest point, by a margin
// that stays in the 24-bit depth buffer. Translucent lines are superseded paths, which stay
// the same between frames, so the top view then draws them once.
bool translucentLinesBelow(const Scene& scene, const View& view, std::size_t staticCount) {
  const Eigen::Matrix4d& m = view.matrix;
  if (scene.terrain || m(0, 2) != 0.0 || m(1, 2) != 0.0 || m(2, 0) != 0.0 || m(2, 1) != 0.0 ||
      m(3, 0) != 0.0 || m(3, 1) != 0.0 || m(3, 2) != 0.0 || !(m(3, 3) > 0.0) || !(m(2, 2) < 0.0)) {
    return false;  // depth decreases with z, w constant
  }
  double highest = -1e300;  // of the translucent lines
  bool any = false;
  for (const SceneLine& line : scene.lines) {
    if (line.color.a >= 1.0f) continue;
    for (const Eigen::Vector3d& p : line.points) {
      highest = std::max(highest, p.z());
      any = true;
    }
  }
  if (!any) return false;
  // window depth = (z_ndc + 1) / 2 with z_ndc = (m22 z + m23) / m33: a gap of at least
  // 1e-5 (~170 steps of the 24-bit buffer)
  const double above = highest + 1e-5 * 2.0 * m(3, 3) / -m(2, 2);
  for (const SceneLine& line : scene.lines) {
    if (line.color.a < 1.0f) continue;
    for (const Eigen::Vector3d& p : line.points) {
      if (!(p.z() > above)) return false;
    }
  }
  for (std::size_t i = 0; i < scene.boxes.size(); ++i) {
    const SceneBox& box = scene.boxes[i];
    if (box.overlay || box.color.a < 1.0f || (i < staticCount && !box.outlined)) continue;
    // its top face (outlines lie above it); its sides are edge-on, its bottom culled
    if (!(box.size.z() > 0.0) || !(box.centre.z() + box.size.z() / 2.0 > above)) return false;
  }
  return true;
}

// Does `scene` (with its first `staticCount` boxes static) have the static content `key`?
// With `layered`, the key's lines are the translucent lines the layer holds.
bool sameStatic(const Scene& key, const Scene& scene, std::size_t staticCount, bool layered) {
  if (key.gridWidth != scene.gridWidth || key.gridHeight != scene.gridHeight ||
      !same(key.background, scene.background) || !same(key.floor, scene.floor) ||
      !same(key.gridLine, scene.gridLine) || !same(key.camera, scene.camera) ||
      key.viewport.x != scene.viewport.x || key.viewport.y != scene.viewport.y ||
      key.viewport.width != scene.viewport.width || key.viewport.height != scene.viewport.height ||
      key.terrain != scene.terrain || key.boxes.size() != staticCount) {
    return false;
  }
  for (std::size_t i = 0; i < staticCount; ++i) {
    if (!same(key.boxes[i], scene.boxes[i])) return false;
  }
  std::size_t k = 0;
  if (layered) {
    for (const SceneLine& line : scene.lines) {
      if (line.color.a >= 1.0f) continue;
      if (k == key.lines.size() || !same(key.lines[k], line)) return false;
      ++k;
    }
  }
  return k == key.lines.size();
}

// The pixels (image rows top-down) that the per-frame geometry of `scene` can touch inside
// the view `port`: the bounding rectangle of the projected corners of every box drawn each
// frame and of every line's points, widened by the widest line or outline and a margin of
// two pixels. Beyond it a frame shows the static layer alone. The whole view if a point
// lies near or behind the near plane (clipping could move a corner anywhere).
PixelRect dynamicBounds(const Scene& scene, const View& view, const PixelRect& port,
                        std::size_t staticCount, bool layered, double outlineWidth,
                        double pixelScale) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  double reach = 2.0;  // pixels beyond the projected points: half the widest line, a margin
  bool whole = false;
  auto include = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector4d c = view.clip(p);
    if (!(c.w() > 1e-6) || c.z() + c.w() < 1e-6 * c.w()) {
      whole = true;
      return;
    }
    x0 = std::min(x0, port.x + (c.x() / c.w() + 1.0) / 2.0 * port.width);
    x1 = std::max(x1, port.x + (c.x() / c.w() + 1.0) / 2.0 * port.width);
    y0 = std::min(y0, port.y + (1.0 - c.y() / c.w()) / 2.0 * port.height);
    y1 = std::max(y1, port.y + (1.0 - c.y() / c.w()) / 2.0 * port.height);
  };
  for (std::size_t i = 0; i < scene.boxes.size() && !whole; ++i) {
    const SceneBox& box = scene.boxes[i];
    const bool cached = i < staticCount && box.color.a >= 1.0f && !box.overlay && !box.outlined;
    if (cached) continue;
    if (box.outlined) reach = std::max(reach, outlineWidth / 2.0 + 2.0);
    for (const Eigen::Vector3d& corner : boxCorners(box)) include(corner);
  }
  for (const SceneLine& line : scene.lines) {
    if (whole) break;
    if (line.points.empty() || (layered && line.color.a < 1.0f)) continue;  // in the layer
    reach = std::max(reach, std::max(1.0, line.width * pixelScale) / 2.0 + 2.0);
    for (const Eigen::Vector3d& p : line.points) include(p);
  }
  if (whole) return port;
  if (x0 > x1) return PixelRect{port.x, port.y, 0, 0};  // nothing drawn per frame
  // clamped to the view before converting (points far outside it project anywhere)
  auto within = [](double v, int lo, int hi) {
    return static_cast<int>(std::clamp(v, static_cast<double>(lo), static_cast<double>(hi)));
  };
  const int left = within(std::floor(x0 - reach), port.x, port.right());
  const int top = within(std::floor(y0 - reach), port.y, port.bottom());
  const int right = within(std::ceil(x1 + reach) + 1.0, port.x, port.right());
  const int bottom = within(std::ceil(y1 + reach) + 1.0, port.y, port.bottom());
  if (left >= right || top >= bottom) return PixelRect{port.x, port.y, 0, 0};
  return PixelRect{left, top, right - left, bottom - top};
}

}  // namespace

struct Renderer::Impl {
  int width = 0;
  int height = 0;
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> defaultBuffer;  // OSMesa needs one; we draw into FBOs
  GLuint msFbo = 0, msColor = 0, msDepth = 0;
  GLuint resolveFbo = 0, resolveColor = 0;
  // The static part of the last scene (clear, floor, grid lines, opaque static boxes), drawn
  // once and copied sample by sample (colour, depth, stencil) into msFbo for every frame.
  GLuint staticFbo = 0, staticColor = 0, staticDepth = 0;
  bool staticCacheEnabled = true;
  bool staticValid = false;
  unsigned staticStencilRef = 0;
  Scene staticKey;  // what the cache shows: everything but boxes past the static ones
  int samples = kSamples;
  bool packInvert = false;  // GL_MESA_pack_invert: glReadPixels writes rows top-down
  // The static layer alone, resolved and read back whole when it is drawn: outside the
  // rectangle that a frame's moving geometry can touch (dynamicBounds; the HUD panel's place
  // included) every frame has these pixels until the layer changes.
  std::vector<std::uint8_t> backdrop;
  bool backdropValid = false;
  unsigned stencilRef = 0;
  std::vector<Vertex> vertices;

  // Makes the context current for one call and releases it afterwards, so a Renderer can
  // move between threads (one at a time).
  struct Current {
    explicit Current(Impl& impl) {
      if (!OSMesaMakeCurrent(impl.context, impl.defaultBuffer.data(), GL_UNSIGNED_BYTE, 1, 1)) {
        throw std::runtime_error("Renderer: OSMesaMakeCurrent failed");
      }
    }
    ~Current() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }
    Current(const Current&) = delete;
    Current& operator=(const Current&) = delete;
  };

  // a 4x multisample framebuffer with RGBA8 colour and depth/stencil renderbuffers
  void makeMultisampleTarget(GLuint& fbo, GLuint& color, GLuint& depth, const char* name) {
    glGenRenderbuffers(1, &color);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width, height);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
    checkComplete(name);
  }

  void createFramebuffers() {
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    samples = std::min(kSamples, static_cast<int>(maxSamples));
    makeMultisampleTarget(msFbo, msColor, msDepth, "multisample");
    makeMultisampleTarget(staticFbo, staticColor, staticDepth, "static");
    glGenRenderbuffers(1, &resolveColor);
    glBindRenderbuffer(GL_RENDERBUFFER, resolveColor);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glGenFramebuffers(1, &resolveFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolveColor);
    checkComplete("resolve");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  static void checkComplete(const char* which) {
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      char message[96];
      std::snprintf(message, sizeof message, "Renderer: %s framebuffer incomplete (0x%x)", which,
                    static_cast<unsigned>(status));
      throw std::runtime_error(message);
    }
  }

  void destroyFramebuffers() {
    glDeleteFramebuffers(1, &msFbo);
    glDeleteFramebuffers(1, &resolveFbo);
    glDeleteFramebuffers(1, &staticFbo);
    glDeleteRenderbuffers(1, &staticColor);
    glDeleteRenderbuffers(1, &staticDepth);
    glDeleteRenderbuffers(1, &msColor);
    glDeleteRenderbuffers(1, &msDepth);
    glDeleteRenderbuffers(1, &resolveColor);
  }

  ~Impl() {
    if (!context) return;
    if (OSMesaMakeCurrent(context, defaultBuffer.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      destroyFramebuffers();
      OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    }
    OSMesaDestroyContext(context);
  }

  // Translucent geometry is drawn where this draw call has not drawn yet, so overlapping
  // pieces of one line (joins, crossings) blend once.
  void beginOnceOnly() {
    if (++stencilRef > 255) {
      glClear(GL_STENCIL_BUFFER_BIT);
      stencilRef = 1;
    }
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NOTEQUAL, static_cast<GLint>(stencilRef), 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  }

  void drawRibbons(bool translucent) {
    if (translucent) beginOnceOnly();
    draw(vertices);
    glDisable(GL_STENCIL_TEST);
    vertices.clear();
  }

  void render(const Scene& scene, Image& out);
  void drawOverlays(const View& view, std::vector<const SceneBox*>& boxes, double outlineWidth);
  void drawTerrain(const Scene& scene, const View& view);
  void drawStatic(const Scene& scene, const View& view, std::size_t staticCount, bool layered);
  void drawLines(const Scene& scene, const View& view, bool translucent);
};

Renderer::Renderer(int width, int height) : impl_(std::make_unique<Impl>()) {
  if (width <= 0 || height <= 0) throw std::runtime_error("Renderer: size must be positive");
  keepFreedMemoryMapped();
  impl_->width = width;
  impl_->height = height;
  impl_->defaultBuffer.assign(4, 0);
  // A compatibility profile (fixed-function arrays) of at least GL 3.0 (FBOs, blit); depth
  // and stencil live in the multisample FBO, so the default framebuffer has none.
  // clang-format off
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                            OSMESA_DEPTH_BITS, 0,
                            OSMESA_STENCIL_BITS, 0,
                            OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 0,
                            0};
  // clang-format on
  impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!impl_->context) impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!impl_->context) throw std::runtime_error("Renderer: cannot create an OSMesa context");
  Impl::Current current(*impl_);
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width > maxSize || height > maxSize) {
    throw std::runtime_error("Renderer: image larger than GL_MAX_RENDERBUFFER_SIZE (" +
                             std::to_string(maxSize) + ")");
  }
  const auto* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  impl_->packInvert = extensions && std::strstr(extensions, "GL_MESA_pack_invert");
  impl_->createFramebuffers();
}

Renderer::~Renderer() = default;

int Renderer::width() const {
  return impl_->width;
}
int Renderer::height() const {
  return impl_->height;
}

Image Renderer::render(const Scene& scene) {
  Image image;
  impl_->render(scene, image);
  return image;
}

void Renderer::render(const Scene& scene, Image& out) {
  impl_->render(scene, out);
}

void Renderer::setStaticCache(bool enabled) {
  impl_->staticCacheEnabled = enabled;
  impl_->staticValid = false;
}

// The height-field floor (terrain.hpp): shaded triangles, then grid lines along its cell edges.
void Renderer::Impl::drawTerrain(const Scene& scene, const View& view) {
  const TerrainMesh mesh = buildTerrainMesh(*scene.terrain, scene.floor, scene.camera.kind);
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    push(vertices, view.clip(mesh.points[i]), mesh.colors[i]);
  }
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  glDisable(GL_BLEND);
  draw(vertices);
  glDisable(GL_POLYGON_OFFSET_FILL);
  vertices.clear();
  const double gridWidth = std::max(0.5, 1.0 * height / kReferenceHeight);
  for (const auto& line : mesh.gridLines) {
    addRibbon(view, line, gridWidth, 0.0, scene.gridLine, vertices);
  }
  setBlend(scene.gridLine.a < 1.0f);
  drawRibbons(scene.gridLine.a < 1.0f);
}

// Overlay boxes (collision markers) after everything else, without the depth test: their
// front faces back to front (ties keep scene order) blended by their alpha in one draw call,
// then the outlines of those outlined in another (blended once where they overlap), so a
// marker inside a robot's cube shows through it.
void Renderer::Impl::drawOverlays(const View& view, std::vector<const SceneBox*>& boxes,
                                  double outlineWidth) {
  if (boxes.empty()) return;
  std::stable_sort(boxes.begin(), boxes.end(), [&](const SceneBox* a, const SceneBox* b) {
    return view.distance(a->centre) > view.distance(b->centre);
  });
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  for (const SceneBox* box : boxes) addBoxFaces(view, *box, vertices);
  glEnable(GL_CULL_FACE);  // a convex box's front faces cover each pixel once
  draw(vertices);
  vertices.clear();
  glDisable(GL_CULL_FACE);
  for (const SceneBox* box : boxes) {
    if (box->outlined) addBoxOutline(view, *box, outlineWidth, vertices);
  }
  drawRibbons(true);
  glEnable(GL_DEPTH_TEST);
}

// The scene's translucent lines, or its opaque ones, in scene order, blended by their alpha,
// depth-tested and writing depth. The opaque lines go in one draw call (the same triangles in
// the same order: the same pixels; llvmpipe's cost per call matters with a hundred robots);
// each translucent line is its own call so that it blends once where its pieces overlap.
void Renderer::Impl::drawLines(const Scene& scene, const View& view, bool translucent) {
  const double pixelScale = height / kReferenceHeight;
  for (const SceneLine& line : scene.lines) {
    if ((line.color.a < 1.0f) != translucent) continue;
    addRibbon(view, withoutStraightJoints(line.points), std::max(1.0, line.width * pixelScale), 0.0,
              line.color, vertices);
    if (translucent) {  // blends each pixel once: a draw call (stencil reference) of its own
      setBlend(true);
      drawRibbons(true);
    }
  }
  if (vertices.empty()) return;
  setBlend(false);  // the opaque lines: one draw call
  drawRibbons(false);
}

// Clears the bound framebuffer and draws what does not change between frames: floor, grid
// lines and the opaque boxes among the first `staticCount` (drawn in scene order); with
// `layered` (translucentLinesBelow), then the translucent lines.
void Renderer::Impl::drawStatic(const Scene& scene, const View& view, std::size_t staticCount,
                                bool layered) {
  const double pixelScale = height / kReferenceHeight;
  glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
  glClearDepth(1.0);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  stencilRef = 0;
  vertices.clear();

  // Floor, pushed back a little so grid lines and paths on it win the depth test.
  if (scene.terrain) {
    drawTerrain(scene, view);
  } else if (scene.gridWidth > 0 && scene.gridHeight > 0) {
    const double x0 = -0.5, y0 = -0.5;
    const double x1 = scene.gridWidth - 0.5, y1 = scene.gridHeight - 0.5;
    pushQuad(vertices,
             {view.clip({x0, y0, 0}), view.clip({x1, y0, 0}), view.clip({x1, y1, 0}),
              view.clip({x0, y1, 0})},
             Rgba{scene.floor.r, scene.floor.g, scene.floor.b, 1.0f});
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    glDisable(GL_BLEND);  // opaque passes skip blending: ~1 ms less per 800x800 frame
    draw(vertices);
    glDisable(GL_POLYGON_OFFSET_FILL);
    vertices.clear();

    const double gridWidth = std::max(0.5, 1.0 * pixelScale);
    for (int x = 1; x < scene.gridWidth; ++x) {
      addRibbon(view, {{x - 0.5, y0, 0.001}, {x - 0.5, y1, 0.001}}, gridWidth, 0.0, scene.gridLine,
                vertices);
    }
    for (int y = 1; y < scene.gridHeight; ++y) {
      addRibbon(view, {{x0, y - 0.5, 0.001}, {x1, y - 0.5, 0.001}}, gridWidth, 0.0, scene.gridLine,
                vertices);
    }
    setBlend(scene.gridLine.a < 1.0f);
    drawRibbons(scene.gridLine.a < 1.0f);
  }

  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  for (std::size_t i = 0; i < staticCount; ++i) {
    if (scene.boxes[i].color.a >= 1.0f && !scene.boxes[i].overlay) {
      addBoxFaces(view, scene.boxes[i], vertices);
    }
  }
  glDisable(GL_BLEND);
  draw(vertices);
  vertices.clear();
  glDisable(GL_CULL_FACE);
  if (layered) drawLines(scene, view, true);
}

void Renderer::Impl::render(const Scene& scene, Image& image) {
  Current current(*this);
  // the view's rectangle (the rest of the image, e.g. the HUD panel, keeps the background)
  PixelRect port{0, 0, width, height};
  if (!scene.viewport.empty()) {
    port.x = std::clamp(scene.viewport.x, 0, width - 1);
    port.y = std::clamp(scene.viewport.y, 0, height - 1);
    port.width = std::min(scene.viewport.width, width - port.x);
    port.height = std::min(scene.viewport.height, height - port.y);
  }
  View view;
  view.camera = scene.camera;
  view.width = port.width;
  view.height = port.height;
  view.matrix = viewProjection(scene.camera, static_cast<double>(port.width) / port.height);
  const double pixelScale = height / kReferenceHeight;
  const std::size_t staticCount = std::min(scene.staticBoxCount, scene.boxes.size());

  // GL counts viewport rows from the bottom
  glViewport(port.x, height - port.bottom(), port.width, port.height);
  // Vertices arrive in clip coordinates: both matrices stay identity.
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_LIGHTING);
  glDisable(GL_DITHER);
  glEnable(GL_MULTISAMPLE);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glEnable(GL_BLEND);
  // Destination alpha stays 1 (opaque frames).
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  bool viewOnly = false;
  PixelRect pass{0, 0, width, height};  // what is copied, resolved and read back
  // the translucent lines go into the static layer (same pixels, see translucentLinesBelow)
  const bool layered = staticCacheEnabled && translucentLinesBelow(scene, view, staticCount);
  if (staticCacheEnabled) {
    if (!staticValid || !sameStatic(staticKey, scene, staticCount, layered)) {
      glBindFramebuffer(GL_FRAMEBUFFER, staticFbo);
      drawStatic(scene, view, staticCount, layered);
      staticStencilRef = stencilRef;
      staticKey = Scene{};
      staticKey.gridWidth = scene.gridWidth;
      staticKey.gridHeight = scene.gridHeight;
      staticKey.background = scene.background;
      staticKey.floor = scene.floor;
      staticKey.gridLine = scene.gridLine;
      staticKey.camera = scene.camera;
      staticKey.viewport = scene.viewport;
      staticKey.terrain = scene.terrain;
      staticKey.boxes.assign(scene.boxes.begin(),
                             scene.boxes.begin() + static_cast<std::ptrdiff_t>(staticCount));
      staticKey.staticBoxCount = staticCount;
      if (layered) {
        for (const SceneLine& line : scene.lines) {
          if (line.color.a < 1.0f) staticKey.lines.push_back(line);
        }
      }
      staticValid = true;
      backdropValid = false;
      if (packInvert) {  // the backdrop: the static layer resolved, read top-down
        glBindFramebuffer(GL_READ_FRAMEBUFFER, staticFbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo);
        glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glPixelStorei(GL_PACK_INVERT_MESA, GL_TRUE);
        backdrop.resize(static_cast<std::size_t>(width) * height * 4);
        glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, backdrop.data());
        backdropValid = true;
      }
    }
    // Per-frame geometry only touches the samples inside dynamicBounds, and outside them the
    // resolved frame is the resolved static layer: only that rectangle is copied, resolved
    // and read back, the rest of the image comes from the backdrop (needs the top-down
    // read-back, to read into the middle of the image).
    viewOnly = backdropValid;
    if (viewOnly) {
      pass = dynamicBounds(scene, view, port, staticCount, layered,
                           std::max(1.0, 2.0 * (height / kReferenceHeight)),
                           height / kReferenceHeight);
    }
    // Same size and sample count: a sample-exact copy of colour, depth and stencil.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, staticFbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, msFbo);
    const int passY = height - pass.bottom();  // GL counts rows from the bottom
    if (!pass.empty()) {
      glBlitFramebuffer(pass.x, passY, pass.right(), passY + pass.height, pass.x, passY,
                        pass.right(), passY + pass.height,
                        GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT,
                        GL_NEAREST);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, msFbo);
    stencilRef = staticStencilRef;
    vertices.clear();
  } else {
    glBindFramebuffer(GL_FRAMEBUFFER, msFbo);
    drawStatic(scene, view, staticCount, false);
  }

  const double outlineWidth = std::max(1.0, 2.0 * pixelScale);
  // Opaque boxes, back faces culled, then their outlines.
  std::vector<const SceneBox*> translucent;
  std::vector<const SceneBox*> overlays;  // drawn last, see drawOverlays
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  for (std::size_t i = 0; i < scene.boxes.size(); ++i) {
    const SceneBox& box = scene.boxes[i];
    if (box.overlay) {
      overlays.push_back(&box);
    } else if (box.color.a < 1.0f) {
      translucent.push_back(&box);
    } else if (i >= staticCount) {
      addBoxFaces(view, box, vertices);
    }
  }
  glDisable(GL_BLEND);
  draw(vertices);
  vertices.clear();
  glDisable(GL_CULL_FACE);
  for (const SceneBox& box : scene.boxes) {
    if (box.color.a >= 1.0f && box.outlined && !box.overlay) {
      addBoxOutline(view, box, outlineWidth, vertices);
    }
  }
  drawRibbons(false);

  // The opaque lines in one draw call, then the translucent ones not in the static layer
  // (each its own, see beginOnceOnly): opaque before translucent, as for the boxes.
  drawLines(scene, view, false);
  if (!layered) drawLines(scene, view, true);

  // Translucent boxes back to front (ties keep scene order), without depth writes.
  std::stable_sort(translucent.begin(), translucent.end(),
                   [&](const SceneBox* a, const SceneBox* b) {
                     return view.distance(a->centre) > view.distance(b->centre);
                   });
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  // Consecutive boxes without outlines share one draw call (same order, same pixels).
  for (std::size_t i = 0; i < translucent.size(); ++i) {
    const SceneBox* box = translucent[i];
    addBoxFaces(view, *box, vertices);
    if (!box->outlined && i + 1 < translucent.size()) continue;
    glEnable(GL_CULL_FACE);  // a convex box's front faces cover each pixel once
    draw(vertices);
    vertices.clear();
    glDisable(GL_CULL_FACE);
    if (box->outlined) {
      addBoxOutline(view, *box, outlineWidth, vertices);
      drawRibbons(true);
    }
  }
  drawOverlays(view, overlays, outlineWidth);
  glDepthMask(GL_TRUE);

  // Resolve the samples, then read back. glReadPixels returns rows bottom-up (GL's origin is
  // the lower-left corner): with GL_MESA_pack_invert (llvmpipe has it) Mesa writes them
  // top-down while copying (0.4 ms less at 800x800), else the rows are flipped below.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msFbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo);
  const int passY = height - pass.bottom();
  if (!pass.empty()) {
    glBlitFramebuffer(pass.x, passY, pass.right(), passY + pass.height, pass.x, passY, pass.right(),
                      passY + pass.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (packInvert) glPixelStorei(GL_PACK_INVERT_MESA, GL_TRUE);
  image.width = width;
  image.height = height;
  // Reuses the caller's storage when it already has the size (no fresh pages to fault in).
  image.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  if (viewOnly) {
    const std::size_t rowBytes = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height; ++y) {
      const std::size_t row = static_cast<std::size_t>(y) * rowBytes;
      if (y < pass.y || y >= pass.bottom()) {
        std::memcpy(image.rgba.data() + row, backdrop.data() + row, rowBytes);
        continue;
      }
      const std::size_t left = static_cast<std::size_t>(pass.x) * 4;
      const std::size_t right = static_cast<std::size_t>(pass.right()) * 4;
      std::memcpy(image.rgba.data() + row, backdrop.data() + row, left);
      std::memcpy(image.rgba.data() + row + right, backdrop.data() + row + right, rowBytes - right);
    }
    if (!pass.empty()) {
      glPixelStorei(GL_PACK_ROW_LENGTH, width);
      glReadPixels(pass.x, passY, pass.width, pass.height, GL_RGBA, GL_UNSIGNED_BYTE,
                   image.at(pass.x, pass.y));
      glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    }
  } else {
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  }
  glFinish();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    char message[64];
    std::snprintf(message, sizeof message, "Renderer: OpenGL error 0x%x",
                  static_cast<unsigned>(error));
    throw std::runtime_error(message);
  }
  if (packInvert) return;
  const std::size_t rowBytes = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height / 2; ++y) {
    auto top = image.rgba.begin() + static_cast<std::ptrdiff_t>(y * rowBytes);
    auto bottom = image.rgba.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * rowBytes);
    std::swap_ranges(top, top + static_cast<std::ptrdiff_t>(rowBytes), bottom);
  }
}

}  // namespace fleet
