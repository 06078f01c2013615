# Cruise, the shipped default (issue 11, docs/water.md): the 25 cm, 0.305 kg fish (tu_25cm.yaml)
# in fresh water in SI units, swimming at speed 0.6 (2 Hz) for 20 s and holding its heading.
# Water ("taylor"): Lighthill's reactive force with the slender-body added mass (beta 1) plus
# Taylor's resistive force per section: crossflow drag C_D 1.2 (a cylinder broadside) and the
# turbulent flat plate's friction x 2 (a swimming trout's thrust power is 2-3 x that of a
# turbulent plate of its length and area, Webb, Kostecki & Stevens 1984; the glide's drag
# coefficient then matches a coasting bluegill's; docs/water.md, Calibration). The body wave's
# phase lag is 50 degrees (110 in the lighthill_ scenarios): the slip U/V of a real fish (0.636).
# The other shipped scenarios start from this file (base: cruise.yaml). The same swim in
# Lighthill's water alone: lighthill_cruise.yaml; in Tu's original model: tu_cruise.yaml.
fish: ../fish/tu_25cm.yaml
# The Rosenbrock-W method at dt 8 ms: every gait figure of this scenario and of the one-fish ones
# built on it within 1.4 % of Tu's scheme at 62.5 us, at 2 x the implicit midpoint's step and
# 0.64 x its wall time end to end (docs/results.md, The Rosenbrock-W integrator).
simulation: {dt: 0.008, duration: 20, integrator: rosenbrock-w}
water:
  model: taylor
  density: 1000              # kg/m^3, fresh water (the fish is neutrally buoyant)
  kinematic_viscosity: 1.0e-6  # m^2/s, 20 C
  added_mass_beta: 1
  crossflow_drag: 1.2
  skin_friction: turbulent
  friction_factor: 2
  current: [0, 0, 0]
controller:
  phase_lag_deg: 50
  # Speed command -> [command, tail-beat Hz, depth, own phase lag in degrees (optional: else
  # phase_lag_deg)]: 1 Hz at 0.3, 2 Hz at 0.6 (cruise), 4 Hz at 1 (sprint.yaml) with less depth,
  # so that the stride stays 0.74-0.78 BL per beat. The slow points lag 20 degrees, the others
  # the shared 50 (35 read at command 0.45): a slip of 0.61 instead of 0.60 at command 0.45
  # (glide.yaml), 0.59 instead of 0.57 at 0.3 (docs/water.md, Calibration).
  swim_map: [[0, 0.8, 0, 20], [0.3, 1.0, 1, 20], [0.6, 2.0, 0.95], [1, 4.0, 0.6]]
  # Speed hold (docs/water.md, Start): the fish beats harder while it is slower than its
  # command's steady speed, as an accelerating fish does, and reaches 90 % of its cruise in
  # 1.1 s (5.1 s open loop). The targets are the open-loop steady speeds of this swim map
  # (fishsim gait-table config/scenarios/cruise.yaml --set controller.speed_hold_gain=0).
  speed_hold_gain: 0.5      # command per BL/s of speed error
  speed_hold_filter_s: 0.25
  speed_targets: [[0, 0], [0.1, 0.173], [0.2, 0.424], [0.3, 0.738], [0.45, 1.146], [0.6, 1.546], [0.8, 2.322], [1, 2.986]]
  # Routine turns (turn_left.yaml): the turn wave beats at 3 Hz, the front and middle segments
  # held bent, the tail biased fully to the turn side with a swing of 0.7, its depth eased in
  # over 0.25 s (half a beat), so that a turn is not a sprint (docs/water.md, Calibration).
  turn_ramp_s: 0.25
  turn_bend: 1
  turn_tail_bias: 1
  turn_tail_swing: 0.7
  turn_frequency_hz: 3
schedule:
  - {at: 0, action: swim, speed: 0.6}
# Fin law coefficient k = pi rho U at about the cruise speed, 0.3 m/s (pectoral_fin.h).
fins: {enabled: true, coefficient: 940}
output: {every: 5}         # a row every 40 ms
