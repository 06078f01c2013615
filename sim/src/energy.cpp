#include "fish/sim/energy.h"

#include <algorithm>
#include <cmath>

#include "energy_internal.h"
#include "energy_unit_terms.h"
#include "fish/sim/added_mass.h"
#include "fish/sim/midpoint_unit.h"
#include "fish/sim/muscle.h"
#include "fish/sim/unit_force.h"
#include "rosenbrock_w.h"
#include "unit_geometry.h"

namespace fish::sim {
namespace {

// Work of per-node forces over the step: W = dt sum_i F_i . vbar_i.
double NodeWork(const NodeMatrix& force, const NodeMatrix& mean_velocity, double dt) {
  return dt * force.cwiseProduct(mean_velocity).sum();
}

// Kinetic energy and its change: T = 1/2 sum m v^2, T' - T = sum m (v' - v) . vbar (the exact
// difference, without the cancellation of T' - T).
void KineticTerms(const FishModel& model, const FishState& before, const EnergyScratch& s,
                  StepEnergy& e) {
  const int n = model.num_nodes();
  double kinetic = e.kinetic, kinetic_change = e.kinetic_change;  // locals, as in UnitTerms
  for (int i = 0; i < n; ++i) {
    const double m = model.masses[i];
    kinetic += 0.5 * m * before.velocities.row(i).squaredNorm();
    kinetic_change += m * s.velocity_change.row(i).dot(s.mean_velocity.row(i));
  }
  e.kinetic = kinetic;
  e.kinetic_change = kinetic_change;
}

// One unit's work over the step, W = -dt f_i . (vbar_j - vbar_i) with f_i the force on node i
// as Step applied it (node j gets -f_i), split into the spring's and the dashpot's part.
struct UnitWork {
  double spring = 0.0;
  double damper = 0.0;
};

// Tu's semi-implicit scheme and symplectic Euler: f_i = k r_eff, k = (c e + gamma edot) / |r| at
// t, r_eff = r + dt (v_j' - v_i') for Tu's scheme (its implicit dt K~ v'), r_eff = r for
// symplectic Euler; the spring's part is c e / |r|, the dashpot's gamma edot / |r|.
UnitWork EulerUnitWork(const StepParams& params, const Vec3& r, const Vec3& rdot,
                       const Vec3& rdot_new, const Vec3& rdot_mean, double rest_length,
                       const Unit& unit) {
  const double dt = params.dt;
  const double implicit = params.integrator == Integrator::kSemiImplicit ? dt : 0.0;
  const UnitStiffness k =
      UnitEffectiveStiffness(r, rdot, rest_length, unit.stiffness, unit.damping);
  const Vec3 r_eff = r + implicit * rdot_new;
  const double stroke = -dt * r_eff.dot(rdot_mean);  // W per unit of k
  return {k.spring * stroke, k.damper * stroke};
}

// The implicit midpoint rule (midpoint_unit.h): f_i = c e r^ + (spring_block + damper_block)
// (rdot + rdot') = [c e r^ + 2 spring_block rdot_mean] + 2 damper_block rdot_mean.
UnitWork MidpointUnitWork(const FishModel& model, const StepParams& params, const Vec3& r,
                          const Vec3& rdot, const Vec3& rdot_mean, double rest_length,
                          const Unit& unit) {
  const double dt = params.dt;
  const double m_red = ReducedMass(model.masses[unit.i], model.masses[unit.j]);
  const MidpointUnit t =
      MidpointUnitTerms(r, rdot, rest_length, unit.stiffness, unit.damping, m_red, dt);
  const Vec3 spring = t.spring_force + 2.0 * (t.spring_block * rdot_mean);
  const Vec3 damper = 2.0 * (t.damper_block * rdot_mean);
  return {-dt * spring.dot(rdot_mean), -dt * damper.dot(rdot_mean)};
}

// The Rosenbrock-W method (sim/src/rosenbrock_w.cpp): the force it applied on node i is each
// part's mean over the two stages less half the matrix's blocks on the stages' sum,
//   f_spring = spring_sum / 2 + (gamma^2 dt / 2) H dk,  f_damper = damper_sum / 2 +
//   (gamma gamma_u / 2) r^ (r^ . dk),  dk = (k1 + k2)_j - (k1 + k2)_i,
// since (M + A)(v' - v) / dt = (F(y) + F(y + k1)) / 2 - L_G (k1 + k2) / 2 - (A(stage) - A) k1 /
// (2 dt) at gamma = 1/2 (docs/model.md section f).
UnitWork RosenbrockUnitWork(const RosenbrockWUnit& kept, const Unit& unit, const Vec3& dk,
                            const Vec3& rdot_mean, double dt) {
  constexpr double g = kRosenbrockWGamma;
  const Eigen::Map<const Vec3> axis(kept.axis);
  const double along = axis.dot(dk);
  const Vec3 jacobian_dk = (kept.along * along) * axis + kept.across * dk;
  const Vec3 spring =
      0.5 * Eigen::Map<const Vec3>(kept.spring_sum) + (0.5 * g * g * dt) * jacobian_dk;
  const Vec3 damper =
      0.5 * Eigen::Map<const Vec3>(kept.damper_sum) + (0.5 * g * unit.damping * along) * axis;
  return {-dt * spring.dot(rdot_mean), -dt * damper.dot(rdot_mean)};
}

// MidpointUnitWork from what the step kept: |r|, 1 / |r| and the dashpot's direction p of each
// unit at t (Workspace::midpoint_geometry's planes, in geometry[0..4]) and its geometric floor
// (Workspace::midpoint_floor), so without MidpointUnitTerms' two square roots and five
// divisions; the blocks and their products on rdot_mean in scalars (MidpointUnitTerms' Eigen
// 3 x 3 temporaries cost more than the arithmetic). The same operations on the same values as
// MidpointUnitWork, in Eigen's order, so the same bits (implicit_midpoint_assembly_test): the
// spring block s (a_r a_c + g ((r == c) - a_r a_c)) with a = r / |r|, the damper block
// ((gamma / 2) p_r) p_c, and each block times rdot_mean summed left to right in rows 0 and 1 and
// the last two first in row 2 (Eigen's packets of two rows, then one scalar row).
// energy_unit_terms.cpp does the same four units at a time.
UnitWork FastMidpointUnitWork(const Vec3& r, const Vec3& rdot_mean, const double* geometry,
                              double rest_length, const Unit& unit, double geometric_floor,
                              double dt) {
  const double length = geometry[0];
  const double inv_length = geometry[1];
  const Vec3 axis = r * inv_length;
  const double elongation = length - rest_length;
  const Vec3 spring_force = (unit.stiffness * elongation * inv_length) * r;
  const double geometric = std::max(elongation * inv_length, geometric_floor);
  const double s = 0.25 * dt * unit.stiffness;
  const double dg = 0.5 * unit.damping;
  const double p[3] = {geometry[2], geometry[3], geometry[4]};
  const double m[3] = {rdot_mean[0], rdot_mean[1], rdot_mean[2]};
  double spring_block[9], damper_block[9];
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      const double along = axis[row] * axis[col];
      spring_block[3 * row + col] = s * (along + geometric * ((row == col ? 1.0 : 0.0) - along));
      damper_block[3 * row + col] = (dg * p[row]) * p[col];
    }
  }
  // b m for a row-major 3 x 3 block b, in Eigen's order (above).
  auto times_mean = [&m](const double* b) {
    return Vec3((b[0] * m[0] + b[1] * m[1]) + b[2] * m[2],
                (b[3] * m[0] + b[4] * m[1]) + b[5] * m[2],
                b[6] * m[0] + (b[7] * m[1] + b[8] * m[2]));
  };
  const Vec3 spring = spring_force + 2.0 * times_mean(spring_block);
  const Vec3 damper = 2.0 * times_mean(damper_block);
  return {-dt * spring.dot(rdot_mean), -dt * damper.dot(rdot_mean)};
}

