# Contact scenario "mujoco-default": the paper's set on MuJoCo with MuJoCo's own contact defaults (solref
# [0.02, 1], solimp [0.9, 0.95, 0.001, 0.5, 2], friction 1): what a user who opens `rcbf model --mjcf` in MuJoCo
# without the project's `plant:` options gets. Run with `rcbf stress --scenario-dir config/contact`.
base: ../experiment.yaml
plant:
  kind: mujoco
  solref: [0.02, 1.0]
  solimp: [0.9, 0.95, 0.001, 0.5, 2]
  friction: 1.0
