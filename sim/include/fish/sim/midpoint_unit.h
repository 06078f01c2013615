#pragma once
/// \file
/// The Voigt unit (docs/model.md section c) as the implicit-midpoint integrator applies it
/// (docs/model.md section f, Integrator::kImplicitMidpoint): the unit's force at the step's
/// midpoint t + dt/2, linearised in the unknown velocities at t + dt.

#include <Eigen/Core>

#include "fish/sim/types.h"

namespace fish::sim {

/// A 3 x 3 block, force / velocity (mass / time).
using Mat3 = Eigen::Matrix3d;

/// One unit's midpoint force on its node i, f_i = spring_force + G (rdot + rdot'), with
/// G = spring_block + damper_block; node j gets -f_i. r = x_j - x_i, rdot = v_j - v_i at t, rdot'
/// the same at t + dt, x' = x + dt (v + v') / 2.
struct MidpointUnit {
  /// c e r / |r| at t (e = |r| - l), force units: the spring's force on node i.
  Vec3 spring_force = Vec3::Zero();
  /// (dt / 4) H, mass / time: the spring's Jacobian H = d f_i / d r = c [r^ r^T + g (I - r^ r^T)]
  /// (Baraff & Witkin 1998, section 5; r^ = r / |r|, g = e / |r|) on the midpoint's displacement
  /// (dt / 4) (rdot + rdot'). Symmetric. A compressed unit's g < 0 is kept down to
  /// -m_red / (4 c dt^2) (MidpointGeometricFloor), so a block's negative part is at most
  /// m_red / (16 dt).
  Mat3 spring_block = Mat3::Zero();
  /// (gamma / 2) p p^T, mass / time: the dashpot gamma (p . rdot_mid) p at the midpoint, with
  /// its direction p = r_p / |r_p| at the predicted midpoint r_p = r + (dt / 2) rdot (O(dt^2)
  /// from the midpoint's) and the
  /// mean rate rdot_mid = (rdot + rdot') / 2 (linear in rdot', so exact, and never doing
  /// positive work).
  Mat3 damper_block = Mat3::Zero();
};

/// The floor of a unit's geometric term g = e / |r| (dimensionless, < 0): -kFloor m_red / (c dt^2)
/// with kFloor = 1/4, for stiffness c (force / length, > 0), the reduced mass m_red of its nodes
/// (mass, > 0) and time step dt (s, > 0). Depends on dt and the model only, so the step may keep
/// it per unit while dt stays the same.
inline double MidpointGeometricFloor(double stiffness, double reduced_mass, double dt) {
  constexpr double kFloor = 0.25;
  return -kFloor * reduced_mass / (stiffness * dt * dt);
}

/// The unit's midpoint terms (MidpointUnit) for r (length), rdot (length / s), rest length l
/// (length, > 0), stiffness c (force / length, > 0), damping gamma (force s / length), the
/// reduced mass m_i m_j / (m_i + m_j) of its nodes (mass, > 0) and time step dt (s, > 0).
MidpointUnit MidpointUnitTerms(const Vec3& r, const Vec3& rdot, double rest_length,
                               double stiffness, double damping, double reduced_mass, double dt);

/// The reduced mass m_i m_j / (m_i + m_j) of a unit's two nodes, mass units.
inline double ReducedMass(double mass_i, double mass_j) {
  return mass_i * mass_j / (mass_i + mass_j);
}

}  // namespace fish::sim
