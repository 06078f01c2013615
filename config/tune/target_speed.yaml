# Exactly 1.0 body length per second at the lowest tail-beat frequency (issue 13): lighthill_cruise.yaml's
# fish at speed command 1.0, 8 s per trial, tuning the frequency and depth of the swim map's
# command-1.0 point and the phase lag. A fish's gait: tail amplitude at most 0.3 body lengths,
# Strouhal number within 0.2-0.4.
# fishsim tune config/tune/target_speed.yaml --out out/target_speed (docs/tuning.md)
scenario: ../scenarios/lighthill_cruise.yaml
set: [simulation.duration=8, schedule.0.speed=1.0]
parameters:
  - {path: controller.swim_map.2.1, min: 0.5, max: 4.0}   # frequency at command 1.0, Hz
  - {path: controller.swim_map.2.2, min: 0.2, max: 1.0}   # depth at command 1.0
  - {path: controller.phase_lag_deg, min: 30, max: 180}
objective:
  - {figure: mean_speed_bl_per_s, target: 1.0, weight: 100}
  - {minimize: tail_beat_frequency_hz, weight: 0.1}
constraints:
  - {figure: tail_beat_amplitude_bl, max: 0.3}
  - {figure: strouhal, min: 0.2, max: 0.4}
optimizer: {method: cmaes, sigma0: 0.3}
budget: 200
seed: 1
