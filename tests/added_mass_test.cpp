// Lighthill's added mass in the step (sim/src/added_mass.cpp): the operator's structure, and both
// solvers against an independent dense solve of the step's 69 x 69 system.

#include "fish/sim/added_mass.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <numbers>

#include "fish/sim/sine_drive.h"
#include "fish/sim/state.h"
#include "fish/sim/step.h"
#include "fish/sim/unit_force.h"
#include "fish/sim/water_force.h"
#include "test_fish.h"

namespace fish::sim {
namespace {

StepParams LighthillParams(Integrator integrator, AddedMassSolver solver) {
  StepParams p;
  p.dt = 2e-4;
  p.integrator = integrator;
  p.added_mass_solver = solver;
  p.water.model = WaterModel::kLighthill;
  p.water.viscosity = 0.05;
  return p;
}

// A bent, moving body: 0.3 s of a three-segment drive on the fish scaled in time by 40.
struct Swimming {
  FishModel model;
  FishState state;
  explicit Swimming(double time_scale = 40) {
    FishDef def = DefaultFishDef();
    def.time_scale = time_scale;
    model = BuildModel(def).value();
    state = RestState(model);
    SineDrive drive;
    drive.frequency_hz = 2.0;
    drive.front_depth = 0.5;
    drive.phase_lag_rad = 0.6 * std::numbers::pi;
    StepParams p = LighthillParams(Integrator::kSemiImplicit, AddedMassSolver::kWoodbury);
    Workspace ws(model);
    while (state.time < 0.3)
      EXPECT_TRUE(Step(model, p, SineDriveCommand(drive, state.time), state, ws).ok());
    // And rolling at 0.5 rad/s about the body's axis (through the nose along -x), so that the
    // sections' roll terms carry momentum too.
    const Vec3 omega(0.5, 0, 0), nose = state.positions.row(model.nose).transpose();
    for (int i = 0; i < model.num_nodes(); ++i)
      state.velocities.row(i) += omega.cross(state.positions.row(i).transpose() - nose).transpose();
  }
};

// The dense added-mass matrix from its definition: A = sum_K M_K u_K u_K^T, u_K the mean over
// station K's nodes (x) n_K (its sideways motion), plus (M_K / 32) r_K r_K^T for the stations with
// a top and a bottom (the rings: top-right, top-left, bottom-left, bottom-right; the tail edge:
// top, bottom), r_K = (mean of the top nodes - mean of the bottom nodes) (x) n_K (its roll).
Eigen::MatrixXd DenseAddedMass(const FishModel& m, const ReactiveScratch& s) {
  const int n = m.num_nodes();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (size_t j = 0; j < m.stations.size(); ++j) {
    const auto& nodes = m.stations[j].nodes;
    const size_t count = nodes.size();
    Eigen::VectorXd u = Eigen::VectorXd::Zero(3 * n), r = u;
    for (size_t q = 0; q < count; ++q) {
      u.segment<3>(3 * nodes[q]) = s.n[j] / static_cast<double>(count);
      if (count >= 2)
        r.segment<3>(3 * nodes[q]) =
            (q < count / 2 ? 1.0 : -1.0) * s.n[j] / (static_cast<double>(count) / 2.0);
    }
    a += s.lumped[j] * (u * u.transpose() + r * r.transpose() / 32.0);
  }
  return a;
}

TEST(AddedMass, ActsOnEachStationsCentroidOnly) {
  Swimming sw;
  ReactiveScratch s(sw.model);
  NodeMatrix force(sw.model.num_nodes(), 3);
  WaterParams w;
  w.model = WaterModel::kLighthill;
  ComputeReactiveForces(sw.model, sw.state.positions, sw.state.velocities, w, s, force);
  // A ring squeezed sideways (its nodes moving laterally in opposite pairs, the centroid still)
  // pushes no water: no momentum.
  const RingDef& ring = sw.model.rings[2];
  const int station = 3;  // tail edge, rings 5, 4, 3, ...
  ASSERT_EQ(sw.model.stations[station].ring, 2);
  NodeMatrix v = NodeMatrix::Zero(sw.model.num_nodes(), 3), out = v;
  const Vec3 n = s.n[station];
  v.row(ring[0]) = v.row(ring[3]) = n.transpose();
  v.row(ring[1]) = v.row(ring[2]) = -n.transpose();
  AddAddedMassProduct(sw.model, s, v, 1.0, out);
  EXPECT_LT(out.cwiseAbs().maxCoeff(), 1e-15);
  // The ring moving sideways as a whole carries M_K along n_K, shared by its four nodes.
  v.setZero();
  for (int k : ring) v.row(k) = n.transpose();
  AddAddedMassProduct(sw.model, s, v, 1.0, out);
  const Vec3 total = out.colwise().sum().transpose();
  EXPECT_NEAR((total - s.lumped[station] * n).norm(), 0.0, 1e-12 * s.lumped[station]);
  for (int k : ring)
    EXPECT_NEAR((out.row(k).transpose() - 0.25 * s.lumped[station] * n).norm(), 0.0, 1e-12);
  // The operator is the dense definition's, and symmetric positive semi-definite.
  Eigen::Map<const Eigen::VectorXd> flat_v(v.data(), v.size());
  const Eigen::MatrixXd dense = DenseAddedMass(sw.model, s);
  EXPECT_LT((dense * flat_v - Eigen::Map<const Eigen::VectorXd>(out.data(), out.size()))
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(dense);
  EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-12 * eig.eigenvalues().maxCoeff());
  // Its rank is the number of terms: 7 stations' sideways motions (the nose's share is not zero)
  // and 6 sections' rolls.
  int rank = 0;
  for (double e : eig.eigenvalues()) rank += e > 1e-12 * eig.eigenvalues().maxCoeff();
  EXPECT_EQ(rank, 13);
  // The ring rolling (its top moving along n, its bottom against) carries M_K / 32 on each side:
  // (M_K / 32) ((v_top - v_bottom) . n) / 2 = M_K / 32 on each top node along n.
  v.setZero();
  v.row(ring[0]) = v.row(ring[1]) = n.transpose();
  v.row(ring[2]) = v.row(ring[3]) = -n.transpose();
  out.setZero();
  AddAddedMassProduct(sw.model, s, v, 1.0, out);
  for (int q = 0; q < 4; ++q)
    EXPECT_NEAR(
        (out.row(ring[q]).transpose() - (q < 2 ? 1 : -1) * s.lumped[station] / 32 * n).norm(), 0.0,
        1e-12 * s.lumped[station]);
  EXPECT_LT((dense * flat_v - Eigen::Map<const Eigen::VectorXd>(out.data(), out.size()))
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
}

// One step by both solvers and both integrators, against the dense solve of
//   (P (x) I_3 + A / dt) v' = F + (M (x) I_3 + A) v / dt,
// P = M/dt + dt K~ (semi-implicit) or M/dt (symplectic), assembled here from the unit list.
TEST(AddedMass, BothSolversMatchADenseSolveOfTheStepsSystem) {
  Swimming sw;
  const FishModel& m = sw.model;
  const int n = m.num_nodes();
  for (Integrator integrator : {Integrator::kSemiImplicit, Integrator::kSymplectic}) {
    const StepParams p = LighthillParams(integrator, AddedMassSolver::kWoodbury);
    const MuscleCommand command = SineDriveCommand(SineDrive{}, sw.state.time);
    // The right-hand side and matrix from the kernels.
    std::vector<double> rest(m.units.size()), stiffness(m.units.size());
    for (size_t u = 0; u < m.units.size(); ++u) rest[u] = m.units[u].rest_length;
    MuscleRestLengths(m, command, rest);
    NodeMatrix units(n, 3), water(n, 3), reactive(n, 3);
    ComputeUnitForces(m, sw.state.positions, sw.state.velocities, rest, stiffness, units);
    ComputeWaterForces(m, sw.state.positions, sw.state.velocities, p.water, water);
    ReactiveScratch s(m);
    ComputeReactiveForces(m, sw.state.positions, sw.state.velocities, p.water, s, reactive);
    const Eigen::MatrixXd added = DenseAddedMass(m, s);
    Eigen::MatrixXd scalar = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) scalar(i, i) = m.masses[i] / p.dt;
    if (integrator == Integrator::kSemiImplicit) {
      for (size_t u = 0; u < m.units.size(); ++u) {
        const int i = m.units[u].i, j = m.units[u].j;
        const double k = p.dt * stiffness[u];
        scalar(i, i) += k;
        scalar(j, j) += k;
        scalar(i, j) -= k;
        scalar(j, i) -= k;
      }
    }
    Eigen::MatrixXd system = added / p.dt;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int r = 0; r < 3; ++r) system(3 * i + r, 3 * j + r) += scalar(i, j);
    NodeMatrix force = units + water + reactive;
    Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(force.data(), 3 * n);
    Eigen::Map<const Eigen::VectorXd> v(sw.state.velocities.data(), 3 * n);
    Eigen::VectorXd mv = v;
    for (int i = 0; i < n; ++i) mv.segment<3>(3 * i) *= m.masses[i];
    b += (mv + added * v) / p.dt;
    const Eigen::VectorXd expected = system.ldlt().solve(b);
    for (AddedMassSolver solver : {AddedMassSolver::kWoodbury, AddedMassSolver::kBlockBand}) {
      const StepParams q = LighthillParams(integrator, solver);
      Workspace ws(m);
      FishState next = sw.state;
      ASSERT_TRUE(Step(m, q, command, next, ws).ok());
      Eigen::Map<const Eigen::VectorXd> got(next.velocities.data(), 3 * n);
      EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-10 * expected.cwiseAbs().maxCoeff())
          << IntegratorName(integrator) << " " << AddedMassSolverName(solver);
    }
  }
}

