scenario: good.yaml
parameters:
  - {path: controller.phase_lag_deg, min: 30, max: 180, initial: 90}
