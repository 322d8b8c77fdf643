# Stress scenario "paper": the paper's experiment scaled to the robot (../experiment.yaml).
base: ../experiment.yaml
