# Scenario "wide" with bounds re-fitted for its own set: `rcbf bounds --config config/scenarios/wide.yaml --out config/bounds/wide.yaml`.
base: ../wide.yaml
bounds: config/bounds/wide.yaml
