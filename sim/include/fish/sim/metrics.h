#pragma once
/// \file
/// Measurements of a state. Frame: x forward, y up, z right (fish_def.h). Yaw is the rotation
/// about +y (right-handed), so a turn to the fish's left (toward -z) is positive yaw.

#include <vector>

#include "fish/sim/model.h"
#include "fish/sim/state.h"
#include "fish/sim/types.h"

namespace fish::sim {

/// Centre of mass, length units.
Vec3 CenterOfMass(const FishModel& model, const FishState& state);
/// Velocity of the centre of mass, length units / s.
Vec3 CenterOfMassVelocity(const FishModel& model, const FishState& state);
/// Total linear momentum sum m v, mass x length / s.
Vec3 LinearMomentum(const FishModel& model, const FishState& state);
/// Total angular momentum about the world origin, sum m x cross v.
Vec3 AngularMomentum(const FishModel& model, const FishState& state);
/// Kinetic energy 1/2 sum m |v|^2.
double KineticEnergy(const FishModel& model, const FishState& state);
/// Elastic energy 1/2 sum c (|r| - l)^2 over units, with l the given rest lengths (size
/// num_units; pass the natural lengths for relaxed muscles).
double ElasticEnergy(const FishModel& model, const FishState& state,
                     const std::vector<double>& rest_lengths);
/// Natural rest lengths of all units, length units.
std::vector<double> NaturalRestLengths(const FishModel& model);

/// An orthonormal body frame. forward runs from the centroid of the middle ring
/// (rings[size/2]) to the centroid of the first ring; up is the mean top-minus-bottom direction of
/// the rings from the first to the middle one, made orthogonal to forward; right = forward x up.
struct BodyFrame {
  Vec3 origin;   ///< Centroid of the first ring, length units.
  Vec3 forward;  ///< Unit vector toward the nose.
  Vec3 up;       ///< Unit vector toward the back (dorsal side).
  Vec3 right;    ///< Unit vector toward the fish's right side.
};
/// The body frame of a state.
BodyFrame ComputeBodyFrame(const FishModel& model, const FishState& state);

/// Angular velocity of the body frame, rad/s (world frame): with e the frame's unit axes,
/// omega = 1/2 sum_e e x de/dt, the rates de/dt differentiated exactly from the node velocities
/// through ComputeBodyFrame's construction. frame must be ComputeBodyFrame(model, state).
/// omega . right is the nose-up pitch rate, omega . forward the roll rate (right side down).
Vec3 BodyFrameAngularVelocity(const FishModel& model, const FishState& state,
                              const BodyFrame& frame);

/// Orientation angles of a body frame, radians.
struct Attitude {
  double yaw = 0;    ///< Heading about +y from world +x, in (-pi, pi]; positive = turned left.
  double pitch = 0;  ///< Nose-up elevation of forward above the horizontal, [-pi/2, pi/2].
  double roll = 0;   ///< Rotation about forward (right-handed): positive = right side down.
};
/// The attitude of a body frame.
Attitude ComputeAttitude(const BodyFrame& frame);

/// The change from angle `from` to angle `to` (radians) taken the short way, in (-pi, pi]: add
/// it to an unwrapped heading to follow the heading across the +-pi cut.
double AngleStep(double from, double to);

/// Tail tip: midpoint of the two tail-fin tips, length units.
Vec3 TailTip(const FishModel& model, const FishState& state);
/// Lateral offset of the tail tip from the body axis, (tail tip - origin) . right, length units;
/// positive = to the fish's right.
double TailLateralOffset(const FishModel& model, const FishState& state);
/// The same with the state's body frame already computed.
double TailLateralOffset(const FishModel& model, const FishState& state, const BodyFrame& frame);

}  // namespace fish::sim
