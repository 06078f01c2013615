#pragma once
/// \file
/// Cameras for the fish views (no GL): a look-at camera and the standard views. World frame as
/// in the simulator: x forward at rest, y up, z the fish's right.

#include <array>
#include <optional>
#include <string>

#include "fish/sim/types.h"

namespace fish::render {

using sim::Vec3;

/// A perspective look-at camera.
struct Camera {
  Vec3 eye{0, 0, 1};      ///< Position, length units.
  Vec3 target{0, 0, 0};   ///< Point looked at, length units.
  Vec3 up{0, 1, 0};       ///< Up direction (not parallel to target - eye).
  double fov_y_deg = 35;  ///< Vertical field of view, degrees.
};

/// The standard views. side, top and front are fixed in the world and follow the centre of mass:
/// side from +z (the fish's right at the start; nose to the right while it heads along +x); top
/// from above, x to the right and -z up, so a left turn is counter-clockwise; front from +x.
/// follow: behind and above the fish, turning with its heading. All keep the centre of mass in
/// the middle of the picture.
enum class ViewMode { kSide, kTop, kFront, kFollow };

/// "side", "top", "front", "follow".
const char* ViewModeName(ViewMode v);
/// The view of a name above, or nullopt.
std::optional<ViewMode> ParseViewMode(const std::string& name);

/// The camera of a view for a fish of length body_length (length units) whose centre of mass
/// is at focus, heading yaw_rad (left positive, 0 = +x); distance is in body lengths.
Camera ViewCamera(ViewMode view, const Vec3& focus, double yaw_rad, double body_length,
                  double distance_bl = 1.6);

/// An orbit camera around focus: azimuth (radians, 0 = looking from +z, positive toward +x),
/// elevation (radians, positive from above), distance (length units).
Camera OrbitCamera(const Vec3& focus, double azimuth_rad, double elevation_rad, double distance);

/// The distance from a sphere's centre at which a camera with vertical field of view fov_y_deg
/// (0-180) and viewport aspect (width / height, > 0) just sees the whole sphere of radius
/// (length units, >= 0) in both directions: radius / sin(half the narrower field of view).
double FitDistance(double radius, double aspect, double fov_y_deg = 35);

/// False when a sphere (centre, radius in length units) lies wholly outside the camera's view
/// (left, right, top, bottom or behind the eye) for a viewport aspect (width / height);
/// conservative: true may still mean outside near a corner.
bool SphereInView(const Camera& camera, double aspect, const Vec3& center, double radius);

/// How many pixels a length (length units) at point spans on a viewport height_px tall, seen
/// square-on from the camera (perspective: proportional to 1 / the distance along the view
/// direction, which is clamped to at least 1e-6 of the camera's distance to its target).
double ProjectedSizePx(const Camera& camera, int height_px, const Vec3& point, double length);

/// Column-major 4 x 4 view-projection matrix of a camera for a viewport aspect (width / height),
/// with near and far planes in length units.
std::array<float, 16> ViewProjection(const Camera& camera, double aspect, double near_plane,
                                     double far_plane);

}  // namespace fish::render
