#include "fish/render/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <numbers>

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

double FitDistance(double radius, double aspect, double fov_y_deg) {
  const double half_y = 0.5 * fov_y_deg * std::numbers::pi / 180;
  const double half_x = std::atan(aspect * std::tan(half_y));
  return radius / std::sin(std::min(half_y, half_x));
}

namespace {
// The camera's unit forward, right and up directions.
struct ViewFrame {
  Vec3 forward, right, up;
};
ViewFrame Frame(const Camera& c) {
  ViewFrame f;
  f.forward = (c.target - c.eye).normalized();
  f.right = f.forward.cross(c.up).normalized();
  f.up = f.right.cross(f.forward);
  return f;
}
}  // namespace

bool SphereInView(const Camera& camera, double aspect, const Vec3& center, double radius) {
  const ViewFrame f = Frame(camera);
  const Vec3 d = center - camera.eye;
  const double z = d.dot(f.forward);
  if (z < -radius) return false;  // behind the eye
  // Each side plane through the eye: the sphere is outside when its centre lies farther than
  // radius beyond it (a plane at angle atan(t) from the axis has unit normal (1, -t) / hypot).
  const double ty = std::tan(0.5 * camera.fov_y_deg * std::numbers::pi / 180), tx = aspect * ty;
  const double x = std::abs(d.dot(f.right)), y = std::abs(d.dot(f.up));
  return (x - tx * z) <= radius * std::hypot(1.0, tx) &&
         (y - ty * z) <= radius * std::hypot(1.0, ty);
}

double ProjectedSizePx(const Camera& camera, int height_px, const Vec3& point, double length) {
  const ViewFrame f = Frame(camera);
  const double z =
      std::max((point - camera.eye).dot(f.forward), 1e-6 * (camera.target - camera.eye).norm());
  const double ty = std::tan(0.5 * camera.fov_y_deg * std::numbers::pi / 180);
  return length / z * (0.5 * height_px) / ty;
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
