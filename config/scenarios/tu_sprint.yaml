# Sprint: swim at full speed (1.0) for 20 s, holding the heading.
fish: ../fish/tu.yaml
simulation: {dt: 0.002, duration: 20, integrator: semi-implicit}
water: {viscosity: 0.1, current: [0, 0, 0]}
controller: {}
schedule:
  - {at: 0, action: swim, speed: 1.0}
output: {every: 10}
