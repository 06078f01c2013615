#pragma once
/// \file
/// Two steps timed side by side: alternating blocks of each, so that both see the same machine
/// load (the machine is shared and noisy), and the median over the pairs of blocks.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

namespace fish::bench {

/// Medians over the pairs of blocks: of b's time over a's, and of each one's time per step.
struct PairedTimes {
  double ratio = 0;  ///< Median of (b's ns per step) / (a's ns per step).
  double a_ns = 0;   ///< Median ns per step of a.
  double b_ns = 0;   ///< Median ns per step of b.
};

/// The median of v (the upper one for an even count).
inline double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// Runs `pairs` pairs of `block` calls of step_a and of step_b (which one goes first alternates,
/// so neither always follows the other) and returns the medians.
template <typename A, typename B>
PairedTimes TimeAlternating(int block, int pairs, A&& step_a, B&& step_b) {
  auto time = [block](auto& step) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < block; ++k) step();
    return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
           block;
  };
  std::vector<double> ratio, a_ns, b_ns;
  for (int p = 0; p < pairs; ++p) {
    double a, b;
    if (p % 2 == 0) {
      a = time(step_a);
      b = time(step_b);
    } else {
      b = time(step_b);
      a = time(step_a);
    }
    a_ns.push_back(a);
    b_ns.push_back(b);
    ratio.push_back(b / a);
  }
  return {Median(ratio), Median(a_ns), Median(b_ns)};
}

}  // namespace fish::bench
