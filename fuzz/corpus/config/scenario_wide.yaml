# Stress scenario "wide": the paper's load on steps U[0.30, 0.60] m (the span of the gait library).
base: ../experiment.yaml
uncertainty:
  terrain: {stones: 10, step_min: 0.30, step_max: 0.60, width: 0.05}
