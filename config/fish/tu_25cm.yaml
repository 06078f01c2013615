# A 25 cm fish in SI units for Taylor's water (water.model: taylor): the body of tu_lighthill.yaml
# (docs/model.md section m's geometry, masses and constants, time scale s = 80) at a stated real
# size.
# Lengths: the nodes are in Tu's units (the body is 26 long, nose at x = 0) and body_length
# scales them about the nose to 0.25 m. Masses: Tu's 107.03 units scaled by
# mu = 0.00284886 kg per unit, so that the body (skin volume 342.99 units^3 = 3.0491e-4 m^3 at
# this size, `fishsim info`) is neutrally buoyant in fresh water (1000 kg/m^3): 0.3049 kg in all.
# Constants: stiffness (N/m = kg/s^2) and damping (N s/m = kg/s) are Tu's x mu, so that with
# the same time scale the body moves as tu_lighthill's does (the ratios k/m and gamma/m, which
# set its motion, are Tu's). The shape is Tu's: deep and wide for a real fish (depth and width
# 0.23 L; skin volume 0.0195 L^3 against a trout's 0.011 L^3; wetted area 0.53 L^2).
# Two additions to Tu's body, for the fast-start (docs/water.md, C-start):
# - Fin rays: four cross units from ring 4 past the peduncle ring to the far edge of the tail
#   fin (its top nodes 13, 14 to the fin's lower tip 22, its bottom nodes 15, 16 to the upper
#   tip 21), as Tu's cross units brace every other gap diagonally. They stand for the caudal
#   fin's rays, which a real fish stiffens through its hypural plate; without them the fin,
#   hung on the small ring 5 alone, folds through that ring like a hinge in any strong stroke.
#   They are the last four units, so the muscles' unit indices are Tu's.
# - Fast fibres: a C-start recruits the white muscle of the whole myotome, which shortens the
#   muscle units to fast_contracted_ratio (0.5) of their natural length; swimming and turning
#   keep Tu's 0.75 (contracted_ratio) on the red fibres.
# Units: metres, kilograms, seconds; force in newtons.
# Frame: x forward, y up, z to the fish's right (the fish's left is -z).
# nodes: [x, y, z, mass (kg)]; units: [i, j, class]; muscles: [unit, segment, side];
# faces: corners counter-clockwise seen from outside; rings: [top-right, top-left, bottom-left,
# bottom-right].
name: tu_25cm
# Calibrated in Taylor's water (docs/water.md): the shipped default scenarios (cruise.yaml and
# those built on it): Tu's scheme at dt 0.5 ms (every gait figure within 0.4 % of 62.5 us), the
# implicit midpoint at 4 ms (within 0.5 %), the Rosenbrock-W method at 8 ms (within 1.4 %;
# docs/results.md).
calibration: {water_model: taylor, dt: 0.0005, midpoint_dt: 0.004, rosenbrock_w_dt: 0.008}
time_scale: 80
body_length: 0.25
contracted_ratio: 0.75
fast_contracted_ratio: 0.5
classes:
  cross: {stiffness: 0.108257, damping: 0.000284886}
  muscle: {stiffness: 0.0797682, damping: 0.000284886}
  other: {stiffness: 0.0854659, damping: 0.000284886}
nodes:
  - [0, 0, 0, 0.00313375]
  - [-5, 2, 2, 0.0188025]
  - [-5, 2, -2, 0.0188025]
  - [-5, -2, -2, 0.0188025]
  - [-5, -2, 2, 0.0188025]
  - [-10, 3, 3, 0.0313375]
  - [-10, 3, -3, 0.0313375]
  - [-10, -3, -3, 0.0313375]
  - [-10, -3, 3, 0.0313375]
  - [-15, 2, 2, 0.0188025]
  - [-15, 2, -2, 0.0188025]
  - [-15, -2, -2, 0.0188025]
  - [-15, -2, 2, 0.0188025]
  - [-20, 1, 1, 0.00313375]
  - [-20, 1, -1, 0.00313375]
  - [-20, -1, -1, 0.00313375]
  - [-20, -1, 1, 0.00313375]
  - [-22, 0.8, 0.8, 0.00313375]
  - [-22, 0.8, -0.8, 0.00313375]
  - [-22, -0.8, -0.8, 0.00313375]
  - [-22, -0.8, 0.8, 0.00313375]
  - [-26, 3, 0, 0.000470063]
  - [-26, -3, 0, 0.000470063]
