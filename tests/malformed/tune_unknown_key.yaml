scenario: good.yaml
parameters:
  - {path: controller.phase_lag_deg, min: 30, max: 180, initial: 90}
objective:
  - {figure: mean_speed_bl_per_s, target: 1.0}
budgett: 10
