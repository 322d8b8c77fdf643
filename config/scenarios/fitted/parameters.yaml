# Scenario "parameters" with bounds re-fitted for its own set: `rcbf bounds --config config/scenarios/parameters.yaml --out config/bounds/parameters.yaml`.
base: ../parameters.yaml
bounds: config/bounds/parameters.yaml
