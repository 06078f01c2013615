#include "dense_tu_peer.h"

#include <cmath>
#include <numbers>

namespace fish::bench {

DenseTuPeer::DenseTuPeer(const sim::FishModel& model, double dt, double frequency_hz)
    : n_(model.num_nodes()),
      nose_(model.nose),
      dt_(dt),
      omega_(2 * std::numbers::pi * frequency_hz),
      units_(model.units),
      mass_(model.masses),
      muscle_segment_(units_.size(), -1),
      muscle_sign_(units_.size(), 0),
      relaxed_(units_.size(), 0),
      contracted_(units_.size(), 0),
      x_(static_cast<size_t>(n_)),
      v_(static_cast<size_t>(n_), V3{0, 0, 0}),
      f_(static_cast<size_t>(n_)),
      secant_(units_.size()),
      a_(static_cast<size_t>(n_ * n_)),
      b_(static_cast<size_t>(n_)) {
  for (int i = 0; i < n_; ++i)
    for (int q = 0; q < 3; ++q) x_[static_cast<size_t>(i)][q] = model.rest_positions[i][q];
  for (const sim::Muscle& m : model.muscles) {
    const auto u = static_cast<size_t>(m.unit);
    muscle_segment_[u] = m.segment;
    muscle_sign_[u] = m.side == sim::Side::kLeft ? 1 : -1;
    relaxed_[u] = m.relaxed_length;
    contracted_[u] = m.contracted_length;
  }
}

void DenseTuPeer::Forces() {
  for (V3& f : f_) f = {0, 0, 0};
  for (size_t u = 0; u < units_.size(); ++u) {
    const sim::Unit& s = units_[u];
    const V3 &xi = x_[static_cast<size_t>(s.i)], &xj = x_[static_cast<size_t>(s.j)];
    const V3 &vi = v_[static_cast<size_t>(s.i)], &vj = v_[static_cast<size_t>(s.j)];
    V3 r;
    double len2 = 0, rdot = 0;
    for (int q = 0; q < 3; ++q) {
      r[q] = xj[q] - xi[q];
      len2 += r[q] * r[q];
      rdot += (vj[q] - vi[q]) * r[q];
    }
    const double len = std::sqrt(len2);
    double rest = s.rest_length;
    if (muscle_segment_[u] >= 0) {
      // Left and right in antiphase; the back segment a quarter cycle behind.
      const double phase = omega_ * t_ - (muscle_segment_[u] == 2 ? std::numbers::pi / 2 : 0);
      const double a = 0.5 * (1 + muscle_sign_[u] * std::sin(phase));
      rest = relaxed_[u] + a * (contracted_[u] - relaxed_[u]);
    }
    const double n = (s.stiffness * (len - rest) + s.damping * rdot / len) / len;
    secant_[u] = n;
    for (int q = 0; q < 3; ++q) {
      f_[static_cast<size_t>(s.i)][q] += n * r[q];
      f_[static_cast<size_t>(s.j)][q] -= n * r[q];
    }
  }
  // Drag: -k |v| v per node.
  constexpr double kDrag = 0.05;
  for (int i = 0; i < n_; ++i) {
    V3& v = v_[static_cast<size_t>(i)];
    const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int q = 0; q < 3; ++q) f_[static_cast<size_t>(i)][q] -= kDrag * speed * v[q];
  }
}

void DenseTuPeer::Step() {
  Forces();
  // The system and its right-hand sides.
  auto at = [this](int i, int j) -> double& { return a_[static_cast<size_t>(i * n_ + j)]; };
  std::fill(a_.begin(), a_.end(), 0.0);
  for (int i = 0; i < n_; ++i) {
    const double m = mass_[static_cast<size_t>(i)] / dt_;
    at(i, i) = m;
    for (int q = 0; q < 3; ++q)
      b_[static_cast<size_t>(i)][q] =
          m * v_[static_cast<size_t>(i)][q] + f_[static_cast<size_t>(i)][q];
  }
  for (size_t u = 0; u < units_.size(); ++u) {
    const int i = units_[u].i, j = units_[u].j;
    const double k = dt_ * secant_[u];
    at(i, i) += k;
    at(j, j) += k;
    at(i, j) -= k;
    at(j, i) -= k;
  }
  // Dense LDL^T in place: L below the diagonal, D on it.
  for (int j = 0; j < n_; ++j) {
    double d = at(j, j);
    for (int k = 0; k < j; ++k) d -= at(j, k) * at(j, k) * at(k, k);
    at(j, j) = d;
    for (int i = j + 1; i < n_; ++i) {
      double s = at(i, j);
      for (int k = 0; k < j; ++k) s -= at(i, k) * at(j, k) * at(k, k);
      at(i, j) = s / d;
    }
  }
  // L y = b, D z = y, L^T v' = z, for the three axes at once.
  for (int i = 0; i < n_; ++i)
    for (int k = 0; k < i; ++k)
      for (int q = 0; q < 3; ++q)
        b_[static_cast<size_t>(i)][q] -= at(i, k) * b_[static_cast<size_t>(k)][q];
  for (int i = 0; i < n_; ++i)
    for (int q = 0; q < 3; ++q) b_[static_cast<size_t>(i)][q] /= at(i, i);
  for (int i = n_ - 1; i >= 0; --i)
    for (int k = i + 1; k < n_; ++k)
      for (int q = 0; q < 3; ++q)
        b_[static_cast<size_t>(i)][q] -= at(k, i) * b_[static_cast<size_t>(k)][q];
  for (int i = 0; i < n_; ++i) {
    v_[static_cast<size_t>(i)] = b_[static_cast<size_t>(i)];
    for (int q = 0; q < 3; ++q)
      x_[static_cast<size_t>(i)][q] += dt_ * v_[static_cast<size_t>(i)][q];
  }
  t_ += dt_;
}

}  // namespace fish::bench
