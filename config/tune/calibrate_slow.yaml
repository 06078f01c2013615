# Calibration by tuning (issue 13): regenerate the slow point of cruise.yaml's swim map (the
# frequency and depth at command 0.3; hand-set 1 Hz and depth 1; glide.yaml's cruise at 0.45
# reads between it and the cruise point), open loop (the speed hold off), for the speed the
# hand-set point gives (0.738 body lengths/s, cruise.yaml's speed_targets at 0.3) at the least
# muscle effort, with a real fish's gait at steady swimming: stride 0.5-0.8 body lengths per
# beat, world-frame Strouhal number 0.2-0.4, tail excursion 0.1-0.3 body lengths, slip 0.6-0.85
# (docs/water.md, Targets); the point's own 20 degree lag. 20 s trials: a slow beat settles
# late. docs/tuning.md, Calibration by tuning, has the figures (measured with the earlier 50
# degree lag and target 0.672).
#   fishsim tune config/tune/calibrate_slow.yaml --out out/calibrate_slow
scenario: ../scenarios/cruise.yaml
set: [simulation.duration=20, controller.speed_hold_gain=0, schedule.0.speed=0.3]
parameters:
  - {path: controller.swim_map.1.1, min: 0.6, max: 1.8}   # frequency at command 0.3, Hz
  - {path: controller.swim_map.1.2, min: 0.4, max: 1.0}   # depth at command 0.3
objective:
  - {figure: mean_speed_bl_per_s, target: 0.738, weight: 20}
  - {minimize: effort, weight: 1}
constraints:
  - {figure: stride_length_bl, min: 0.5, max: 0.8}
  - {figure: strouhal_world, min: 0.2, max: 0.4}
  - {figure: tail_excursion_bl, min: 0.1, max: 0.3}
  - {figure: slip, min: 0.6, max: 0.85}
optimizer: {method: cmaes, sigma0: 0.3}
budget: 60
seed: 1
