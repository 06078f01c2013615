#pragma once
// Draws every fish of a LiveSim with the display options: each fish's skin tessellated from its
// own nodes at its level of detail (skin_lod.h), the camera of the chosen view
// (school_camera.h), the renderer. Needs a current OpenGL 3.3 core context.
//
// Fish of one body share its skin layout and one tessellator per level of detail (the Bernstein
// tables and texture coordinates); fish of different bodies have their own. One texture serves
// every fish (fish 0's body paints the generated one).

#include <map>
#include <memory>
#include <vector>

#include "fish/render/gl/renderer.h"
#include "fish/render/skin_mesh.h"
#include "fishsim/display_options.h"
#include "fishsim/live_sim.h"

namespace fishsim {

class FishPainter {
 public:
  /// Builds the skins and the renderer for sim's fish; on error prints it and returns null.
  static std::unique_ptr<FishPainter> Create(const LiveSim& sim, const DisplayOptions& o);

  /// The camera of the options' view for the fish's current state (DisplayCamera).
  fish::render::Camera ViewCamera(const LiveSim& sim) const;
  /// Draws the current state into the bound framebuffer (width x height pixels): every fish in
  /// view, each tessellated at its level for this camera.
  void Paint(const LiveSim& sim, const fish::render::Camera& camera, int width, int height);

  /// Draw switches (toggled live by the viewer).
  fish::render::gl::DrawOptions& draw() { return draw_; }
  /// The renderer (texture changes).
  fish::render::gl::Renderer& renderer() { return *renderer_; }
  /// Fish i's tessellated skin of the last Paint (empty when it was out of view).
  const fish::render::SkinMesh& mesh(int i) const { return meshes_[static_cast<size_t>(i)]; }
  /// Skin triangles drawn by the last Paint.
  long long triangles() const { return triangles_; }
  /// Fish drawn by the last Paint (in view).
  int fish_drawn() const { return fish_drawn_; }

 private:
  // One body (model) and its tessellators, one per level of detail, made when first needed.
  struct Body {
    std::shared_ptr<const fish::sim::FishModel> model;  // shared by its fish
    fish::render::SkinLayout layout;
    fish::sim::NodeMatrix rest;
    double reach = 0;  // farthest node from the centre of mass at rest + 0.15 L, length units
    std::map<int, fish::render::SkinTessellator> by_steps;
    const fish::render::SkinTessellator& At(int steps);
  };
  explicit FishPainter(DisplayOptions o) : options_(std::move(o)) {}
  bool AddBodies(const LiveSim& sim);
  void ChooseLevels(const LiveSim& sim, const fish::render::Camera& camera, int width, int height);

  DisplayOptions options_;
  fish::render::gl::DrawOptions draw_;
  std::unique_ptr<fish::render::gl::Renderer> renderer_;
  std::vector<Body> bodies_;
  std::vector<int> body_of_;                    // per fish: index into bodies_
  std::vector<fish::render::SkinMesh> meshes_;  // per fish
  std::vector<double> length_px_;               // per fish, this frame (< 0: out of view)
  std::vector<int> steps_;                      // per fish, this frame (0: not drawn)
  fish::render::gl::Frame frame_;
  double floor_y_ = 0;
  long long triangles_ = 0;
  int fish_drawn_ = 0;
};

}  // namespace fishsim
