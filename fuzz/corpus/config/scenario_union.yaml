# Scenario "all" with the bounds fitted for the union set (scenario "all": config/bounds/all.yaml).
base: ../all.yaml
bounds: config/bounds/all.yaml
