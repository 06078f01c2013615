#pragma once
// Shared helpers for the sim tests.

#include <gtest/gtest.h>

#include "fish/sim/default_fish.h"
#include "fish/sim/model.h"

namespace fish::sim::testing {

/// The default (section m) model; fails the test if it does not build.
inline FishModel DefaultModel() {
  auto m = BuildModel(DefaultFishDef());
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  return m.value();
}

}  // namespace fish::sim::testing
