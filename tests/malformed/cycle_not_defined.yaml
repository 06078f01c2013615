fish: ../fish/tu.yaml
simulation: {dt: 0.002, duration: 0.2, integrator: semi-implicit}
water: {viscosity: 0.1, current: [0, 0, 0]}
controller: {phase_lag_deg: 60}
schedule:
  - {at: 0, action: swim, speed: 0.5}
  - {at: 0.1, action: cycle}
output: {every: 10}
