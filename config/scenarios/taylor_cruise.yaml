# Cruise in Taylor's water (issue 11, docs/water.md): the 25 cm, 0.305 kg fish (tu_25cm.yaml) in
# fresh water in SI units, swimming at speed 0.6 (1.86 Hz) for 20 s and holding its heading.
# Water: Lighthill's reactive force with the slender-body added mass (beta 1) plus Taylor's
# resistive force per section: crossflow drag C_D 1.2 (a cylinder broadside) and laminar
# flat-plate friction x 3 (the coasting bluegill's drag coefficient on wetted area, 0.015 at
# Re 4e4, is 2.3 x the laminar plate's; docs/water.md, Calibration). The body wave's phase lag
# is 60 degrees (110 in the lighthill scenarios): the slip U/V of a real fish (0.65).
fish: ../fish/tu_25cm.yaml
simulation: {dt: 0.00025, duration: 20, integrator: semi-implicit}
water:
  model: taylor
  density: 1000              # kg/m^3, fresh water (the fish is neutrally buoyant)
  kinematic_viscosity: 1.0e-6  # m^2/s, 20 C
  added_mass_beta: 1
  crossflow_drag: 1.2
  skin_friction: laminar
  friction_factor: 3
  current: [0, 0, 0]
controller:
  phase_lag_deg: 60
  swim_map: [[0, 0.8, 0], [0.3, 1.0, 1], [1, 3.0, 0.9]]
  # Speed hold (docs/water.md, Start): the fish beats harder while it is slower than its
  # command's steady speed, as an accelerating fish does, and reaches 90 % of its cruise in
  # 1.4 s (6.8 s open loop). The targets are the open-loop steady speeds of this swim map
  # (fishsim gait-table config/scenarios/taylor_cruise.yaml --set controller.speed_hold_gain=0).
  speed_hold_gain: 0.5      # command per BL/s of speed error
  speed_hold_filter_s: 0.25
  speed_targets: [[0, 0], [0.1, 0.115], [0.2, 0.307], [0.3, 0.593], [0.45, 0.982], [0.6, 1.449], [0.8, 2.273], [1, 3.470]]
schedule:
  - {at: 0, action: swim, speed: 0.6}
# Fin law coefficient k = pi rho U at about the cruise speed, 0.3 m/s (pectoral_fin.h).
fins: {enabled: true, coefficient: 940}
output: {every: 40}
