# Glide: cruise at speed 0.6 for 10 s, then relax every muscle and coast for 10 s.
fish: ../fish/tu.yaml
simulation: {dt: 0.002, duration: 20, integrator: semi-implicit}
water: {viscosity: 0.1, current: [0, 0, 0]}
controller: {}
schedule:
  - {at: 0, action: swim, speed: 0.6}
  - {at: 10, action: glide}
output: {every: 10}
