fish: ../fish/tu.yaml
simulation: {dt: 0.002, duration: 0.2, integrator: semi-implicit}
water: {viscosity: 0.1, current: [0, 0, 0]}
defaults: &b {phase_lag_deg: 90}
controller: {<<: *b}
schedule:
  - {at: 0, action: swim, speed: 0.6}
output: {every: 10}
