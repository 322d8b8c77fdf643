# Stress scenario "heavy": a 0-20 kg load at the torso COM.
base: ../experiment.yaml
uncertainty:
  load: {min: 0, max: 20}          # kg
