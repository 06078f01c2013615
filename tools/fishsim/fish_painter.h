#pragma once
// Draws a LiveSim's fish with the display options: the skin tessellated from the current nodes,
// the camera of the chosen view, the renderer. Needs a current OpenGL 3.3 core context.

#include <memory>
#include <optional>

#include "fish/render/gl/renderer.h"
#include "fish/render/skin_mesh.h"
#include "fishsim/display_options.h"
#include "fishsim/live_sim.h"

namespace fishsim {

class FishPainter {
 public:
  /// Builds the skin and the renderer for sim's fish; on error prints it and returns null.
  static std::unique_ptr<FishPainter> Create(const LiveSim& sim, const DisplayOptions& o);

  /// The camera of the options' view for the fish's current state.
  fish::render::Camera ViewCamera(const LiveSim& sim) const;
  /// Draws the current state into the bound framebuffer (width x height pixels).
  void Paint(const LiveSim& sim, const fish::render::Camera& camera, int width, int height);

  /// Draw switches (toggled live by the viewer).
  fish::render::gl::DrawOptions& draw() { return draw_; }
  /// The renderer (texture changes).
  fish::render::gl::Renderer& renderer() { return *renderer_; }
  /// The tessellated skin of the last Paint.
  const fish::render::SkinMesh& mesh() const { return mesh_; }

 private:
  FishPainter(fish::render::SkinTessellator tess, DisplayOptions o)
      : tess_(std::move(tess)), options_(std::move(o)) {}
  fish::render::SkinTessellator tess_;
  DisplayOptions options_;
  fish::render::gl::DrawOptions draw_;
  std::unique_ptr<fish::render::gl::Renderer> renderer_;
  fish::render::SkinMesh mesh_;
  double floor_y_ = 0;
};

}  // namespace fishsim
