#include "fish/render/camera.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace fish::render {

const char* ViewModeName(ViewMode v) {
  switch (v) {
    case ViewMode::kSide:
      return "side";
    case ViewMode::kTop:
      return "top";
    case ViewMode::kFront:
      return "front";
    case ViewMode::kFollow:
      return "follow";
  }
  return "?";
}

std::optional<ViewMode> ParseViewMode(const std::string& name) {
  for (ViewMode v : {ViewMode::kSide, ViewMode::kTop, ViewMode::kFront, ViewMode::kFollow})
    if (name == ViewModeName(v)) return v;
  return std::nullopt;
}

Camera ViewCamera(ViewMode view, const Vec3& focus, double yaw_rad, double body_length,
                  double distance_bl) {
  const double d = distance_bl * body_length;
  Camera c;
  c.target = focus;
  switch (view) {
    case ViewMode::kSide:
      c.eye = focus + Vec3(0, 0.15 * d, d);
      break;
    case ViewMode::kTop:
      c.eye = focus + Vec3(0, d, 0);
      c.up = Vec3(0, 0, -1);
      break;
    case ViewMode::kFront:
      c.eye = focus + Vec3(d, 0.15 * d, 0);
      break;
    case ViewMode::kFollow: {
      // Heading yaw: forward = (cos yaw, 0, -sin yaw) (a left turn, toward -z, is positive).
      const Vec3 forward(std::cos(yaw_rad), 0, -std::sin(yaw_rad));
      const Vec3 right = forward.cross(Vec3(0, 1, 0));
      c.eye = focus - 0.9 * d * forward + 0.45 * d * Vec3(0, 1, 0) + 0.1 * d * right;
      break;
    }
  }
  return c;
}

Camera OrbitCamera(const Vec3& focus, double azimuth_rad, double elevation_rad, double distance) {
  Camera c;
  c.target = focus;
  c.eye = focus + distance * Vec3(std::sin(azimuth_rad) * std::cos(elevation_rad),
                                  std::sin(elevation_rad),
                                  std::cos(azimuth_rad) * std::cos(elevation_rad));
  return c;
}

std::array<float, 16> ViewProjection(const Camera& camera, double aspect, double near_plane,
                                     double far_plane) {
  const glm::dmat4 proj =
      glm::perspective(glm::radians(camera.fov_y_deg), aspect, near_plane, far_plane);
  const glm::dmat4 view =
      glm::lookAt(glm::dvec3(camera.eye.x(), camera.eye.y(), camera.eye.z()),
                  glm::dvec3(camera.target.x(), camera.target.y(), camera.target.z()),
                  glm::dvec3(camera.up.x(), camera.up.y(), camera.up.z()));
  const glm::mat4 m(proj * view);
  std::array<float, 16> out{};
  const float* p = glm::value_ptr(m);
  for (int i = 0; i < 16; ++i) out[static_cast<size_t>(i)] = p[i];
  return out;
}

}  // namespace fish::render
