#include "fish/sim/muscle.h"

#include "fish/sim/model.h"

namespace fish::sim {

MuscleCommand MuscleCommand::Mirrored() const {
  MuscleCommand m;
  m.fast_fibres = fast_fibres;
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
    const double l_c = command.fast_fibres ? m.fast_contracted_length : m.contracted_length;
    rest_lengths[m.unit] = m.relaxed_length - a * (m.relaxed_length - l_c);
  }
}

}  // namespace fish::sim
