#pragma once
/// \file
/// OpenGL 3.3 core drawing of fish: the lit, textured skins (or their wireframes), an overlay of
/// nodes and units (coloured by class; muscles by activation), a water-tinted background with a
/// fogged floor grid, and the trails of the paths swum. Needs a current 3.3 core context (an
/// EglContext headless, or a window's).
///
/// Many fish (decision, measured in docs/display.md "Many fish"): every fish's skin is copied into
/// one vertex buffer (positions, normals, texture coordinates, fin flags; the triangle indices
/// offset by each skin's first vertex) and drawn with one glDrawElements (two: the closed skin with
/// its back faces culled, then the fins). Uploading and drawing each skin on its own (its
/// buffers and draw calls per fish) gives the same picture and measured 3-4 times slower on
/// llvmpipe for 100 small fish (61-91 ms against 16-22 ms a frame, 1280x720); instancing does
/// not fit, since each fish's mesh is its own deformed surface (and fish may have different
/// bodies and tessellations). One fish is drawn exactly as before (no culling, one call).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fish/render/camera.h"
#include "fish/render/image.h"
#include "fish/render/skin_mesh.h"
#include "fish/sim/model.h"
#include "fish/sim/state.h"

namespace fish::render::gl {

/// What to draw.
struct DrawOptions {
  bool wireframe = false;  ///< Skin as lines instead of lit surfaces.
  bool fins = true;        ///< Dorsal, anal and pectoral fins (the caudal fin is always drawn).
  bool texture = true;     ///< Texture-mapped skin; off = one flat colour.
  /// Tint the thin fins orange (for the generated texture, whose side view paints the pectorals'
  /// place as flank); off keeps a texture file's own colours.
  bool fin_tint = true;
  bool skin = true;    ///< The skin at all (off: only the overlay).
  bool nodes = false;  ///< Overlay: nodes as points, units as lines.
  bool trail = false;  ///< The path swum (centre of mass), as a line.
  bool floor = true;   ///< The floor grid, one body length per square.
};

/// One fish of a frame. The pointers are borrowed for the Draw call only.
struct FishFrame {
  const sim::FishModel* model = nullptr;     ///< The fish (units, classes, muscles).
  const sim::FishState* state = nullptr;     ///< Node positions and muscle activations.
  const SkinMesh* skin = nullptr;            ///< Its skin tessellated for state (null: none).
  const std::vector<Vec3>* trail = nullptr;  ///< Points of its path (may be null).
};

/// One frame's content: every fish over one background and one floor.
struct Frame {
  /// The fish (at least one), drawn in this order; the first one's body length sizes the
  /// floor grid's squares.
  std::vector<FishFrame> fish;
  double floor_y = 0.0;  ///< Height of the floor grid, length units.
};

/// Draws frames. Create after the context is current; destroy before the context goes.
class Renderer {
 public:
  /// Compiles the shaders and uploads the texture; the error carries the GL info log.
  static sim::Result<std::unique_ptr<Renderer>> Create(const Image& texture);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Replaces the skin texture.
  void SetTexture(const Image& texture);
  /// Draws into the bound framebuffer, viewport width x height pixels: clears it, the
  /// background and the floor once, then every fish's trail, skin and overlay.
  void Draw(const Frame& frame, const Camera& camera, const DrawOptions& options, int width,
            int height);

 private:
  Renderer() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// An offscreen framebuffer (colour + depth, optionally multisampled) to draw into and read.
class OffscreenTarget {
 public:
  /// width, height in pixels (>= 1); samples 0 or 1 = no multisampling.
  static sim::Result<std::unique_ptr<OffscreenTarget>> Create(int width, int height, int samples);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  /// Binds it for drawing.
  void Bind();
  /// Resolves and reads the pixels as RGB, rows bottom to top (GL's order) into out
  /// (width * height * 3 bytes).
  void ReadRgbBottomUp(std::vector<std::uint8_t>* out);
  /// As ReadRgbBottomUp, in BGRA (width * height * 4 bytes): llvmpipe's own layout, so no
  /// per-pixel conversion on reading (the video path).
  void ReadBgraBottomUp(std::vector<std::uint8_t>* out);
  /// Resolves and reads the pixels as an RGB image, rows top to bottom.
  Image ReadImage();
  int width() const { return width_; }    ///< Pixels.
  int height() const { return height_; }  ///< Pixels.

 private:
  OffscreenTarget() = default;
  void Read(unsigned format, int bytes_per_pixel, std::vector<std::uint8_t>* out);
  int width_ = 0, height_ = 0, samples_ = 0;
  unsigned fbo_ = 0, color_ = 0, depth_ = 0;      // drawn into (multisampled when samples > 1)
  unsigned resolve_fbo_ = 0, resolve_color_ = 0;  // single-sampled copy for reading
};

}  // namespace fish::render::gl