// The units (docs/model.md section c), each as Step applied it (EulerUnitWork,
// MidpointUnitWork, RosenbrockUnitWork). Against the spring energy 1/2 c (|r| - l0)^2, per unit:
//   muscle        1/2 c (e_mid^2 - e_old^2),  e_old = |r| - l0_old, e_mid = |r| - l0_new,
//   elastic       1/2 c (e_new^2 - e_old^2),  e_new = |r'| - l0_new,
//   integrator    W_spring + 1/2 c (e_new^2 - e_mid^2),
// each difference of squares written as (a - b)(a + b).
// unit_work: how the units' works are computed (AccountStepEnergy's fast path, four units at a
// time where the processor has AVX2, or the reference).
void UnitTerms(const FishModel& model, const StepParams& params, const FishState& before,
               const FishState& after, const Workspace& ws, const EnergyScratch& s,
               MidpointWork unit_work, StepEnergy& e) {
  const bool midpoint = params.integrator == Integrator::kImplicitMidpoint;
  const bool rosenbrock = params.integrator == Integrator::kRosenbrockW;
  const bool fast = midpoint && unit_work == MidpointWork::kFromStep;
  if (fast) FISH_ASSERT(ws.midpoint_floor_dt == params.dt);
  const int num_units = model.num_units();
  // The fast path's terms four units at a time where the processor can (the same bits), each
  // four then added in unit order like the others.
  const bool four = fast && HasFourUnitTerms();
  // The sums in locals, not through e (which might alias the inputs, so that every += would be
  // a store and a reload): the same additions in the same order.
  double spring = e.spring, damping = e.damping, elastic = e.elastic, muscle = e.muscle;
  double elastic_change = e.elastic_change, integrator = e.integrator;
  for (int u = 0; u < num_units;) {
    if (four && u + 4 <= num_units) {
      double t[4 * kUnitTermPlanes];
      FourUnitTermsAvx2(model, params.dt, u, before.positions, after.positions, s.mean_velocity,
                        s.old_rest_lengths, ws, t);
      for (int b = 0; b < 4; ++b) {
        spring += t[4 * kSpringWork + b];
        damping += t[4 * kDamperWork + b];
        elastic += t[4 * kElastic + b];
        muscle += t[4 * kMuscle + b];
        elastic_change += t[4 * kElasticChange + b];
        integrator += t[4 * kIntegrator + b];
      }
      u += 4;
      continue;
    }
    const Unit& unit = model.units[u];
    const Vec3 r = before.positions.row(unit.j) - before.positions.row(unit.i);
    const Vec3 rdot_mean = s.mean_velocity.row(unit.j) - s.mean_velocity.row(unit.i);
    double geometry[5];
    if (fast) UnitGeometryOf(ws.midpoint_geometry.data(), num_units, u, geometry);
    UnitWork w;
    if (rosenbrock) {
      const Vec3 dk = (s.stage_sum.row(unit.j) - s.stage_sum.row(unit.i)).transpose();
      w = RosenbrockUnitWork(ws.w_units[u], unit, dk, rdot_mean, params.dt);
    } else if (fast) {
      w = FastMidpointUnitWork(r, rdot_mean, geometry, ws.rest_lengths[u], unit,
                               ws.midpoint_floor[u], params.dt);
    } else {
      const Vec3 rdot = before.velocities.row(unit.j) - before.velocities.row(unit.i);
      const Vec3 rdot_new = after.velocities.row(unit.j) - after.velocities.row(unit.i);
      w = midpoint ? MidpointUnitWork(model, params, r, rdot, rdot_mean, ws.rest_lengths[u], unit)
                   : EulerUnitWork(params, r, rdot, rdot_new, rdot_mean, ws.rest_lengths[u], unit);
    }
    spring += w.spring;
    damping += w.damper;

    const double c = unit.stiffness;
    // |r| as the step computed it (UnitGeometries, or the Rosenbrock-W method's: the same
    // operations, so the same bits); |r'| from the roots taken first (UnitLengths).
    const double length = fast         ? geometry[0]
                          : rosenbrock ? ws.w_units[u].length
                                       : std::sqrt(r.squaredNorm());
    const Vec3 r_new = after.positions.row(unit.j) - after.positions.row(unit.i);
    const double e_old = length - s.old_rest_lengths[u];
    const double e_mid = length - ws.rest_lengths[u];
    const double e_new =
        (rosenbrock ? s.new_lengths[u] : std::sqrt(r_new.squaredNorm())) - ws.rest_lengths[u];
    elastic += 0.5 * c * e_old * e_old;
    muscle += 0.5 * c * (e_mid - e_old) * (e_mid + e_old);
    elastic_change += 0.5 * c * (e_new - e_old) * (e_new + e_old);
    integrator += w.spring + 0.5 * c * (e_new - e_mid) * (e_new + e_mid);
    ++u;
  }
  e.spring = spring;
  e.damping = damping;
  e.elastic = elastic;
  e.muscle = muscle;
  e.elastic_change = elastic_change;
  e.integrator = integrator;
}

