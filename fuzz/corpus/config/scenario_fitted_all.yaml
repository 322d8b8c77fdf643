# Scenario "all" with bounds re-fitted for its own set: `rcbf bounds --config config/scenarios/all.yaml --out config/bounds/all.yaml`.
base: ../all.yaml
bounds: config/bounds/all.yaml