units:
  - [0, 1, other]
  - [0, 2, other]
  - [0, 3, other]
  - [0, 4, other]
  - [1, 2, other]
  - [2, 3, other]
  - [3, 4, other]
  - [4, 1, other]
  - [1, 3, cross]
  - [2, 4, cross]
  - [5, 6, other]
  - [6, 7, other]
  - [7, 8, other]
  - [8, 5, other]
  - [5, 7, cross]
  - [6, 8, cross]
  - [9, 10, other]
  - [10, 11, other]
  - [11, 12, other]
  - [12, 9, other]
  - [9, 11, cross]
  - [10, 12, cross]
  - [13, 14, other]
  - [14, 15, other]
  - [15, 16, other]
  - [16, 13, other]
  - [13, 15, cross]
  - [14, 16, cross]
  - [17, 18, other]
  - [18, 19, other]
  - [19, 20, other]
  - [20, 17, other]
  - [17, 19, cross]
  - [18, 20, cross]
  - [1, 5, muscle]
  - [2, 6, muscle]
  - [3, 7, muscle]
  - [4, 8, muscle]
  - [1, 6, cross]
  - [2, 5, cross]
  - [2, 7, cross]
  - [3, 6, cross]
  - [3, 8, cross]
  - [4, 7, cross]
  - [4, 5, cross]
  - [1, 8, cross]
  - [5, 9, muscle]
  - [6, 10, muscle]
  - [7, 11, muscle]
  - [8, 12, muscle]
  - [5, 10, cross]
  - [6, 9, cross]
  - [6, 11, cross]
  - [7, 10, cross]
  - [7, 12, cross]
  - [8, 11, cross]
  - [8, 9, cross]
  - [5, 12, cross]
  - [9, 13, muscle]
  - [10, 14, muscle]
  - [11, 15, muscle]
  - [12, 16, muscle]
  - [9, 14, cross]
  - [10, 13, cross]
  - [10, 15, cross]
  - [11, 14, cross]
  - [11, 16, cross]
  - [12, 15, cross]
  - [12, 13, cross]
  - [9, 16, cross]
  - [13, 17, other]
  - [14, 18, other]
  - [15, 19, other]
  - [16, 20, other]
  - [13, 18, cross]
  - [14, 17, cross]
  - [14, 19, cross]
  - [15, 18, cross]
  - [15, 20, cross]
  - [16, 19, cross]
  - [16, 17, cross]
  - [13, 20, cross]
  - [17, 21, other]
  - [18, 21, other]
  - [19, 22, other]
  - [20, 22, other]
  - [21, 22, other]
  - [17, 22, cross]
  - [20, 21, cross]
  - [18, 22, cross]
  - [19, 21, cross]
  # fin rays: ring 4 to the far edge of the tail fin
  - [13, 22, cross]
  - [14, 22, cross]
  - [15, 21, cross]
  - [16, 21, cross]
muscles:
  - [34, front, right]
  - [35, front, left]
  - [36, front, left]
  - [37, front, right]
  - [46, middle, right]
  - [47, middle, left]
  - [48, middle, left]
  - [49, middle, right]
  - [58, back, right]
  - [59, back, left]
  - [60, back, left]
  - [61, back, right]
faces:
  - [0, 2, 1]
  - [0, 3, 2]
  - [0, 4, 3]
  - [0, 1, 4]
  - [1, 2, 6, 5]
  - [2, 3, 7, 6]
  - [3, 4, 8, 7]
  - [4, 1, 5, 8]
  - [5, 6, 10, 9]
  - [6, 7, 11, 10]
  - [7, 8, 12, 11]
  - [8, 5, 9, 12]
  - [9, 10, 14, 13]
  - [10, 11, 15, 14]
  - [11, 12, 16, 15]
  - [12, 9, 13, 16]
  - [13, 14, 18, 17]
  - [14, 15, 19, 18]
  - [15, 16, 20, 19]
  - [16, 13, 17, 20]
  - [17, 18, 21]
  - [19, 20, 22]
  - [18, 19, 22, 21]
  - [20, 17, 21, 22]
rings:
  - [1, 2, 3, 4]
  - [5, 6, 7, 8]
  - [9, 10, 11, 12]
  - [13, 14, 15, 16]
  - [17, 18, 19, 20]
nose: 0
tail: [21, 22]
