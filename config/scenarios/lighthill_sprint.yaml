# Sprint under Lighthill's reactive water (issue 6): swim at full speed (1.0, 3 Hz) for 20 s,
# holding the heading. Fish time scale 80, the implicit midpoint at dt 4 ms (every gait figure
# within 0.4 % of Tu's scheme at 62.5 us; Tu's scheme runs to 0.75 ms: docs/results.md), Tu's face law at mu 0.02 as the resistive part, added mass
# beta 0.5 at neutral density. Swim map: commands 0.3-1.0 beat the tail at 1-3 Hz, depth 1 to 0.9
# (docs/decisions.md).
fish: ../fish/tu_lighthill.yaml
simulation: {dt: 0.004, duration: 20, integrator: implicit-midpoint}
water: {model: lighthill, viscosity: 0.02, added_mass_beta: 0.5, density: 0, current: [0, 0, 0]}
controller:
  phase_lag_deg: 110
  swim_map: [[0, 0.8, 0], [0.3, 1.0, 1], [1, 3.0, 0.9]]
schedule:
  - {at: 0, action: swim, speed: 1.0}
fins: {enabled: true}
output: {every: 5}
