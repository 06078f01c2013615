#include "fish/sim/added_mass.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "fish/sim/result.h"
#include "target_clones.h"

namespace fish::sim {

const char* AddedMassSolverName(AddedMassSolver solver) {
  return solver == AddedMassSolver::kWoodbury ? "woodbury" : "block-band";
}

std::optional<AddedMassSolver> ParseAddedMassSolver(std::string_view name) {
  if (name == "woodbury") return AddedMassSolver::kWoodbury;
  if (name == "block-band") return AddedMassSolver::kBlockBand;
  return std::nullopt;
}

// (A v)_k = sum over the terms T reading node k of M_T c_k (n_T . sum_l c_l v_l) n_T, with
// M_T = factor M_K and n_T = n_K of the term's station K.
void AddAddedMassProduct(const FishModel& model, const ReactiveScratch& s, const NodeMatrix& v,
                         double scale, NodeMatrix& out) {
  for (const AddedMassTerm& term : model.added_mass_terms) {
    const Vec3& n = s.n[term.station];
    Vec3 sum = Vec3::Zero();
    for (size_t a = 0; a < term.nodes.size(); ++a)
      sum += term.weights[a] * v.row(term.nodes[a]).transpose();
    const Vec3 push = (scale * term.factor * s.lumped[term.station] * n.dot(sum)) * n;
    for (size_t a = 0; a < term.nodes.size(); ++a)
      out.row(term.nodes[a]) += term.weights[a] * push.transpose();
  }
}

// Term T adds scale M_T c_k c_l n n^T to block (k, l) for every pair of its nodes with k >= l
// (the diagonal blocks' lower triangles only), entry (r, c) as (C n_r) n_c with
// C = scale M_T c_k c_l, written through the block's offset in the storage (what
// BlockBandLdlt::Add would do entry by entry, in the same order: the same bits).
void AddAddedMassBlocks(const FishModel& model, const ReactiveScratch& s, double scale,
                        BlockBandLdlt& system) {
  double* storage = system.data();
  const int step = system.stride() - 1;  // scalar row R + 1 starts step doubles after row R
  for (const AddedMassTerm& term : model.added_mass_terms) {
    const Vec3& n = s.n[term.station];
    const double mass = scale * term.factor * s.lumped[term.station];
    for (size_t a = 0; a < term.nodes.size(); ++a) {
      for (size_t b = 0; b < term.nodes.size(); ++b) {
        const int k = term.nodes[a], l = term.nodes[b];
        if (l > k) continue;
        const double c = mass * term.weights[a] * term.weights[b];
        double* b0 = storage + system.Slot(3 * k, 3 * l);
        double* b1 = b0 + step;
        double* b2 = b1 + step;
        const double cn0 = c * n[0], cn1 = c * n[1], cn2 = c * n[2];
        b0[0] += cn0 * n[0];
        b1[0] += cn1 * n[0];
        b1[1] += cn1 * n[1];
        b2[0] += cn2 * n[0];
        b2[1] += cn2 * n[1];
        b2[2] += cn2 * n[2];
        if (k == l) continue;  // a diagonal block's lower triangle only
        b0[1] += cn0 * n[1];
        b0[2] += cn0 * n[2];
        b1[2] += cn1 * n[2];
      }
    }
  }
}

WoodburyScratch::WoodburyScratch(const FishModel& model)
    : rank(static_cast<int>(model.added_mass_terms.size())),
      // 3 + r columns, padded with zeros to a multiple of 4 (BandLdlt::Solve's fast path).
      columns(NodeColumns::Zero(model.num_nodes(), (3 + rank + 3) / 4 * 4)),
      leading_chunks(static_cast<size_t>(model.num_nodes()), 0),
      capacitance(static_cast<size_t>(rank * rank), 0.0),
      projection(static_cast<size_t>(rank), 0.0),
      weight(static_cast<size_t>(rank), 0.0),
      push(static_cast<size_t>(4 * rank), 0.0),
      row_sum(static_cast<size_t>(columns.cols()), 0.0),
      inverse_pivot(static_cast<size_t>(rank), 0.0),
      normal_dots(model.stations.size() * model.stations.size(), 0.0) {
  // Column 3 + a is zero above term a's first node; the b columns (0-2) are not.
  for (int k = 0; k < model.num_nodes(); ++k) {
    int last = 2;  // last column that may be nonzero in rows 0..k
    for (int a = 0; a < rank; ++a) {
      const std::vector<int>& nodes = model.added_mass_terms[a].nodes;
      if (*std::min_element(nodes.begin(), nodes.end()) <= k) last = std::max(last, 3 + a);
    }
    leading_chunks[k] = last / 4 + 1;
  }
}

void SetWoodburyColumns(const FishModel& model, const NodeMatrix& rhs, WoodburyScratch& w) {
  w.columns.setZero();
  w.columns.leftCols<3>() = rhs;
  for (int j = 0; j < w.rank; ++j) {
    const AddedMassTerm& term = model.added_mass_terms[j];
    for (size_t a = 0; a < term.nodes.size(); ++a)
      w.columns(term.nodes[a], 3 + j) = term.weights[a];
  }
}

namespace {

// In-place Cholesky of the r x r row-major SPD matrix c (lower triangle read and overwritten
// with L below the diagonal, c = L L^T; the inverse pivots 1 / L_kk into inv_pivot), right-looking
// so that each Schur update runs along contiguous rows (the left-looking form's inner dot products
// are one chain of dependent subtractions), then the solve L L^T x = b in place. col is r doubles
// of scratch. False unless every pivot is finite and positive.
[[gnu::always_inline]] inline bool CholeskySolve(int r, double* __restrict c, double* __restrict b,
                                                 double* __restrict col,
                                                 double* __restrict inv_pivot) {
  for (int k = 0; k < r; ++k) {
    const double d = c[k * r + k];
    if (!(d > 0 && std::isfinite(d))) return false;
    const double inv = 1.0 / std::sqrt(d);
    inv_pivot[k] = inv;
    for (int i = k + 1; i < r; ++i) col[i] = c[i * r + k] *= inv;
    for (int i = k + 1; i < r; ++i) {
      const double lik = col[i];
      double* row = c + i * r;
      for (int j = k + 1; j <= i; ++j) row[j] -= lik * col[j];
    }
  }
  for (int k = 0; k < r; ++k) {  // L y = b, column by column
    const double y = b[k] *= inv_pivot[k];
    for (int i = k + 1; i < r; ++i) b[i] -= c[i * r + k] * y;
  }
  for (int i = r - 1; i >= 0; --i) {  // L^T x = y: once x_i is final, x_k -= L(i,k) x_i
    const double x = b[i] *= inv_pivot[i];
    const double* row = c + i * r;
    for (int k = 0; k < i; ++k) b[k] -= row[k] * x;
  }
  return true;
}

}  // namespace

FISH_TARGET_CLONES_AVX2 bool WoodburyCorrect(const FishModel& model, const ReactiveScratch& s,
                                             double scale, WoodburyScratch& w, NodeMatrix& rhs) {
  const auto& terms = model.added_mass_terms;
  const int r = w.rank, n = model.num_nodes();
  const int stride = static_cast<int>(w.columns.cols());
  FISH_ASSERT(stride >= 3 + r && stride % 4 == 0 && rhs.rows() == n);
  const double* z = w.columns.data();  // row i: y_i (3), then (P^-1 E)_i (r), then zero padding
  double* __restrict weight = w.weight.data();
  double* __restrict cap = w.capacitance.data();
  double* __restrict proj = w.projection.data();
  double* __restrict sum = w.row_sum.data();
  for (int j = 0; j < r; ++j)
    weight[j] = std::sqrt(scale * terms[j].factor * s.lumped[terms[j].station]);
  // The stations' normals' dot products.
  const int stations = static_cast<int>(model.stations.size());
  double* __restrict nn = w.normal_dots.data();
  for (int a = 0; a < stations; ++a)
    for (int b = 0; b <= a; ++b) nn[a * stations + b] = nn[b * stations + a] = s.n[a].dot(s.n[b]);
  // Capacitance C = I + W G W, G_ab = u_a^T P^-1 u_b = (E_a^T P^-1 E_b)(n_a . n_b) (its lower
  // triangle), and the projections W_a u_a^T y, from the weighted sums of rows over each term's
  // nodes.
  for (int a = 0; a < r; ++a) {
    const AddedMassTerm& ta = terms[a];
    // Only columns 0 .. 3 + a are read: chunk by chunk, each chunk's sum in a register.
    const int used = (3 + a) / 4 + 1;
    const int num_nodes = static_cast<int>(ta.nodes.size());
    for (int c = 0; c < 4 * used; c += 4) {
      double acc[4] = {0.0, 0.0, 0.0, 0.0};
      for (int q = 0; q < num_nodes; ++q) {
        const double cq = ta.weights[q];
        const double* __restrict zq = z + ta.nodes[q] * stride + c;
        for (int k = 0; k < 4; ++k) acc[k] += cq * zq[k];
      }
      for (int k = 0; k < 4; ++k) sum[c + k] = acc[k];
    }
    const Vec3& na = s.n[ta.station];
    proj[a] = weight[a] * (na[0] * sum[0] + na[1] * sum[1] + na[2] * sum[2]);
    const double* nna = nn + ta.station * stations;
    for (int b = 0; b <= a; ++b)
      cap[a * r + b] =
          (a == b ? 1.0 : 0.0) + weight[a] * weight[b] * sum[3 + b] * nna[terms[b].station];
  }
  if (!CholeskySolve(r, cap, proj, sum, w.inverse_pivot.data())) return false;
  // x = y - sum_a (W c)_a (P^-1 E_a) (x) n_a: one 3-vector per term (padded to 4, so that each
  // node's sum runs two lanes at a time), then each node's sum.
  double* __restrict push = w.push.data();
  for (int j = 0; j < r; ++j) {
    const Vec3& nj = s.n[terms[j].station];
    const double c = weight[j] * proj[j];
    push[4 * j] = c * nj[0];
    push[4 * j + 1] = c * nj[1];
    push[4 * j + 2] = c * nj[2];
    push[4 * j + 3] = 0.0;
  }
  // Four nodes at a time: their sums are independent chains (each node's in the same order).
  constexpr int kNodes = 4;
  for (int i0 = 0; i0 < n; i0 += kNodes) {
    const int count = std::min(kNodes, n - i0);
    double acc[kNodes][4] = {};
    for (int q = 0; q < count; ++q)
      for (int k = 0; k < 3; ++k) acc[q][k] = z[(i0 + q) * stride + k];
    for (int j = 0; j < r; ++j) {
      const double* __restrict pj = push + 4 * j;
      for (int q = 0; q < kNodes; ++q) {
        const double e = q < count ? z[(i0 + q) * stride + 3 + j] : 0.0;
        for (int k = 0; k < 4; ++k) acc[q][k] -= e * pj[k];
      }
    }
    for (int q = 0; q < count; ++q)
      for (int k = 0; k < 3; ++k) rhs(i0 + q, k) = acc[q][k];
  }
  return rhs.allFinite();
}

}  // namespace fish::sim
