# Scenario "parameters" with the bounds fitted for the union set (scenario "all": config/bounds/all.yaml).
base: ../parameters.yaml
bounds: config/bounds/all.yaml
