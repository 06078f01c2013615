#include "fish/sim/muscle.h"

#include "fish/sim/model.h"

namespace fish::sim {

MuscleCommand MuscleCommand::Mirrored() const {
  MuscleCommand m;
  for (int s = 0; s < kNumMuscleSegments; ++s) {
    m.at(s, Side::kLeft) = at(s, Side::kRight);
    m.at(s, Side::kRight) = at(s, Side::kLeft);
  }
  return m;
}

void MuscleRestLengths(const FishModel& model, const MuscleCommand& command,
                       std::vector<double>& rest_lengths) {
  for (const Muscle& m : model.muscles) {
    const double a = command.at(m.segment, m.side);
    rest_lengths[m.unit] = m.relaxed_length - a * (m.relaxed_length - m.contracted_length);
  }
}

}  // namespace fish::sim
