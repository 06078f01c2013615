#pragma once
// A learned cycle for the tests: --set overrides that give a scenario a controller.cycle of
// eight points per group (a travelling wave, the back lagging, no assumed form beyond that) and
// a schedule that plays it from t = 0.

#include <string>
#include <vector>

namespace fish::testing {

/// The overrides; frequency_hz is not a divisor of common checkpoint times, so a checkpoint
/// falls mid-cycle.
inline std::vector<std::string> LearnedCycleSets(const std::string& frequency_hz = "1.37") {
  return {"controller.cycle={frequency_hz: " + frequency_hz +
              ", front_left: [0, 0, 0.1, 0.2, 0.1, 0, 0, 0],"
              " front_right: [0.1, 0.2, 0.1, 0, 0, 0, 0, 0],"
              " middle_left: [0.1, 0.5, 0.9, 1, 0.6, 0.2, 0, 0],"
              " middle_right: [0.6, 0.2, 0, 0, 0.1, 0.5, 0.9, 1],"
              " back_left: [0, 0.1, 0.5, 0.9, 1, 0.6, 0.2, 0],"
              " back_right: [1, 0.6, 0.2, 0, 0, 0.1, 0.5, 0.9]}",
          "schedule=[{at: 0, action: cycle}]"};
}

}  // namespace fish::testing
