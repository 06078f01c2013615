#pragma once
/// \file
/// FishState: the minimal integration state (docs/architecture.md section 2, level 3): exactly what
/// is checkpointed, restored, hashed and written to goldens.

#include <cstdint>

#include "fish/sim/model.h"
#include "fish/sim/muscle.h"
#include "fish/sim/types.h"

namespace fish::sim {

/// The state of one fish at one instant.
struct FishState {
  double time = 0.0;         ///< Simulated time, s: t0 + step x dt (Step recomputes, not sums).
  std::int64_t step = 0;     ///< Steps taken since the start.
  NodeMatrix positions;      ///< Node positions, length units, one row per node.
  NodeMatrix velocities;     ///< Node velocities, length units / s.
  MuscleCommand activation;  ///< Muscle activations applied by the last step, each in [0, 1].
};

/// The model's rest pose: rest positions, zero velocities, relaxed muscles, t = 0.
FishState RestState(const FishModel& model);

/// FNV-1a (64-bit) over the bytes of time, step, positions, velocities and activations, and one
/// byte more when the activation recruits the fast fibres: equal states give equal hashes on the
/// same platform (docs/architecture.md section 4).
std::uint64_t StateHash(const FishState& state);

}  // namespace fish::sim
