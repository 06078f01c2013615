#pragma once
/// \file
/// Lighthill's added mass in the step's implicit solve (docs/model.md section o; Lighthill 1971,
/// Proc. R. Soc. B 179:125; Candelier, Boyer & Leroyer 2011, J. Fluid Mech. 674:196, for the
/// three-dimensional elongated body; the sections' roll inertia: Newman 1977, Marine
/// Hydrodynamics, section 4.13). The water's kinetic energy, (1/2) sum_K M_K (n_K . v_K)^2 over the
/// backbone stations K (M_K the station's lumped added mass, n_K its lateral normal, v_K the
/// velocity of its centroid, the mean of its N_K nodes'), plus (1/2) sum_K (M_K / 32) ((v_top -
/// v_bottom) . n_K)^2 for the roll of each section with a top and a bottom (FishModel::
/// added_mass_terms), makes the added-mass matrix
///   A = sum_a M_a u_a u_a^T,   u_a = sum_{k} c_ak e_k (x) n_a,
/// one rank-1 term per motion: 13 for the section m fish against the 3n = 69 unknowns.
/// The step's system is then P (x) I_3 + A / dt, with P Tu's scalar matrix (semi-implicit:
/// M/dt + dt K~; symplectic: M/dt), solved either by Woodbury's identity on P's scalar factor or
/// as one 3n x 3n system banded in 3 x 3 blocks.

#include <Eigen/Core>
#include <optional>
#include <string_view>
#include <vector>

#include "fish/sim/block_band_ldlt.h"
#include "fish/sim/model.h"
#include "fish/sim/reactive_force.h"
#include "fish/sim/types.h"

namespace fish::sim {

/// How the step solves the system with the added mass. Both are exact (they agree to round-off).
enum class AddedMassSolver {
  /// Woodbury's identity on Tu's scalar LDL^T of P: the 3 x, y, z right-hand sides and the r = 13
  /// term columns through the 23 x 23 factor in one solve, then an r x r Cholesky (the default;
  /// docs/decisions.md, Cost).
  kWoodbury,
  /// The whole 3n x 3n system assembled and factored in 3 x 3 blocks (BlockBandLdlt).
  kBlockBand,
};
/// "woodbury" or "block-band".
const char* AddedMassSolverName(AddedMassSolver solver);
/// Parses an AddedMassSolverName; nullopt for anything else.
std::optional<AddedMassSolver> ParseAddedMassSolver(std::string_view name);

/// Adds scale x A v to out (per node; with v in length / s and scale in 1/s, force units), A from
/// the model's added-mass terms and the stations' lumped added masses and normals in scratch
/// (ComputeReactiveForces).
void AddAddedMassProduct(const FishModel& model, const ReactiveScratch& scratch,
                         const NodeMatrix& v, double scale, NodeMatrix& out);

/// Adds scale x A to the block system: term a's M_a c_ak c_al n_a n_a^T on every pair (k, l) of
/// its nodes' blocks (inside the model's profile: BuildModel puts every term's node pairs there).
void AddAddedMassBlocks(const FishModel& model, const ReactiveScratch& scratch, double scale,
                        BlockBandLdlt& system);

/// Row-major matrix of per-node columns (n rows, any number of columns).
using NodeColumns = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Scratch of the Woodbury solve, allocated once for a model (r = its number of added-mass terms).
struct WoodburyScratch {
  /// Allocates every buffer for the model.
  explicit WoodburyScratch(const FishModel& model);
  int rank;  ///< r, the number of added-mass terms.
  /// The step's right-hand side b (columns 0-2, force units) and the terms' node weights E
  /// (column 3 + a: c_k of term a on its nodes, dimensionless), solved with the scalar P in
  /// place by the caller: y = P^-1 b and P^-1 E, one solve with 3 + r columns (padded with
  /// zero columns to a multiple of 4).
  NodeColumns columns;
  /// For BandLdlt::Solve: at row k only the first leading_chunks[k] chunks of 4 columns can be
  /// nonzero in rows 0..k (the terms are in the order of their first node; FishModel).
  std::vector<int> leading_chunks;
  std::vector<double> capacitance;    ///< I + W G W, r x r row-major, dimensionless.
  std::vector<double> projection;     ///< W u_a^T y, then the capacitance's solution.
  std::vector<double> weight;         ///< W_a = sqrt(scale M_a), sqrt(mass / time).
  std::vector<double> push;           ///< (W c)_a n_a for every term: x, y, z and a zero, 4 r.
  std::vector<double> row_sum;        ///< One row of columns, summed over a term's nodes.
  std::vector<double> inverse_pivot;  ///< 1 / L_aa of the capacitance's Cholesky factor.
  std::vector<double> normal_dots;    ///< n_K . n_L for every pair of stations.
};

/// Writes b (rhs) and the terms' weights E into scratch.columns, for the caller's solve.
void SetWoodburyColumns(const FishModel& model, const NodeMatrix& rhs, WoodburyScratch& scratch);

/// Woodbury's identity, (P + U W^2 U^T)^-1 = P^-1 - P^-1 U W (I + W U^T P^-1 U W)^-1 W U^T P^-1,
/// for P (x) I_3 + scale A with W^2 = scale diag(M_a) and U = [u_a], u_a = E_a (x) n_a. Since
/// P^-1 u_a = (P^-1 E_a) (x) n_a, the caller solves only with the scalar P: woodbury.columns
/// must hold P^-1 [b E] (SetWoodburyColumns, then solved in place). Writes (P (x) I_3 + scale
/// A)^-1 b into rhs. False if the r x r capacitance is not positive definite (it is whenever P
/// is) or the result is not finite: a failed step.
bool WoodburyCorrect(const FishModel& model, const ReactiveScratch& scratch, double scale,
                     WoodburyScratch& woodbury, NodeMatrix& rhs);

}  // namespace fish::sim
