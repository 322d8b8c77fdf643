# Scenario "heavy" with bounds re-fitted for its own set: `rcbf bounds --config config/scenarios/heavy.yaml --out config/bounds/heavy.yaml`.
base: ../heavy.yaml
bounds: config/bounds/heavy.yaml
