# A school under Lighthill's reactive water (issue 10): 100 fish of tu_lighthill.yaml cruising at
# speed 0.6 (1.86 Hz) for 5 s, each holding its own initial heading. Their centres of mass are
# laid out at random (seed 1) in a box of about 10 x 2 x 10 body lengths (the body is 26 length
# units long) so that no two fish overlap; headings spread +-20 degrees about +x and each fish's
# speed command by +-0.1. The fish do not interact through the water (or in any other way): each
# is an independent body in one world. Same water, fins, controller and swim as lighthill_cruise.yaml, at
# its dt (the implicit midpoint, 4 ms) and every 5th step written. 5 s, as
# school.yaml: its golden runs three times in the tests, under the sanitizers too (10 s until
# 2026-12-18: 800 s of the sanitizer suites' item time).
fish: ../fish/tu_lighthill.yaml
simulation: {dt: 0.004, duration: 5, integrator: implicit-midpoint}
water: {model: lighthill, viscosity: 0.02, added_mass_beta: 0.5, density: 0, current: [0, 0, 0]}
controller:
  phase_lag_deg: 110
  swim_map: [[0, 0.8, 0], [0.3, 1.0, 1], [1, 3.0, 0.9]]
schedule:
  - {at: 0, action: swim, speed: 0.6}
fins: {enabled: true}
school:
  count: 100
  shape: box
  center: [0, 0, 0]
  size: [260, 52, 260]
  heading_deg: 0
  heading_spread_deg: 20
  speed_spread: 0.1
  seed: 1
output: {every: 5}
