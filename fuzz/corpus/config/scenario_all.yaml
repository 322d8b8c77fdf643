# Stress scenario "all": heavy + anywhere + parameters + wide at once.
base: ../experiment.yaml
uncertainty:
  load: {min: 0, max: 20}             # kg
  load_position: {min: 0, max: 0.63}  # m from the hip
  links: {mass: 0.1, inertia: 0.1, com: 0.1}
  terrain: {stones: 10, step_min: 0.30, step_max: 0.60, width: 0.05}
