#include "fish/sim/reactive_force.h"

#include <cmath>
#include <numbers>

namespace fish::sim {
namespace {

// Right-minus-left vector of a ring (RingDef order: top-right, top-left, bottom-left,
// bottom-right) and its rate.
Vec3 RingLateral(const NodeMatrix& a, const RingDef& r) {
  return 0.5 * (a.row(r[0]) + a.row(r[3]) - a.row(r[1]) - a.row(r[2])).transpose();
}

// A station without a normal: no lateral velocity, no flux, no added mass's direction.
void NoNormal(int j, ReactiveScratch& s) {
  s.t[j] = s.n[j] = s.n_dot[j] = s.q[j] = Vec3::Zero();
  s.w[j] = 0;
}

}  // namespace

ReactiveScratch::ReactiveScratch(const FishModel& model)
    : c(model.stations.size()),
      c_dot(model.stations.size()),
      t(model.stations.size()),
      n(model.stations.size()),
      n_dot(model.stations.size()),
      q(model.stations.size()),
      m(model.stations.size()),
      lumped(model.stations.size()),
      lumped_dot(model.stations.size()),
      ds(model.stations.size()),
      w(model.stations.size()) {}

double ReactiveDensity(const FishModel& model, const WaterParams& water) {
  return water.density > 0 ? water.density : model.total_mass / model.skin_volume;
}

void ComputeReactiveForces(const FishModel& model, const NodeMatrix& x, const NodeMatrix& v,
                           const WaterParams& water, ReactiveScratch& s, NodeMatrix& force) {
  force.setZero();
  const int count = static_cast<int>(model.stations.size());
  const double rho = ReactiveDensity(model, water);
  const double coeff = water.added_mass_beta * 0.25 * std::numbers::pi * rho;

  // Station positions and velocities.
  for (int j = 0; j < count; ++j) {
    s.c[j] = StationCentroid(x, model.stations[j]);
    s.c_dot[j] = StationCentroid(v, model.stations[j]);  // the same mean of the velocities
    s.m[j] = coeff * model.stations[j].span * model.stations[j].span;
  }
  // Lengths: each station owns half of each neighbouring segment. Its lumped added mass is the
  // integral of m(s) over that share, with the span d(s) linear between stations (the skin's
  // faces are planar between rings, and the fin's span grows linearly from ring 5 to the edge):
  // over the half of a segment of length l next to a station of span d_j, with d_k the
  // neighbour's span and D = d_k - d_j,
  //   int m ds = beta (pi/4) rho (l/2) (d_j^2 + d_j D / 2 + D^2 / 12).
  // Its rate follows from the segment's rate of length l_dot = (c_k - c_j) . (c_dot_k - c_dot_j) /
  // l (the spans are the sections' own, fixed at rest).
  for (int j = 0; j < count; ++j) s.ds[j] = s.lumped[j] = s.lumped_dot[j] = 0;
  for (int j = 0; j + 1 < count; ++j) {
    const Vec3 seg = s.c[j + 1] - s.c[j];
    const double l = seg.norm();
    const double l_dot = l > 0 ? seg.dot(s.c_dot[j + 1] - s.c_dot[j]) / l : 0.0;
    s.ds[j] += 0.5 * l;
    s.ds[j + 1] += 0.5 * l;
    const double da = model.stations[j].span, db = model.stations[j + 1].span;
    const double dd = db - da;
    const double share_a = coeff * 0.5 * (da * da + 0.5 * da * dd + dd * dd / 12.0);
    const double share_b = coeff * 0.5 * (db * db - 0.5 * db * dd + dd * dd / 12.0);
    s.lumped[j] += share_a * l;
    s.lumped[j + 1] += share_b * l;
    s.lumped_dot[j] += share_a * l_dot;
    s.lumped_dot[j + 1] += share_b * l_dot;
  }
  // Tangent toward the nose (central differences, one-sided at the ends), normal and rates.
  // A station whose neighbours coincide (qn = 0) or whose lateral vector lies along the backbone
  // (pn = 0) has no normal: a body folded that far is no longer slender, so the station gets no
  // reactive force rather than a division by zero (the step's checks report the collapse).
  const double degenerate = 1e-12 * model.body_length;
  for (int j = 0; j < count; ++j) {
    const int a = j == 0 ? 0 : j - 1, b = j + 1 == count ? j : j + 1;
    const Vec3 q = s.c[b] - s.c[a], q_dot = s.c_dot[b] - s.c_dot[a];
    const double qn = q.norm();
    if (!(qn > degenerate)) {
      NoNormal(j, s);
      continue;
    }
    const Vec3 t = q / qn;
    const Vec3 t_dot = (q_dot - t * t.dot(q_dot)) / qn;
    // Raw lateral direction: the ring's right-minus-left; at the tail edge t x (top - bottom); at
    // the nose the first ring's.
    const BackboneStation& st = model.stations[j];
    Vec3 r, r_dot;
    if (st.ring >= 0) {
      r = RingLateral(x, model.rings[st.ring]);
      r_dot = RingLateral(v, model.rings[st.ring]);
    } else if (j == 0) {
      const Vec3 d = (x.row(st.nodes[0]) - x.row(st.nodes[1])).transpose();
      const Vec3 d_dot = (v.row(st.nodes[0]) - v.row(st.nodes[1])).transpose();
      r = t.cross(d);
      r_dot = t_dot.cross(d) + t.cross(d_dot);
    } else {
      r = RingLateral(x, model.rings.front());
      r_dot = RingLateral(v, model.rings.front());
    }
    const Vec3 p = r - t * r.dot(t);
    const Vec3 p_dot = r_dot - t * (r_dot.dot(t) + r.dot(t_dot)) - t_dot * r.dot(t);
    const double pn = p.norm();
    if (!(pn > degenerate)) {
      NoNormal(j, s);
      continue;
    }
    s.t[j] = t;
    s.n[j] = p / pn;
    s.n_dot[j] = (p_dot - s.n[j] * s.n[j].dot(p_dot)) / pn;
    // Relative velocity and the momentum flux m u w n - m w^2 t / 2.
    const Vec3 rel = s.c_dot[j] - water.current;
    const double u = rel.dot(t);
    s.w[j] = rel.dot(s.n[j]);
    s.q[j] = s.m[j] * s.w[j] * (u * s.n[j] - 0.5 * s.w[j] * t);
  }
  // Station forces, shared equally among each station's nodes.
  for (int j = 0; j < count; ++j) {
    const Vec3 rel = s.c_dot[j] - water.current;
    // Explicit part of -d/dt(M w n): -M ((v . n_dot) n + w n_dot) - (dM/dt) w n, with M the
    // station's lumped added mass.
    Vec3 f = -s.lumped[j] * (rel.dot(s.n_dot[j]) * s.n[j] + s.w[j] * s.n_dot[j]) -
             s.lumped_dot[j] * s.w[j] * s.n[j];
    // Flux: Q at the midpoint toward the nose minus Q at the midpoint toward the tail; the body
    // ends at the tail edge (station 0) and the nose (Q = 0 there, m = 0).
    const Vec3 ahead = j + 1 < count ? 0.5 * (s.q[j] + s.q[j + 1]) : s.q[j];
    const Vec3 behind = j > 0 ? 0.5 * (s.q[j - 1] + s.q[j]) : s.q[j];
    f += ahead - behind;
    const std::vector<int>& nodes = model.stations[j].nodes;
    const Vec3 fk = DivideByCount(f, static_cast<int>(nodes.size()));
    for (int k : nodes) force.row(k) += fk.transpose();
  }
}

}  // namespace fish::sim
