# Scenario "wide" with the bounds fitted for the union set (scenario "all": config/bounds/all.yaml).
base: ../wide.yaml
bounds: config/bounds/all.yaml
