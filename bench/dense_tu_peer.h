#pragma once
/// \file
/// The straightforward peer of fishsim's step (issue 12): Tu's semi-implicit scheme written the
/// plain way, on the same body (every node and unit of a FishModel, muscles included), with a
/// dense system and a per-node drag. It is what a first implementation of Tu & Terzopoulos
/// (1994) section 3 looks like, and fishsim's step is measured against it in the same run
/// (BM_PeerOverFishsim in bench/step_bench.cpp, tools/bench.sh).
///
/// Each step, with the unit forces n_u = (c e + gamma de/dt) / |r| along r = x_j - x_i (e the
/// extension over the rest length, a muscle's rest length set by its activation now):
///   (M / dt + dt K) v' = M / dt v + f(x, v),    x' = x + dt v',
/// K the units' secant stiffness (n_u on the diagonal blocks, -n_u off them, the same for the
/// three axes), solved by a dense 23 x 23 LDL^T with three right-hand sides; f the unit forces
/// and a quadratic drag per node, -k |v| v. It does less than fishsim's step (no face water law,
/// no checks), so a ratio to it understates fishsim's speed.

#include <array>
#include <vector>

#include "fish/sim/model.h"

namespace fish::bench {

/// One fish stepped by the peer. Lengths, masses and times in the model's units.
class DenseTuPeer {
 public:
  /// A fish of `model` at rest, stepped at dt (s); its muscles beat at frequency_hz, the back
  /// segment lagging the others by a quarter cycle.
  DenseTuPeer(const sim::FishModel& model, double dt, double frequency_hz = 0.25);

  /// One step.
  void Step();
  /// The nose's x now (for DoNotOptimize and a finite check), length units.
  double nose_x() const { return x_[static_cast<size_t>(nose_)][0]; }

 private:
  using V3 = std::array<double, 3>;
  void Forces();  // unit forces and drag into f_, each unit's secant stiffness into secant_

  int n_;
  int nose_;
  double dt_, omega_, t_ = 0;
  std::vector<sim::Unit> units_;
  std::vector<double> mass_;
  std::vector<int> muscle_segment_, muscle_sign_;  // per unit: -1 if not a muscle
  std::vector<double> relaxed_, contracted_;       // per unit: muscle rest lengths
  std::vector<V3> x_, v_, f_;
  std::vector<double> secant_;  // per unit, n_u
  std::vector<double> a_;       // the dense matrix, row major
  std::vector<V3> b_;           // right-hand sides, one per node
};

}  // namespace fish::bench
