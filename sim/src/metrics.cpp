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

Vec3 BodyFrameAngularVelocity(const FishModel& model, const FishState& state, const BodyFrame& f) {
  const size_t mid = model.rings.size() / 2;
  auto centroid = [](const NodeMatrix& m, const RingDef& ring) -> Vec3 {
    Vec3 c = Vec3::Zero();
    for (int k : ring) c += m.row(k).transpose();
    return c / 4.0;
  };
  // forward = a / |a| with a = c_first - c_mid: df = (I - f f^T) da / |a|.
  const Vec3 a =
      centroid(state.positions, model.rings.front()) - centroid(state.positions, model.rings[mid]);
  const Vec3 a_dot = centroid(state.velocities, model.rings.front()) -
                     centroid(state.velocities, model.rings[mid]);
  const Vec3 f_dot = (a_dot - a_dot.dot(f.forward) * f.forward) / a.norm();
  // up = w / |w| with w = U - (U . f) f, U the summed top-minus-bottom vectors.
  Vec3 u_sum = Vec3::Zero(), u_sum_dot = Vec3::Zero();
  for (size_t r = 0; r <= mid; ++r) {
    const RingDef& ring = model.rings[r];
    u_sum += (state.positions.row(ring[0]) + state.positions.row(ring[1]) -
              state.positions.row(ring[2]) - state.positions.row(ring[3]))
                 .transpose();
    u_sum_dot += (state.velocities.row(ring[0]) + state.velocities.row(ring[1]) -
                  state.velocities.row(ring[2]) - state.velocities.row(ring[3]))
                     .transpose();
  }
  const double uf = u_sum.dot(f.forward);
  const Vec3 w = u_sum - uf * f.forward;
  const Vec3 w_dot =
      u_sum_dot - (u_sum_dot.dot(f.forward) + u_sum.dot(f_dot)) * f.forward - uf * f_dot;
  const Vec3 up_dot = (w_dot - w_dot.dot(f.up) * f.up) / w.norm();
  const Vec3 right_dot = f_dot.cross(f.up) + f.forward.cross(up_dot);
  // omega = 1/2 sum_e e x de/dt over the three unit axes.
  return 0.5 * (f.forward.cross(f_dot) + f.up.cross(up_dot) + f.right.cross(right_dot));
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
