# A 90 degree left turn in the fewest tail beats (issue 13): turn_left.yaml's 25 cm fish in
# Taylor's water cruising at 0.6 (speed hold on), turning 90 degrees at 8 s (steady by then),
# 11 s per trial. Tuned: the turn controller (cruise.yaml's hand-set values: the depth's ease-in
# 0.25 s, the held bend 1, the tail's bias 1 and swing 0.7, the turn rhythm 3 Hz). The turn must
# reach its target (the achieved angle is held near 90 degrees) and stay a routine turn, not a
# sprint (docs/water.md, Targets): every half second of it at 0.5-1.1 x the speed of the second
# before it.
# fishsim tune config/tune/turn_90.yaml --out out/turn_90 (docs/tuning.md)
scenario: ../scenarios/turn_left.yaml
set: [simulation.duration=11, schedule.1.angle=90]
parameters:
  - {path: controller.turn_ramp_s, min: 0, max: 0.5}
  - {path: controller.turn_bend, min: 0, max: 1}
  - {path: controller.turn_tail_bias, min: 0, max: 1}
  - {path: controller.turn_tail_swing, min: 0, max: 1.5}
  - {path: controller.turn_frequency_hz, min: 1.5, max: 5}
objective:
  - {minimize: turns.0.tail_beats}
  - {figure: turns.0.achieved_deg, target: 90, weight: 0.05}
constraints:
  - {figure: turns.0.timed_out, max: 0}
  - {figure: turns.0.speed_ratio_max, max: 1.1}
  - {figure: turns.0.speed_ratio_min, min: 0.5}
optimizer: {method: cmaes, sigma0: 0.3}
budget: 200
seed: 1
