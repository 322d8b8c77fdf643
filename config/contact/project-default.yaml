# Contact scenario "project-default": the paper's set on MuJoCo at the project's own contact (the `plant:` defaults:
# solref [0.005, 1], friction 0.9), the contact the controllers were developed on. Run with
# `rcbf stress --scenario-dir config/contact`.
base: ../experiment.yaml
plant:
  kind: mujoco
