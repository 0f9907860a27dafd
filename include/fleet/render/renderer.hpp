#pragma once

// Draws a Scene offscreen with OSMesa (Mesa llvmpipe) into an Image.

#include <memory>
#include <string>

#include "fleet/render/image.hpp"
#include "fleet/render/scene.hpp"

namespace fleet {

/// An offscreen OpenGL renderer: one OSMesa context, a 4x multisample framebuffer blitted to
/// a single-sample one, read back after glFinish; the static part of the scene is cached
/// in a second multisample framebuffer (see setStaticCache). Not thread-safe; one per thread.
/// The first Renderer raises glibc's heap trim and mmap thresholds for the whole process, so
/// the memory llvmpipe frees after each frame stays mapped for the next (renderer.cpp).
class Renderer {
 public:
  /// A renderer for width x height images; throws std::runtime_error if OSMesa fails.
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws the scene (floor, grid lines, boxes shaded by face, lines; not the HUD text,
  /// see drawHud) and returns the picture, rows top-down.
  Image render(const Scene& scene);
  /// Like render(scene), into `out`, reusing its pixel storage when it already has the size
  /// (no fresh allocation per frame). Same pixels as render(scene).
  void render(const Scene& scene, Image& out);
  /// With the cache on (the default), the static part of a scene (background, floor, grid
  /// lines, opaque boxes among the first scene.staticBoxCount) is drawn once and copied
  /// sample-exactly into each frame while it stays the same; frames are byte-identical to
  /// those drawn with it off. For tests and measurements.
  void setStaticCache(bool enabled);

  /// Image width in pixels.
  int width() const;
  /// Image height in pixels.
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fleet
