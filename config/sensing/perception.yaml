# Sensing scenario "perception": each previewed stone's centre off by U[-2, 2] cm (drawn per stone and run); the
# true stone from the landing on it (docs/sensing.md). The paper's load set and terrain otherwise.
base: ../experiment.yaml
sensing:
  perception: {x: 0.02, z: 0.01}
