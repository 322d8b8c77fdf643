# Scenario "anywhere" with bounds re-fitted for its own set: `rcbf bounds --config config/scenarios/anywhere.yaml --out config/bounds/anywhere.yaml`.
base: ../anywhere.yaml
bounds: config/bounds/anywhere.yaml
