# Scenario "paper" with bounds fitted for its own set: the shipped ones (`rcbf bounds --out config/bounds_15kg.yaml`).
base: ../paper.yaml
