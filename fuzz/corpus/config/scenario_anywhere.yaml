# Stress scenario "anywhere": the paper's 5-15 kg load anywhere on the torso, U[0, 0.63] m from the hip.
base: ../experiment.yaml
uncertainty:
  load: {min: 5, max: 15}          # kg
  load_position: {min: 0, max: 0.63}  # m from the hip (0.63 m = the torso length, models/rabbit.yaml)