// Over a second of swimming the two solvers stay together to round-off.
TEST(AddedMass, WoodburyAndBlockBandTrajectoriesAgree) {
  Swimming sw;
  FishState a = sw.state, b = sw.state;
  Workspace wa(sw.model), wb(sw.model);
  const StepParams pa = LighthillParams(Integrator::kSemiImplicit, AddedMassSolver::kWoodbury);
  const StepParams pb = LighthillParams(Integrator::kSemiImplicit, AddedMassSolver::kBlockBand);
  SineDrive drive;
  drive.frequency_hz = 2.0;
  while (a.time < 1.3) {
    ASSERT_TRUE(Step(sw.model, pa, SineDriveCommand(drive, a.time), a, wa).ok());
    ASSERT_TRUE(Step(sw.model, pb, SineDriveCommand(drive, b.time), b, wb).ok());
  }
  EXPECT_LT((a.positions - b.positions).cwiseAbs().maxCoeff(), 1e-9 * sw.model.body_length);
}

TEST(AddedMass, SolverNamesRoundTrip) {
  for (AddedMassSolver s : {AddedMassSolver::kWoodbury, AddedMassSolver::kBlockBand})
    EXPECT_EQ(ParseAddedMassSolver(AddedMassSolverName(s)), s);
  EXPECT_FALSE(ParseAddedMassSolver("dense").has_value());
}

}  // namespace
}  // namespace fish::sim
