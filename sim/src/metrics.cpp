#include "fish/sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fish::sim {
namespace {

Vec3 RingCentroid(const FishState& s, const RingDef& ring) {
  Vec3 c = Vec3::Zero();
  for (int k : ring) c += s.positions.row(k).transpose();
  return c / 4.0;
}

}  // namespace

Vec3 CenterOfMass(const FishModel& model, const FishState& state) {
  Vec3 c = Vec3::Zero();
  for (int i = 0; i < model.num_nodes(); ++i)
    c += model.masses[i] * state.positions.row(i).transpose();
  return c / model.total_mass;
}

Vec3 CenterOfMassVelocity(const FishModel& model, const FishState& state) {
  return LinearMomentum(model, state) / model.total_mass;
}

Vec3 LinearMomentum(const FishModel& model, const FishState& state) {
  Vec3 p = Vec3::Zero();
  for (int i = 0; i < model.num_nodes(); ++i)
    p += model.masses[i] * state.velocities.row(i).transpose();
  return p;
}

Vec3 AngularMomentum(const FishModel& model, const FishState& state) {
  Vec3 l = Vec3::Zero();
  for (int i = 0; i < model.num_nodes(); ++i) {
    const Vec3 x = state.positions.row(i).transpose();
    const Vec3 v = state.velocities.row(i).transpose();
    l += model.masses[i] * x.cross(v);
  }
  return l;
}

double KineticEnergy(const FishModel& model, const FishState& state) {
  double e = 0;
  for (int i = 0; i < model.num_nodes(); ++i)
    e += model.masses[i] * state.velocities.row(i).squaredNorm();
  return 0.5 * e;
}

double ElasticEnergy(const FishModel& model, const FishState& state,
                     const std::vector<double>& rest_lengths) {
  double e = 0;
  for (int u = 0; u < model.num_units(); ++u) {
    const Unit& unit = model.units[u];
    const double len = (state.positions.row(unit.j) - state.positions.row(unit.i)).norm();
    const double d = len - rest_lengths[u];
    e += unit.stiffness * d * d;
  }
  return 0.5 * e;
}

std::vector<double> NaturalRestLengths(const FishModel& model) {
  std::vector<double> l;
  l.reserve(model.units.size());
  for (const Unit& u : model.units) l.push_back(u.rest_length);
  return l;
}

BodyFrame ComputeBodyFrame(const FishModel& model, const FishState& state) {
  BodyFrame f;
  const size_t mid = model.rings.size() / 2;
  f.origin = RingCentroid(state, model.rings.front());
  f.forward = (f.origin - RingCentroid(state, model.rings[mid])).normalized();
  // Ring order: top-right, top-left, bottom-left, bottom-right.
  Vec3 up = Vec3::Zero();
  for (size_t r = 0; r <= mid; ++r) {
    const RingDef& ring = model.rings[r];
    up += state.positions.row(ring[0]).transpose() + state.positions.row(ring[1]).transpose() -
          state.positions.row(ring[2]).transpose() - state.positions.row(ring[3]).transpose();
  }
  f.up = (up - up.dot(f.forward) * f.forward).normalized();
  f.right = f.forward.cross(f.up);
  return f;
}

Attitude ComputeAttitude(const BodyFrame& f) {
  Attitude a;
  // Positive rotation about +y takes +x toward -z (the fish's left).
  a.yaw = std::atan2(-f.forward.z(), f.forward.x());
  a.pitch = std::asin(std::clamp(f.forward.y(), -1.0, 1.0));
  // Level reference frame around forward: level_right horizontal, level_up = level_right x fwd.
  Vec3 level_right = f.forward.cross(Vec3::UnitY());
  if (level_right.norm() < 1e-12) {
    a.roll = 0;  // pointing straight up or down: roll is undefined
    return a;
  }
  level_right.normalize();
  const Vec3 level_up = level_right.cross(f.forward);
  a.roll = std::atan2(f.up.dot(level_right), f.up.dot(level_up));
  return a;
}

double AngleStep(double from, double to) {
  double d = to - from;
  if (d > std::numbers::pi) d -= 2 * std::numbers::pi;
  if (d <= -std::numbers::pi) d += 2 * std::numbers::pi;
  return d;
}

Vec3 TailTip(const FishModel& model, const FishState& state) {
  return 0.5 *
         (state.positions.row(model.tail[0]) + state.positions.row(model.tail[1])).transpose();
}

double TailLateralOffset(const FishModel& model, const FishState& state) {
  return TailLateralOffset(model, state, ComputeBodyFrame(model, state));
}

double TailLateralOffset(const FishModel& model, const FishState& state, const BodyFrame& frame) {
  return (TailTip(model, state) - frame.origin).dot(frame.right);
}

}  // namespace fish::sim
