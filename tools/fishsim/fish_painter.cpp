#include "fishsim/fish_painter.h"

#include <algorithm>
#include <iostream>

#include "fish/render/skin_lod.h"
#include "fish/sim/metrics.h"
#include "fishsim/school_camera.h"

namespace fishsim {

const fish::render::SkinTessellator& FishPainter::Body::At(int steps) {
  auto it = by_steps.find(steps);
  if (it == by_steps.end())
    it = by_steps.emplace(steps, fish::render::SkinTessellator(layout, rest, steps, steps)).first;
  return it->second;
}

bool FishPainter::AddBodies(const LiveSim& sim) {
  for (int i = 0; i < sim.size(); ++i) {
    const auto& model = sim.world().fish(i).shared_model();
    auto same = [&](const Body& b) { return b.model == model; };
    auto it = std::find_if(bodies_.begin(), bodies_.end(), same);
    if (it == bodies_.end()) {
      auto layout = fish::render::BuildSkinLayout(*model);
      if (!layout.ok()) {
        std::cerr << "fishsim: skin: " << layout.error().message << "\n";
        return false;
      }
      Body b;
      b.model = model;
      b.layout = std::move(layout.value());
      const fish::sim::FishState rest = fish::sim::RestState(*model);
      b.rest = rest.positions;
      // The skin lies within 0.065 body lengths of the nodes and the fins reach a little
      // beyond them (docs/display.md, "The skin"): 0.15 bounds it.
      const fish::sim::Vec3 com = fish::sim::CenterOfMass(*model, rest);
      for (Eigen::Index n = 0; n < b.rest.rows(); ++n)
        b.reach = std::max(b.reach, (b.rest.row(n).transpose() - com).norm());
      b.reach += 0.15 * model->body_length;
      bodies_.push_back(std::move(b));
      it = bodies_.end() - 1;
    }
    body_of_.push_back(static_cast<int>(it - bodies_.begin()));
  }
  return true;
}

std::unique_ptr<FishPainter> FishPainter::Create(const LiveSim& sim, const DisplayOptions& o) {
  std::unique_ptr<FishPainter> p(new FishPainter(o));
  if (!p->AddBodies(sim)) return nullptr;
  p->meshes_.resize(static_cast<size_t>(sim.size()));
  // The texture is painted from fish 0's rest skin at --tessellation (default 20).
  Body& body0 = p->bodies_.front();
  fish::render::SkinMesh rest_mesh;
  body0.At(o.tessellation > 0 ? o.tessellation : fish::render::kDefaultTessellation)
      .Update(body0.rest, &rest_mesh);
  auto texture = LoadSkinTexture(o, rest_mesh);
  if (!texture) return nullptr;
  auto renderer = fish::render::gl::Renderer::Create(*texture);
  if (!renderer.ok()) {
    std::cerr << "fishsim: " << renderer.error().message << "\n";
    return nullptr;
  }
  p->renderer_ = std::move(renderer.value());
  p->draw_ = o.Draw();
  // The floor lies 0.35 body lengths below the lowest node of any fish at the start.
  double y_min = 0;
  for (int i = 0; i < sim.size(); ++i) {
    const fish::sim::NodeMatrix& x = sim.world().fish(i).state().positions;
    for (Eigen::Index n = 0; n < x.rows(); ++n) y_min = std::min(y_min, x(n, 1));
  }
  p->floor_y_ = y_min - 0.35 * sim.model().body_length;
  return p;
}

fish::render::Camera FishPainter::ViewCamera(const LiveSim& sim) const {
  return DisplayCamera(sim, options_);
}

void FishPainter::ChooseLevels(const LiveSim& sim, const fish::render::Camera& camera, int width,
                               int height) {
  const double aspect = static_cast<double>(width) / height;
  length_px_.assign(static_cast<size_t>(sim.size()), -1.0);
  for (int i = 0; i < sim.size(); ++i) {
    const double L = sim.world().fish(i).model().body_length;
    const fish::sim::Vec3 com = sim.center_of_mass(i);
    // The body bends but does not stretch: the rest pose's reach bounds its skin.
    const double reach = bodies_[static_cast<size_t>(body_of_[static_cast<size_t>(i)])].reach;
    if (fish::render::SphereInView(camera, aspect, com, reach))
      length_px_[static_cast<size_t>(i)] = fish::render::ProjectedSizePx(camera, height, com, L);
  }
  fish::render::ChooseTessellation(length_px_, options_.tessellation, &steps_);
}

void FishPainter::Paint(const LiveSim& sim, const fish::render::Camera& camera, int width,
                        int height) {
  ChooseLevels(sim, camera, width, height);
  frame_.fish.resize(static_cast<size_t>(sim.size()));
  frame_.floor_y = floor_y_;
  triangles_ = 0;
  fish_drawn_ = 0;
  for (int i = 0; i < sim.size(); ++i) {
    const auto k = static_cast<size_t>(i);
    const fish::world::Swimmer& f = sim.world().fish(i);
    fish::render::gl::FishFrame& ff = frame_.fish[k];
    ff.model = &f.model();
    ff.state = &f.state();
    ff.trail = &sim.trails().points(i);
    ff.skin = nullptr;
    if (steps_[k] <= 0) continue;
    bodies_[static_cast<size_t>(body_of_[k])].At(steps_[k]).Update(f.state().positions,
                                                                   &meshes_[k]);
    ff.skin = &meshes_[k];
    triangles_ += fish::render::SkinTriangles(steps_[k]);
    ++fish_drawn_;
  }
  renderer_->Draw(frame_, camera, draw_, width, height);
}

}  // namespace fishsim
