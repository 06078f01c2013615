# Under Lighthill's reactive water (issue 6): cruise at speed 0.6 (1.86 Hz), a 180 degree turn
# to the right at 8 s (schedule entry 1), then cruise on at the new heading; 18 s (the lighthill
# runs stay under 20 s: docs/decisions.md, Balance). The turn holds the front and middle
# segments bent toward the turn while the back segment beats at 3 Hz to both sides around a bias
# toward it (turn_tail_swing), its depth eased in over a quarter second (turn_ramp_s). The
# earlier 5 Hz, 1.5-swing turn was quicker but a sprint, and balanced on a knife's edge: a nose
# raised 1e-6 body lengths grew into a pitch mode that folded the body (docs/gait.md, Lighthill
# turns). Same fish, water and swim map as lighthill_cruise.yaml.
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
  - {at: 8, action: turn, direction: right, angle: 180}
fins: {enabled: true}
output: {every: 5}
