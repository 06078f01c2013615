# Exactly 1.0 body length per second at the lowest tail-beat frequency (issue 13): cruise.yaml's
# 25 cm fish in Taylor's water at its cruise command 0.6, open loop (the speed hold off), 16 s
# per trial (a slow beat settles late), tuning the frequency and depth of the swim map's cruise
# point and the body wave's phase lag. A real fish's gait at steady swimming (docs/water.md,
# Targets): stride 0.5-0.8 body lengths per beat, world-frame Strouhal number 0.2-0.4, tail
# excursion 0.1-0.3 body lengths, slip 0.6-0.85.
# fishsim tune config/tune/target_speed.yaml --out out/target_speed (docs/tuning.md)
scenario: ../scenarios/cruise.yaml
set: [simulation.duration=16, controller.speed_hold_gain=0]
parameters:
  - {path: controller.swim_map.2.1, min: 1.05, max: 3.5}  # frequency at command 0.6, Hz
  - {path: controller.swim_map.2.2, min: 0.2, max: 1.0}   # depth at command 0.6
  - {path: controller.phase_lag_deg, min: 30, max: 90}
objective:
  - {figure: mean_speed_bl_per_s, target: 1.0, weight: 100}
  - {minimize: tail_beat_frequency_hz, weight: 0.1}
constraints:
  - {figure: stride_length_bl, min: 0.5, max: 0.8}
  - {figure: strouhal_world, min: 0.2, max: 0.4}
  - {figure: tail_excursion_bl, min: 0.1, max: 0.3}
  - {figure: slip, min: 0.6, max: 0.85}
optimizer: {method: cmaes, sigma0: 0.3}
budget: 200
seed: 1
