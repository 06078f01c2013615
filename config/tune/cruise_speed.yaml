# Fastest cruise for the least muscle effort (issue 13): lighthill_cruise.yaml's fish in Lighthill's water
# at speed command 0.6, 8 s per trial. Tuned: the swim map's frequencies and depths at commands
# 0.3 and 1.0 (command 0.6 interpolates between them) and the phase lag. The gait must stay a
# fish's: tail amplitude at most 0.3 body lengths, Strouhal number within 0.2-0.4.
# fishsim tune config/tune/cruise_speed.yaml --out out/cruise_speed (docs/tuning.md)
scenario: ../scenarios/lighthill_cruise.yaml
set: [simulation.duration=8]
parameters:
  - {path: controller.swim_map.1.1, min: 0.5, max: 2.0}   # frequency at command 0.3, Hz
  - {path: controller.swim_map.1.2, min: 0.3, max: 1.0}   # depth at command 0.3
  - {path: controller.swim_map.2.1, min: 2.0, max: 5.0}   # frequency at command 1.0, Hz
  - {path: controller.swim_map.2.2, min: 0.3, max: 1.0}   # depth at command 1.0
  - {path: controller.phase_lag_deg, min: 30, max: 180}
objective:
  - {maximize: mean_speed_bl_per_s}
  - {minimize: effort, weight: 2}
constraints:
  - {figure: tail_beat_amplitude_bl, max: 0.3}
  - {figure: strouhal, min: 0.2, max: 0.4}
optimizer: {method: cmaes, sigma0: 0.3}
budget: 240
seed: 1
