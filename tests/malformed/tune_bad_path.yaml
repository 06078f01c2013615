scenario: good.yaml
parameters:
  - {path: controller.phase_lag_degrees, min: 30, max: 180}
objective:
  - {figure: mean_speed_bl_per_s, target: 1.0}
