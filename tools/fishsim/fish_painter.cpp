#include "fishsim/fish_painter.h"

#include <algorithm>
#include <iostream>

namespace fishsim {

std::unique_ptr<FishPainter> FishPainter::Create(const LiveSim& sim, const DisplayOptions& o) {
  auto layout = fish::render::BuildSkinLayout(sim.model());
  if (!layout.ok()) {
    std::cerr << "fishsim: skin: " << layout.error().message << "\n";
    return nullptr;
  }
  const fish::sim::NodeMatrix rest = fish::sim::RestState(sim.model()).positions;
  std::unique_ptr<FishPainter> p(new FishPainter(
      fish::render::SkinTessellator(layout.value(), rest, o.tessellation, o.tessellation), o));
  p->tess_.Update(rest, &p->mesh_);
  auto texture = LoadSkinTexture(o, p->mesh_);
  if (!texture) return nullptr;
  auto renderer = fish::render::gl::Renderer::Create(*texture);
  if (!renderer.ok()) {
    std::cerr << "fishsim: " << renderer.error().message << "\n";
    return nullptr;
  }
  p->renderer_ = std::move(renderer.value());
  p->draw_ = o.Draw();
  double y_min = 0;
  for (const auto& r : sim.model().rest_positions) y_min = std::min(y_min, r.y());
  p->floor_y_ = y_min - 0.35 * sim.model().body_length;
  return p;
}

fish::render::Camera FishPainter::ViewCamera(const LiveSim& sim) const {
  return fish::render::ViewCamera(options_.view_mode, sim.center_of_mass(), sim.yaw(),
                                  sim.model().body_length, options_.distance_bl);
}

void FishPainter::Paint(const LiveSim& sim, const fish::render::Camera& camera, int width,
                        int height) {
  tess_.Update(sim.state().positions, &mesh_);
  fish::render::gl::Frame f;
  f.model = &sim.model();
  f.state = &sim.state();
  f.skin = &mesh_;
  f.trail = &sim.trail();
  f.floor_y = floor_y_;
  renderer_->Draw(f, camera, draw_, width, height);
}

}  // namespace fishsim
