#pragma once
/// \file
/// Lighthill's reactive (elongated-body) force on the fish's backbone (docs/model.md section o;
/// Lighthill 1971, Proc. R. Soc. B 179:125; Candelier, Boyer & Leroyer 2011, J. Fluid Mech.).

#include <vector>

#include "fish/sim/model.h"
#include "fish/sim/types.h"
#include "fish/sim/water_force.h"

namespace fish::sim {

/// Per-station scratch of the reactive kernel, allocated once (one entry per backbone station).
struct ReactiveScratch {
  explicit ReactiveScratch(const FishModel& model);
  std::vector<Vec3> c, c_dot;  ///< Station position and velocity.
  std::vector<Vec3> t, n;      ///< Unit tangent (toward the nose) and lateral normal (right).
  std::vector<Vec3> n_dot;     ///< Rate of the normal, 1/s.
  std::vector<Vec3> q;         ///< Momentum flux m u w n - m w^2 t / 2 at each station.
  std::vector<double> m;       ///< Added mass per length at the station, mass / length.
  std::vector<double> lumped;  ///< Added mass lumped on the station (m integrated over ds), mass.
  /// Its rate as the neighbouring segments stretch or shorten, mass / s.
  std::vector<double> lumped_dot;
  std::vector<double> ds;  ///< The station's share of the backbone's length, length units.
  std::vector<double> w;   ///< Lateral relative velocity v . n.
};

/// Density used by the reactive force: params.density, or the model's neutral buoyancy
/// (total mass / skin volume) when that is 0.
double ReactiveDensity(const FishModel& model, const WaterParams& water);

/// Reactive-force kernel (docs/model.md section o). At each backbone station, with v the station
/// velocity minus the current, u = v . t, w = v . n and added mass per length
/// m = beta (pi/4) rho d^2, the force per length is f = -d/dt(m w n) + d/ds(m u w n - m w^2 t / 2).
/// The part -m (a . n) n is an added mass, left to the implicit solve: station K, with M_K the
/// integral of m(s) over its share of the backbone (the span linear between stations; in
/// scratch.lumped) and n_K its normal (scratch.n), adds M_K (n_K . a_K) n_K to the inertia of its
/// centroid, whose acceleration a_K is the mean of its N_K nodes', and a section's roll its added
/// moment of inertia (added_mass.h). The rest is
/// explicit and goes to force (per node, force units), each station's share split equally among
/// its nodes: -M ((v . n_dot) n + w n_dot) from the rotating normal, -(dM/dt) w n from the
/// station's share of the backbone stretching or shortening (M = int m ds over a share whose
/// length changes with the segments' lengths), and the flux term, the
/// difference of the flux between the midpoints around each station, which sums over the body to
/// -(m u w n - m w^2 t / 2) at the tail edge (m = 0 at the nose). Writes force whole.
void ComputeReactiveForces(const FishModel& model, const NodeMatrix& positions,
                           const NodeMatrix& velocities, const WaterParams& water,
                           ReactiveScratch& scratch, NodeMatrix& force);

}  // namespace fish::sim
