# Fastest cruise for the least muscle effort (issue 13): cruise.yaml's 25 cm fish in Taylor's
# water at its cruise command 0.6, open loop (the speed hold off, so that the speed is the swim
# map's own), 12 s per trial. Tuned: the frequency and depth of the swim map's cruise point
# (command 0.6; the hand-set 2 Hz and 0.95) and the body wave's phase lag (50 degrees). The gait
# must stay a real fish's at steady cruise (docs/water.md, Targets): stride 0.5-0.8 body lengths
# per beat, Strouhal number 0.2-0.4 from the tail tip's world-frame excursion, that excursion
# 0.1-0.3 body lengths, slip 0.6-0.85.
# fishsim tune config/tune/cruise_speed.yaml --out out/cruise_speed (docs/tuning.md)
scenario: ../scenarios/cruise.yaml
set: [simulation.duration=12, controller.speed_hold_gain=0]
parameters:
  - {path: controller.swim_map.2.1, min: 1.2, max: 3.5}   # frequency at command 0.6, Hz
  - {path: controller.swim_map.2.2, min: 0.5, max: 1.0}   # depth at command 0.6
  - {path: controller.phase_lag_deg, min: 30, max: 90}
objective:
  - {maximize: mean_speed_bl_per_s}
  - {minimize: effort, weight: 2}
constraints:
  - {figure: stride_length_bl, min: 0.5, max: 0.8}
  - {figure: strouhal_world, min: 0.2, max: 0.4}
  - {figure: tail_excursion_bl, min: 0.1, max: 0.3}
  - {figure: slip, min: 0.6, max: 0.85}
optimizer: {method: cmaes, sigma0: 0.3}
budget: 240
seed: 1