// The reactive water's whole force F_i = F_reactive,i - (A (v' - v))_i / dt split into its
// work on the centre of mass's motion relative to the water (the thrust, T U dt) and on the
// motion about the centre of mass (Lighthill 1971's P = T U + E with E the wake's energy:
// P dt = -W_undulation). product holds A (v' - v).
void ThrustTerms(const FishModel& model, const StepParams& params, const Workspace& ws,
                 const EnergyScratch& s, StepEnergy& e) {
  const double dt = params.dt;
  Vec3 force = Vec3::Zero(), momentum = Vec3::Zero();
  for (int i = 0; i < model.num_nodes(); ++i) {
    force += ws.reactive_force.row(i).transpose() - s.product.row(i).transpose() / dt;
    momentum += model.masses[i] * s.mean_velocity.row(i).transpose();
  }
  const Vec3 com_velocity = momentum / model.total_mass;
  e.thrust = dt * force.dot(com_velocity - params.water.current);
  double about = 0.0;
  for (int i = 0; i < model.num_nodes(); ++i)
    about += (ws.reactive_force.row(i) - s.product.row(i) / dt)
                 .dot(s.mean_velocity.row(i) - com_velocity.transpose());
  e.undulation = dt * about;
}

// Lighthill's added mass A at t (the step's, in ws.reactive): its inertia's work
// W = -vbar^T A (v' - v), the thrust's split (ThrustTerms), and the water's kinetic energy
// 1/2 (v - U)^T A (v - U).
void AddedMassTerms(const FishModel& model, const StepParams& params, const FishState& before,
                    const Workspace& ws, EnergyScratch& s, StepEnergy& e) {
  s.product.setZero();
  AddAddedMassProduct(model, ws.reactive, s.velocity_change, 1.0, s.product);
  // The implicit midpoint's added mass at t + dt/2: A(t) (v' - v) less the right-hand side's
  // change dt (A(t) - A(t + dt/2)) (v1' - v) / dt (Workspace::midpoint_added_mass_force).
  // The Rosenbrock-W method's correction -(A(stage) - A(t)) k1 / (2 dt) is kept in the same buffer.
  if (params.integrator == Integrator::kImplicitMidpoint ||
      params.integrator == Integrator::kRosenbrockW)
    s.product -= params.dt * ws.midpoint_added_mass_force;
  e.added_mass = -s.product.cwiseProduct(s.mean_velocity).sum();
  ThrustTerms(model, params, ws, s, e);
  // Reuse velocity_change for v - U (its last use is above).
  s.velocity_change = before.velocities.rowwise() - params.water.current.transpose();
  s.product.setZero();
  AddAddedMassProduct(model, ws.reactive, s.velocity_change, 1.0, s.product);
  e.water_kinetic = 0.5 * s.product.cwiseProduct(s.velocity_change).sum();
}

}  // namespace

