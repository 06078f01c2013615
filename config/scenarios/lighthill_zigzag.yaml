# Under Lighthill's reactive water (issue 6): cruise at speed 0.6 (1.86 Hz) with alternating
# 45 degree turns (left, right, left, right) every 3 s from 6 s; 18 s. Each turn aims from the
# heading held before it, so the fish ends near its start heading. The lighthill turn controller
# of lighthill_turn_left.yaml (docs/gait.md, Lighthill turns).
fish: ../fish/tu_lighthill.yaml
simulation: {dt: 0.004, duration: 18, integrator: implicit-midpoint}
water: {model: lighthill, viscosity: 0.02, added_mass_beta: 0.5, density: 0, current: [0, 0, 0]}
controller:
  phase_lag_deg: 110
  swim_map: [[0, 0.8, 0], [0.3, 1.0, 1], [1, 3.0, 0.9]]
  turn_bend: 1
  turn_tail_bias: 0.5
  turn_tail_swing: 0.7
  turn_frequency_hz: 3
  turn_ramp_s: 0.25
schedule:
  - {at: 0, action: swim, speed: 0.6}
  - {at: 6, action: turn, direction: left, angle: 45}
  - {at: 9, action: turn, direction: right, angle: 45}
  - {at: 12, action: turn, direction: left, angle: 45}
  - {at: 15, action: turn, direction: right, angle: 45}
fins: {enabled: true}
output: {every: 5}
