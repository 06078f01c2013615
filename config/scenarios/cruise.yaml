# Cruise: swim at speed 0.6 for 20 s, holding the heading.
fish: ../fish/tu.yaml
simulation: {dt: 0.002, duration: 20, integrator: semi-implicit}
water: {viscosity: 1.0, current: [0, 0, 0]}
controller:
  swim_map:
    - [0.0, 1.2, 0.0]
    - [1.0, 2.0, 1.0]
  phase_lag_deg: 90
schedule:
  - {at: 0, action: swim, speed: 0.6}
output: {every: 10}
