# Glide under Lighthill's reactive water: cruise at speed 0.6 (1.86 Hz) for 10 s, then relax
# every muscle and coast for 10 s (the pectoral fins keep balancing). Same fish, water and swim
# map as lighthill_cruise.yaml; Tu's model: tu_glide.yaml.
fish: ../fish/tu_lighthill.yaml
simulation: {dt: 0.004, duration: 20, integrator: implicit-midpoint}
water: {model: lighthill, viscosity: 0.02, added_mass_beta: 0.5, density: 0, current: [0, 0, 0]}
controller:
  phase_lag_deg: 110
  swim_map: [[0, 0.8, 0], [0.3, 1.0, 1], [1, 3.0, 0.9]]
schedule:
  - {at: 0, action: swim, speed: 0.6}
  - {at: 10, action: glide}
fins: {enabled: true}
output: {every: 5}
