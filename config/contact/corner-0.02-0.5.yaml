# Contact scenario "corner-0.02-0.5": the paper's set on MuJoCo with the contact time constant 0.02 s and damping ratio 0.5
# (a corner of the contact set of "contact"; the friction stays the project's 0.9). Run with
# `rcbf stress --scenario-dir config/contact`.
base: ../experiment.yaml
plant:
  kind: mujoco
  solref: [0.02, 0.5]
