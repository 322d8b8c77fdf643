# Scenario "anywhere" with the bounds fitted for the union set (scenario "all": config/bounds/all.yaml).
base: ../anywhere.yaml
bounds: config/bounds/all.yaml
