# Cruise at speed 0.6, a 90 degree turn to the right at 8 s (schedule entry 1), then cruise on
# at the new heading. Under Tu's face law a 90 degree turn takes about 10 s (docs/gait.md).
fish: ../fish/tu.yaml
simulation: {dt: 0.002, duration: 30, integrator: semi-implicit}
water: {viscosity: 0.1, current: [0, 0, 0]}
controller: {}
schedule:
  - {at: 0, action: swim, speed: 0.6}
  - {at: 8, action: turn, direction: right, angle: 90}
output: {every: 10}