EnergyScratch::EnergyScratch(const FishModel& model)
    : old_rest_lengths(model.units.size()),
      mean_velocity(NodeMatrix::Zero(model.num_nodes(), 3)),
      velocity_change(NodeMatrix::Zero(model.num_nodes(), 3)),
      product(NodeMatrix::Zero(model.num_nodes(), 3)),
      new_lengths(2 * model.units.size(), 0.0),
      stage_sum(NodeMatrix::Zero(model.num_nodes(), 3)) {
  for (size_t u = 0; u < model.units.size(); ++u) old_rest_lengths[u] = model.units[u].rest_length;
}

StepEnergy AccountStepEnergy(const FishModel& model, const StepParams& params,
                             const FishState& before, const FishState& after, const Workspace& ws,
                             EnergyScratch& s) {
  return AccountStepEnergy(model, params, before, after, ws, s, MidpointWork::kFromStep);
}

StepEnergy AccountStepEnergy(const FishModel& model, const StepParams& params,
                             const FishState& before, const FishState& after, const Workspace& ws,
                             EnergyScratch& s, MidpointWork unit_work) {
  FISH_ASSERT(before.velocities.rows() == model.num_nodes());
  FISH_ASSERT(after.velocities.rows() == model.num_nodes());
  const double dt = params.dt;
  StepEnergy e;
  s.mean_velocity = 0.5 * (before.velocities + after.velocities);
  s.velocity_change = after.velocities - before.velocities;
  // The rest lengths before the step: those of the last step's activation.
  MuscleRestLengths(model, before.activation, s.old_rest_lengths);

  KineticTerms(model, before, s, e);
  if (params.integrator == Integrator::kRosenbrockW) {
    UnitLengths(model, after.positions, s.new_lengths.data());
    s.stage_sum = ws.w_stage1 + ws.w_stage2;
  }
  UnitTerms(model, params, before, after, ws, s, unit_work, e);
  // Step adds the fins' force into water_force: the faces' work is the difference.
  const double water = NodeWork(ws.water_force, s.mean_velocity, dt);
  e.fins = params.fins.enabled ? NodeWork(ws.fin_force, s.mean_velocity, dt) : 0.0;
  e.resistive = water - e.fins;
  if (HasReactiveForce(params.water.model)) {
    e.reactive = NodeWork(ws.reactive_force, s.mean_velocity, dt);
    AddedMassTerms(model, params, before, ws, s, e);
  }
  e.residual =
      e.kinetic_change - (e.spring + e.damping + e.resistive + e.fins + e.reactive + e.added_mass);
  return e;
}

}  // namespace fish::sim
