#pragma once
// Where the display's camera looks when a scenario holds many fish: the side, top and front
// views (and the viewer's orbit) frame the whole school, centred on the mean of the fish's
// centres of mass, at the distance where the sphere holding every fish fits the field of view;
// follow keeps following fish 0. One fish is framed as before (its centre of mass, 1.6 body
// lengths away).

#include "fish/render/camera.h"
#include "fishsim/display_options.h"
#include "fishsim/live_sim.h"

namespace fishsim {

/// Camera distance of one fish and of the follow view when --distance is not given, body
/// lengths.
inline constexpr double kDefaultDistanceBl = 1.6;

/// A sphere around every fish.
struct SchoolBounds {
  fish::sim::Vec3 center = fish::sim::Vec3::Zero();  ///< Mean centre of mass, length units.
  double radius = 0;  ///< Farthest node from center, plus 0.1 body lengths (fins), length units.
};

/// The sphere around every fish of sim now.
SchoolBounds BoundSchool(const LiveSim& sim);

/// True when the camera frames the school rather than fish 0: more than one fish and a view
/// other than follow.
bool FramesSchool(const LiveSim& sim, fish::render::ViewMode view);

/// The camera distance, body lengths (fish 0's): distance_bl when > 0 (given); otherwise
/// kDefaultDistanceBl for one fish or follow, or the distance that fits BoundSchool in a
/// viewport of aspect (width / height) with the default field of view.
double CameraDistanceBl(const LiveSim& sim, fish::render::ViewMode view, double distance_bl,
                        double aspect);

/// The camera of the options' view for sim now (o.width x o.height pixels): around the school
/// (FramesSchool) or around fish 0 (one fish, or follow, behind fish 0 turning with it).
fish::render::Camera DisplayCamera(const LiveSim& sim, const DisplayOptions& o);

}  // namespace fishsim
