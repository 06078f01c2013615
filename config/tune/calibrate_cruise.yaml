# Calibration by tuning (issue 13): regenerate the cruise point of cruise.yaml's swim map (the
# frequency and depth at command 0.6) and the body wave's phase lag, open loop (the speed hold
# off, so that the steady speed is the swim map's own), for the cruise speed the hand-set values
# give (1.55 body lengths/s) at the least muscle effort, with a real fish's gait at steady
# cruise: stride 0.5-0.8 body lengths per beat, Strouhal number 0.2-0.4 from the tail tip's
# world-frame excursion, that excursion 0.1-0.3 body lengths, slip 0.6-0.85 (docs/water.md,
# Targets). docs/tuning.md, Calibration by tuning, compares the result with the hand-set 2 Hz,
# depth 0.95 and 50 degrees. The lag is the shared one (phase_lag_deg), which every swim-map
# point without a lag of its own uses (the cruise and sprint points; the slow points have
# 20): calibrate_sprint.yaml checks the sprint point at it.
#   fishsim tune config/tune/calibrate_cruise.yaml --out out/calibrate_cruise
scenario: ../scenarios/cruise.yaml
set: [simulation.duration=12, controller.speed_hold_gain=0]
parameters:
  - {path: controller.swim_map.2.1, min: 1.2, max: 3.0}   # frequency at command 0.6, Hz
  - {path: controller.swim_map.2.2, min: 0.5, max: 1.0}   # depth at command 0.6
  - {path: controller.phase_lag_deg, min: 30, max: 90}
objective:
  - {figure: mean_speed_bl_per_s, target: 1.55, weight: 20}
  - {minimize: effort, weight: 1}
constraints:
  - {figure: stride_length_bl, min: 0.5, max: 0.8}
  - {figure: strouhal_world, min: 0.2, max: 0.4}
  - {figure: tail_excursion_bl, min: 0.1, max: 0.3}
  - {figure: slip, min: 0.6, max: 0.85}
optimizer: {method: cmaes, sigma0: 0.3}
budget: 120
seed: 1
