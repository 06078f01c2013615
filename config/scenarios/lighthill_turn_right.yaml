# Under Lighthill's reactive water (issue 6): cruise at speed 0.6 (1.86 Hz), a 180 degree turn
# to the right at 8 s (schedule entry 1), then cruise on at the new heading; 18 s (the lighthill
# runs stay under 20 s: docs/decisions.md, Balance). The turn holds the front and middle
# segments bent toward the turn while the back segment beats at 5 Hz to both sides around a bias
# toward it (turn_tail_swing): 180 degrees in about 2.2-2.3 s, 4.0-4.3 tail beats at the cruise
# frequency (6.3 at command 1.0; docs/gait.md, Lighthill turns). Same fish, water and swim map as
# lighthill_cruise.yaml.
fish: ../fish/tu_lighthill.yaml
simulation: {dt: 0.00025, duration: 18, integrator: semi-implicit}
water: {model: lighthill, viscosity: 0.02, added_mass_beta: 0.5, density: 0, current: [0, 0, 0]}
controller:
  phase_lag_deg: 110
  swim_map: [[0, 0.8, 0], [0.3, 1.0, 1], [1, 3.0, 0.9]]
  turn_bend: 1
  turn_tail_bias: 0.5
  turn_tail_swing: 1.5
  turn_frequency_hz: 5
schedule:
  - {at: 0, action: swim, speed: 0.6}
  - {at: 8, action: turn, direction: right, angle: 180}
fins: {enabled: true}
output: {every: 40}
