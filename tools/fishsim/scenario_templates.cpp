#include "fishsim/scenario_templates.h"

#include <map>

namespace fishsim {
namespace {

// The parts every kind shares: the fish, time, water, controller and fins of cruise.yaml.
const char* const kHeadTop =
    R"(# Every key, unit, range and default: docs/scenarios.md. Run it with `fishsim run FILE`,
# change a value for one run with `--set KEY.PATH=VALUE` (for example --set schedule.0.speed=0.8).
#
# Units are SI (m, kg, s). The fish: the shipped Tu & Terzopoulos body at 25 cm and 0.305 kg.
# A relative path is taken from this file's folder, then from the search path (FISHSIM_PATH, the
# installed share/fishsim, docs/install.md). Or start from another scenario with
# `base: OTHER.yaml` and keep only the keys that differ.
fish: fish/tu_25cm.yaml
simulation:
  dt: 0.008                 # time step, s (the implicit midpoint needs 4 ms, Tu's scheme 0.5 ms)
)";  // then the duration line (Make)

const char* const kHeadRest =
    R"(  integrator: rosenbrock-w # second order, stable at large dt; or implicit-midpoint, semi-implicit
water:
  model: taylor             # taylor (reactive added mass + drag and friction), lighthill, tu
  density: 1000             # kg/m^3, fresh water
  kinematic_viscosity: 1.0e-6  # m^2/s, sets the Reynolds number of the skin friction
  added_mass_beta: 1        # Lighthill's slender-body added mass x this, [0, 1]
  crossflow_drag: 1.2       # C_D across each body section
  skin_friction: turbulent  # flat-plate law of the friction along it: laminar, turbulent, ittc1957
  friction_factor: 2        # x the law's C_f (form drag and the swimming boundary layer)
  current: [0, 0, 0]        # uniform water velocity, m/s
controller:
  phase_lag_deg: 50         # lag of the back segment behind the middle one, degrees
  # speed command -> [speed, tail-beat frequency Hz, peak activation, optional own phase lag
  # in degrees (else phase_lag_deg)], interpolated linearly
  swim_map: [[0, 0.8, 0, 20], [0.3, 1.0, 1, 20], [0.6, 2.0, 0.95], [1, 4.0, 0.6]]
  heading_gain_per_deg: 0.2 # heading hold while swimming, bend per degree of error
  # speed hold: beat harder while slower than the command's steady speed (BL/s)
  speed_hold_gain: 0.5      # command per BL/s of speed error
  speed_targets: [[0, 0], [0.1, 0.173], [0.2, 0.424], [0.3, 0.738], [0.45, 1.146], [0.6, 1.546], [0.8, 2.322], [1, 2.986]]
)";

const char* const kTurnController =
    R"(  # the routine turn of turn_left.yaml: front and middle bent, the tail beating at 3 Hz
  turn_ramp_s: 0.25         # the bend eases in over this time, s
  turn_bend: 1
  turn_tail_bias: 1
  turn_tail_swing: 0.7
  turn_frequency_hz: 3
  turn_tolerance_deg: 3     # a turn ends this close to its target, degrees
)";

const char* const kFins = R"(fins:
  enabled: true             # the pectoral fins hold the fish level (roll and pitch)
  coefficient: 940          # fin lift law k = pi rho U at about the cruise speed, kg/(m^2 s)
)";

const char* const kCruiseSchedule =
    R"(# Timed commands, `at` in s; before the first the fish glides (relaxed).
schedule:
  - {at: 0, action: swim, speed: 0.6}   # speed command in [0, 1]: 0.6 beats the tail at 2 Hz
)";

const char* const kTurnSchedule =
    R"(# Timed commands, `at` in s: cruise, a 90 degree turn to the left at 4 s, cruise on.
schedule:
  - {at: 0, action: swim, speed: 0.6}   # speed command in [0, 1]
  - {at: 4, action: turn, direction: left, angle: 90}   # angle in degrees, (0, 360]
)";

const char* const kSchool =
    R"(# Many fish: 10 of the same body, centres of mass laid out at random (seeded) in a box with
# no overlap; they do not interact. Each holds its own heading.
school:
  count: 10
  shape: box                # or sphere (with radius)
  center: [0, 0, 0]         # m
  size: [1.25, 0.25, 1.25]  # edge lengths along x, y, z, m (5 x 1 x 5 body lengths)
  heading_deg: 0            # mean initial heading, degrees, left positive
  heading_spread_deg: 20    # each heading is heading_deg + U(-20, 20)
  speed_spread: 0.1         # each fish's speed command is shifted by U(-0.1, 0.1)
  seed: 1                   # seed of the layout (recorded in the summary)
)";

const char* const kOutput = R"(output:
  every: 5                  # write every 5th step to trajectory.csv (every 20 ms here)
  nodes: false              # also write every node's position
)";

std::string Make(const std::string& duration, const char* controller_extra, const char* schedule,
                 const char* school) {
  // The duration's comment lines up with the others' (column 29).
  std::string line = "  duration: " + duration;
  line += std::string(line.size() < 28 ? 28 - line.size() : 1, ' ') + "# simulated time, s\n";
  return kHeadTop + line + kHeadRest + controller_extra + kFins + schedule + school + kOutput;
}

const std::map<std::string, std::string>& Templates() {
  static const std::map<std::string, std::string> t = {
      {"cruise",
       "# A fish cruising straight at speed command 0.6 for 20 s (fishsim init --kind cruise).\n" +
           Make("20", "", kCruiseSchedule, "")},
      {"turn",
       "# Cruise, a 90 degree turn to the left, cruise on: 12 s (fishsim init --kind turn).\n" +
           Make("12", kTurnController, kTurnSchedule, "")},
      {"school", "# Ten fish cruising in a box for 5 s (fishsim init --kind school).\n" +
                     Make("5", "", kCruiseSchedule, kSchool)},
  };
  return t;
}

}  // namespace

const std::string* ScenarioTemplate(const std::string& kind) {
  const auto& t = Templates();
  const auto it = t.find(kind);
  return it == t.end() ? nullptr : &it->second;
}

std::string ScenarioTemplateKinds() { return "cruise, turn, school"; }

}  // namespace fishsim
