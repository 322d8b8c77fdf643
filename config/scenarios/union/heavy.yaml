# Scenario "heavy" with the bounds fitted for the union set (scenario "all": config/bounds/all.yaml).
base: ../heavy.yaml
bounds: config/bounds/all.yaml
