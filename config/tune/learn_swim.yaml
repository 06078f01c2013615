# Learn a swimming cycle from rest (issue 13; Grzeszczuk & Terzopoulos 1995, their first stage:
# search in actuator space with no assumed form). The SI fish of cruise.yaml in Taylor's water
# plays a learned cycle (schedule action cycle) whose six muscle groups start relaxed, every
# control point 0: the fish starts at rest. CMA-ES searches the 24 control points (4 per group,
# each in [0, 1]) and the cycle frequency for the hand-made swim map's speed at command 0.6
# (1.55 body lengths/s over the same 5 s from rest), a straight course (the cycle is open loop,
# with no heading hold), the least effort and the smoothest activations, with a fish's gait
# (tail amplitude at most 0.3 body lengths, Strouhal number 0.2-0.4, stride 0.5-0.8 body lengths
# per beat). 600 trials of 5 s; docs/tuning.md, Learned muscle actions, has the figures.
#   fishsim tune config/tune/learn_swim.yaml --out out/learn_swim
#   fishsim fourier out/learn_swim/tuned.yaml --harmonics 2 --out out/learn_swim/compact.yaml
scenario: ../scenarios/cruise.yaml
set:
  - simulation.duration=5
  - "schedule=[{at: 0, action: cycle}]"
  - >-
    controller.cycle={frequency_hz: 2,
    front_left: [0, 0, 0, 0],
    front_right: [0, 0, 0, 0],
    middle_left: [0, 0, 0, 0],
    middle_right: [0, 0, 0, 0],
    back_left: [0, 0, 0, 0],
    back_right: [0, 0, 0, 0]}
parameters:
  - {path: controller.cycle.frequency_hz, min: 0.5, max: 4}
  - {path: controller.cycle.front_left.0, min: 0, max: 1}
  - {path: controller.cycle.front_left.1, min: 0, max: 1}
  - {path: controller.cycle.front_left.2, min: 0, max: 1}
  - {path: controller.cycle.front_left.3, min: 0, max: 1}
  - {path: controller.cycle.front_right.0, min: 0, max: 1}
  - {path: controller.cycle.front_right.1, min: 0, max: 1}
  - {path: controller.cycle.front_right.2, min: 0, max: 1}
  - {path: controller.cycle.front_right.3, min: 0, max: 1}
  - {path: controller.cycle.middle_left.0, min: 0, max: 1}
  - {path: controller.cycle.middle_left.1, min: 0, max: 1}
  - {path: controller.cycle.middle_left.2, min: 0, max: 1}
  - {path: controller.cycle.middle_left.3, min: 0, max: 1}
  - {path: controller.cycle.middle_right.0, min: 0, max: 1}
  - {path: controller.cycle.middle_right.1, min: 0, max: 1}
  - {path: controller.cycle.middle_right.2, min: 0, max: 1}
  - {path: controller.cycle.middle_right.3, min: 0, max: 1}
  - {path: controller.cycle.back_left.0, min: 0, max: 1}
  - {path: controller.cycle.back_left.1, min: 0, max: 1}
  - {path: controller.cycle.back_left.2, min: 0, max: 1}
  - {path: controller.cycle.back_left.3, min: 0, max: 1}
  - {path: controller.cycle.back_right.0, min: 0, max: 1}
  - {path: controller.cycle.back_right.1, min: 0, max: 1}
  - {path: controller.cycle.back_right.2, min: 0, max: 1}
  - {path: controller.cycle.back_right.3, min: 0, max: 1}
objective:
  - {figure: mean_speed_bl_per_s, target: 1.55, weight: 20}
  - {figure: heading_change_deg, target: 0, weight: 0.002}
  - {minimize: effort, weight: 1}
  - {minimize: activation_rate, weight: 0.001}
constraints:
  - {figure: tail_beat_amplitude_bl, max: 0.3}
  - {figure: strouhal, min: 0.2, max: 0.4}
  - {figure: stride_length_bl, min: 0.5, max: 0.8}
optimizer: {method: cmaes, sigma0: 0.3}
budget: 600
seed: 1
