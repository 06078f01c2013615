#include "fishsim/school_camera.h"

#include <algorithm>

namespace fishsim {

SchoolBounds BoundSchool(const LiveSim& sim) {
  SchoolBounds b;
  for (int i = 0; i < sim.size(); ++i) b.center += sim.center_of_mass(i);
  b.center /= sim.size();
  double r2 = 0;
  for (int i = 0; i < sim.size(); ++i) {
    const fish::sim::NodeMatrix& x = sim.world().fish(i).state().positions;
    for (Eigen::Index n = 0; n < x.rows(); ++n)
      r2 = std::max(r2, (x.row(n).transpose() - b.center).squaredNorm());
  }
  b.radius = std::sqrt(r2) + 0.1 * sim.model().body_length;
  return b;
}

bool FramesSchool(const LiveSim& sim, fish::render::ViewMode view) {
  return sim.size() > 1 && view != fish::render::ViewMode::kFollow;
}

double CameraDistanceBl(const LiveSim& sim, fish::render::ViewMode view, double distance_bl,
                        double aspect) {
  if (distance_bl > 0) return distance_bl;
  if (!FramesSchool(sim, view)) return kDefaultDistanceBl;
  const fish::render::Camera defaults;
  return fish::render::FitDistance(BoundSchool(sim).radius, aspect, defaults.fov_y_deg) /
         sim.model().body_length;
}

fish::render::Camera DisplayCamera(const LiveSim& sim, const DisplayOptions& o) {
  const double aspect = static_cast<double>(o.width) / o.height;
  const double d = CameraDistanceBl(sim, o.view_mode, o.distance_bl, aspect);
  const fish::sim::Vec3 focus =
      FramesSchool(sim, o.view_mode) ? BoundSchool(sim).center : sim.center_of_mass();
  return fish::render::ViewCamera(o.view_mode, focus, sim.yaw(), sim.model().body_length, d);
}

}  // namespace fishsim
