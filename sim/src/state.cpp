#include "fish/sim/state.h"

#include <cstring>

namespace fish::sim {
namespace {

constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

void HashBytes(std::uint64_t& h, const void* data, size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t k = 0; k < size; ++k) {
    h ^= p[k];
    h *= kFnvPrime;
  }
}

}  // namespace

FishState RestState(const FishModel& model) {
  FishState s;
  const int n = model.num_nodes();
  s.positions.resize(n, 3);
  for (int k = 0; k < n; ++k) s.positions.row(k) = model.rest_positions[k].transpose();
  s.velocities = NodeMatrix::Zero(n, 3);
  return s;
}

std::uint64_t StateHash(const FishState& state) {
  std::uint64_t h = kFnvOffset;
  HashBytes(h, &state.time, sizeof state.time);
  HashBytes(h, &state.step, sizeof state.step);
  HashBytes(h, state.positions.data(),
            sizeof(double) * static_cast<size_t>(state.positions.size()));
  HashBytes(h, state.velocities.data(),
            sizeof(double) * static_cast<size_t>(state.velocities.size()));
  HashBytes(h, state.activation.values.data(), sizeof(double) * state.activation.values.size());
  // The fast fibres only when recruited, so that every state without them hashes as before.
  if (state.activation.fast_fibres) {
    const unsigned char fast = 1;
    HashBytes(h, &fast, 1);
  }
  return h;
}

}  // namespace fish::sim
