# Calibration by tuning (issue 13): regenerate the routine turn of cruise.yaml's controller (the
# depth's ease-in turn_ramp_s 0.25 s, the held bend turn_bend 1, the tail's bias turn_tail_bias
# 1 and swing turn_tail_swing 0.7, the turn rhythm turn_frequency_hz 3 Hz) on turn_left.yaml's
# 180 degree turn at 8 s (speed hold on, as shipped), 13 s per trial: the tightest and quickest
# turn (the smallest turn radius, then the shortest time) that stays a routine turn and not a
# sprint, every half second of it at 0.5-1.1 x the speed of the second before it (docs/water.md,
# Calibration item 7 and Targets), reaching its 180 degrees. docs/tuning.md, Calibration by
# tuning, compares the result with the hand-set turn, left and right.
#   fishsim tune config/tune/calibrate_turn.yaml --out out/calibrate_turn
scenario: ../scenarios/turn_left.yaml
set: [simulation.duration=13]
parameters:
  - {path: controller.turn_ramp_s, min: 0, max: 0.5}
  - {path: controller.turn_bend, min: 0.5, max: 1}
  - {path: controller.turn_tail_bias, min: 0.5, max: 1}
  - {path: controller.turn_tail_swing, min: 0.2, max: 1.5}
  - {path: controller.turn_frequency_hz, min: 2, max: 4}
objective:
  - {minimize: min_turn_radius_bl, weight: 1}
  - {minimize: turns.0.duration_s, weight: 0.3}
  - {figure: turns.0.achieved_deg, target: 180, weight: 0.01}
constraints:
  - {figure: turns.0.timed_out, max: 0}
  - {figure: turns.0.speed_ratio_max, max: 1.1}
  - {figure: turns.0.speed_ratio_min, min: 0.5}
optimizer: {method: cmaes, sigma0: 0.3}
budget: 120
seed: 1
