fish: ../fish/tu.yaml
simulation: {dt: 0.002, duration: 0.2, integrator: semi-implicit}
water: {viscosity: 0.1, current: [0, 0, 0]}
controller:
  cycle:
    frequency_hz: 2
    front_left: [0, 0, 0, 0]
    front_right: [0, 0, 0, 0]
    middle_left: [0, 0.5, 1, 0.5]
    middle_right: [1, 0.5, 0, 0.5]
    back_left: [0, 0.5, 1, 0.5]
    back_right: [1, 0.5, 0]
schedule:
  - {at: 0, action: cycle}
output: {every: 10}
