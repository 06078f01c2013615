# Zigzag: cruise at speed 0.6 and turn 45 degrees left and right in turn, every 8 s.
fish: ../fish/tu.yaml
simulation: {dt: 0.002, duration: 40, integrator: semi-implicit}
water: {viscosity: 0.1, current: [0, 0, 0]}
controller: {}
schedule:
  - {at: 0, action: swim, speed: 0.6}
  - {at: 6, action: turn, direction: left, angle: 45}
  - {at: 14, action: turn, direction: right, angle: 45}
  - {at: 22, action: turn, direction: left, angle: 45}
  - {at: 30, action: turn, direction: right, angle: 45}
output: {every: 10}
