# Calibration by tuning (issue 13): regenerate the sprint point of cruise.yaml's swim map (the
# frequency and depth at command 1, sprint.yaml's; hand-set 4 Hz and 0.6), open loop (the speed
# hold off), for the speed the hand-set point gives (2.986 body lengths/s, cruise.yaml's
# speed_targets at 1) at the least muscle effort, with a real fish's gait at steady swimming:
# stride 0.5-0.8 body lengths per beat, world-frame Strouhal number 0.2-0.4, tail excursion
# 0.1-0.3 body lengths, slip 0.6-0.85 (docs/water.md, Targets). The phase lag stays the shipped
# 50 degrees (calibrate_cruise.yaml tunes it at cruise; to check another lag at the sprint, add
# controller.phase_lag_deg=LAG to set). docs/tuning.md, Calibration by tuning, has the figures.
#   fishsim tune config/tune/calibrate_sprint.yaml --out out/calibrate_sprint
scenario: ../scenarios/sprint.yaml
set: [simulation.duration=12, controller.speed_hold_gain=0]
parameters:
  - {path: controller.swim_map.3.1, min: 2.5, max: 5.0}   # frequency at command 1, Hz
  - {path: controller.swim_map.3.2, min: 0.3, max: 1.0}   # depth at command 1
objective:
  - {figure: mean_speed_bl_per_s, target: 2.986, weight: 20}
  - {minimize: effort, weight: 1}
constraints:
  - {figure: stride_length_bl, min: 0.5, max: 0.8}
  - {figure: strouhal_world, min: 0.2, max: 0.4}
  - {figure: tail_excursion_bl, min: 0.1, max: 0.3}
  - {figure: slip, min: 0.6, max: 0.85}
optimizer: {method: cmaes, sigma0: 0.3}
budget: 80
seed: 1
