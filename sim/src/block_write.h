#pragma once
// Writing 3 x 3 blocks straight into BlockBandLdlt's storage (its data(), Slot() and stride()),
// for the assemblies that add a block per unit. Internal to fish::sim.

namespace fish::sim {

// Adds the lower triangle of the block g[9] (row-major) to the diagonal block whose entry (0, 0)
// is at d (scalar rows step doubles apart).
inline void AddLowerTriangle(const double* g, int step, double* d) {
  d[0] += g[0];
  d[step] += g[3];
  d[step + 1] += g[4];
  d[2 * step] += g[6];
  d[2 * step + 1] += g[7];
  d[2 * step + 2] += g[8];
}

// Subtracts the block g[9] (row-major) from the off-diagonal block whose entry (0, 0) is at o.
inline void SubtractBlock(const double* g, int step, double* o) {
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) o[row * step + col] -= g[3 * row + col];
}

}  // namespace fish::sim
