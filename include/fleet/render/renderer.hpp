#pragma once

// Draws a Scene offscreen with OSMesa (Mesa llvmpipe) into an Image.

#include <memory>
#include <string>

#include "fleet/render/image.hpp"
#include "fleet/render/scene.hpp"

namespace fleet {

/// An offscreen OpenGL renderer: one OSMesa context, a 4x multisample framebuffer blitted to
/// a single-sample one, read back after glFinish. Not thread-safe; one per thread.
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

  /// Image width in pixels.
  int width() const;
  /// Image height in pixels.
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fleet
