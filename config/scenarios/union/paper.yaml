# Scenario "paper" with the bounds fitted for the union set (scenario "all": config/bounds/all.yaml).
base: ../paper.yaml
bounds: config/bounds/all.yaml
