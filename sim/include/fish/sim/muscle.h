#pragma once
/// \file
/// Muscle activation and the rest-length kernel (docs/model.md sections d and m).

#include <array>
#include <vector>

#include "fish/sim/fish_def.h"

namespace fish::sim {

struct FishModel;

/// Activations of the six muscle groups (3 segments x 2 sides), each in [0, 1]: 0 relaxed
/// (natural rest length), 1 fully contracted. The input to Step from the motor controllers.
struct MuscleCommand {
  std::array<double, 2 * kNumMuscleSegments> values{};  ///< Indexed by Index(segment, side).
  /// Recruit the fast (white) fibres: activation 1 then means FishDef::fast_contracted_ratio x
  /// the natural length instead of contracted_ratio (a fast-start; the swim leaves it false).
  bool fast_fibres = false;

  /// Flat index of a (segment, side) pair.
  static constexpr int Index(int segment, Side side) {
    return 2 * segment + static_cast<int>(side);
  }
  /// Activation of one group.
  double& at(int segment, Side side) { return values[Index(segment, side)]; }
  double at(int segment, Side side) const { return values[Index(segment, side)]; }
  /// The mirror image: left and right swapped in every segment.
  MuscleCommand Mirrored() const;
  friend bool operator==(const MuscleCommand&, const MuscleCommand&) = default;
};

/// Rest-length kernel: for each muscle, l = l_r - a (l_r - l_c), with l_r its relaxed (natural)
/// length, l_c = contracted_ratio * l_r (fast_contracted_ratio * l_r when the command recruits
/// the fast fibres) and a its group's activation (docs/model.md section m: the rest length moves
/// between the relaxed and fully contracted lengths). Writes only the muscle
/// units' entries of rest_lengths (size num_units); the others keep their natural lengths.
void MuscleRestLengths(const FishModel& model, const MuscleCommand& command,
                       std::vector<double>& rest_lengths);

}  // namespace fish::sim
