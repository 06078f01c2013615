# A routine 180 degree left turn in Taylor's water (docs/water.md): cruise at speed 0.6, turn
# at 8 s. The turn's wave beats at 3 Hz (the swim's is 1.86) with the tail biased fully to the
# turn side and a swing of 0.7, so the turn is not a sprint: the speed during it stays within
# 0.5-1.1 x the speed before it (docs/water.md, Calibration).
# Same fish, water and swim as taylor_cruise.yaml; the turn controller of turn_left.yaml
# otherwise.
fish: ../fish/tu_25cm.yaml
simulation: {dt: 0.00025, duration: 18, integrator: semi-implicit}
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
  turn_bend: 1
  turn_tail_bias: 1
  turn_tail_swing: 0.7
  turn_frequency_hz: 3
schedule:
  - {at: 0, action: swim, speed: 0.6}
  - {at: 8, action: turn, direction: left, angle: 180}
# Fin law coefficient k = pi rho U at about the cruise speed, 0.3 m/s (pectoral_fin.h).
fins: {enabled: true, coefficient: 940}
output: {every: 40}
