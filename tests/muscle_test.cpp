// Muscle rest lengths and commands (sim/src/muscle.cpp, sim/src/sine_drive.cpp).

#include "fish/sim/muscle.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fish/sim/metrics.h"
#include "fish/sim/sine_drive.h"
#include "test_fish.h"

namespace fish::sim {
namespace {

TEST(MuscleRestLength, MovesLinearlyFromRelaxedToContracted) {
  const FishModel m = testing::DefaultModel();
  std::vector<double> rest = NaturalRestLengths(m);
  MuscleCommand c;
  c.at(1, Side::kLeft) = 1.0;
  c.at(2, Side::kRight) = 0.4;
  MuscleRestLengths(m, c, rest);
  for (const Muscle& mu : m.muscles) {
    const double a = c.at(mu.segment, mu.side);
    EXPECT_DOUBLE_EQ(rest[mu.unit],
                     mu.relaxed_length + a * (mu.contracted_length - mu.relaxed_length));
  }
  // Non-muscle units keep their natural lengths; relaxed muscles exactly theirs.
  for (int u = 0; u < m.num_units(); ++u)
    if (m.units[u].unit_class != UnitClass::kMuscle) {
      EXPECT_EQ(rest[u], m.units[u].rest_length);
    }
  MuscleRestLengths(m, MuscleCommand{}, rest);
  for (int u = 0; u < m.num_units(); ++u) EXPECT_EQ(rest[u], m.units[u].rest_length);
}

TEST(MuscleRestLength, FastFibresMoveTowardTheFastContractedLength) {
  FishDef def = DefaultFishDef();
  def.fast_contracted_ratio = 0.5;
  const auto built = BuildModel(def);
  ASSERT_TRUE(built.ok());
  const FishModel& m = built.value();
  std::vector<double> rest = NaturalRestLengths(m);
  MuscleCommand c;
  c.at(0, Side::kLeft) = 1.0;
  c.at(2, Side::kLeft) = 0.4;
  c.fast_fibres = true;
  MuscleRestLengths(m, c, rest);
  for (const Muscle& mu : m.muscles) {
    const double a = c.at(mu.segment, mu.side);
    EXPECT_DOUBLE_EQ(mu.fast_contracted_length, 0.5 * mu.relaxed_length);
    EXPECT_DOUBLE_EQ(rest[mu.unit], mu.relaxed_length * (1.0 - 0.5 * a));
  }
  // The slow fibres keep the fish's contracted_ratio (0.75 here) for the same activations.
  c.fast_fibres = false;
  MuscleRestLengths(m, c, rest);
  for (const Muscle& mu : m.muscles)
    EXPECT_DOUBLE_EQ(rest[mu.unit], mu.relaxed_length * (1.0 - 0.25 * c.at(mu.segment, mu.side)));
  EXPECT_FALSE(c.Mirrored().fast_fibres);
  c.fast_fibres = true;
  EXPECT_TRUE(c.Mirrored().fast_fibres);
}

TEST(MuscleCommand, MirroredSwapsSides) {
  MuscleCommand c;
  c.at(0, Side::kLeft) = 0.1;
  c.at(1, Side::kRight) = 0.7;
  const MuscleCommand m = c.Mirrored();
  EXPECT_EQ(m.at(0, Side::kRight), 0.1);
  EXPECT_EQ(m.at(1, Side::kLeft), 0.7);
  EXPECT_EQ(m.at(0, Side::kLeft), 0.0);
  EXPECT_EQ(m.Mirrored(), c);
}

TEST(SineDrive, SidesAreInAntiphaseAndBackSegmentLags) {
  SineDrive d;
  d.ramp_s = 0;
  d.depth = 0.8;
  for (double t = 0; t < 8; t += 0.37) {
    const MuscleCommand c = SineDriveCommand(d, t);
    for (int s = 1; s < 3; ++s) {
      EXPECT_NEAR(c.at(s, Side::kLeft) + c.at(s, Side::kRight), 0.8, 1e-15);  // antiphase
      EXPECT_GE(c.at(s, Side::kLeft), 0);
      EXPECT_LE(c.at(s, Side::kLeft), 0.8);
    }
    EXPECT_EQ(c.at(0, Side::kLeft), 0.0);
    // The back segment repeats the middle one a quarter period later (lag pi/2).
    const MuscleCommand later = SineDriveCommand(d, t + 0.25 / d.frequency_hz);
    EXPECT_NEAR(later.at(2, Side::kLeft), c.at(1, Side::kLeft), 1e-12);
  }
}

TEST(SineDrive, StartsRelaxedAndIsContinuous) {
  const SineDrive d;
  const MuscleCommand c0 = SineDriveCommand(d, 0.0);
  for (double a : c0.values) EXPECT_EQ(a, 0.0);
  MuscleCommand prev = c0;
  for (double t = 1e-3; t < 10; t += 1e-3) {
    const MuscleCommand c = SineDriveCommand(d, t);
    for (size_t g = 0; g < c.values.size(); ++g)
      EXPECT_LT(std::abs(c.values[g] - prev.values[g]), 0.01);
    prev = c;
  }
}

}  // namespace
}  // namespace fish::sim
