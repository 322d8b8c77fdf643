# Stress scenario "parameters": the paper's load, and each link's mass, inertia and COM position known to +-10 %
# (the 15 relative errors of the five links drawn independently, U[-0.1, 0.1] each).
base: ../experiment.yaml
uncertainty:
  links: {mass: 0.1, inertia: 0.1, com: 0.1}
