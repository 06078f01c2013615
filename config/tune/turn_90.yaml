# A 90 degree left turn in the fewest tail beats (issue 13): lighthill_turn_left.yaml's fish cruising at
# 0.6, turning 90 degrees at 3 s, 6 s per trial. Tuned: the turn controller's held bend, the
# tail's bias and swing, the turn rhythm and the turn gain. The turn must reach its target: the
# achieved angle is held near 90 degrees.
# fishsim tune config/tune/turn_90.yaml --out out/turn_90 (docs/tuning.md)
scenario: ../scenarios/lighthill_turn_left.yaml
set: [simulation.duration=6, schedule.1.at=3, schedule.1.angle=90]
parameters:
  - {path: controller.turn_bend, min: 0, max: 1}
  - {path: controller.turn_tail_bias, min: 0, max: 1}
  - {path: controller.turn_tail_swing, min: 0, max: 3}
  - {path: controller.turn_frequency_hz, min: 1, max: 8}
  - {path: controller.turn_gain_per_deg, min: 0.01, max: 1, scale: log, initial: 0.3}
objective:
  - {minimize: turns.0.tail_beats}
  - {figure: turns.0.achieved_deg, target: 90, weight: 0.05}
constraints:
  - {figure: turns.0.timed_out, max: 0}
optimizer: {method: cmaes, sigma0: 0.3}
budget: 200
seed: 1
