# Contact scenario "contact": the paper's set on MuJoCo, each run on a contact drawn from the declared range
# (docs/experiment.md "Uncertainty set"): time constant U[0.002, 0.02] s (2 ms is 4 MuJoCo steps of 0.5 ms; 20 ms
# is MuJoCo's own default), damping ratio U[0.5, 2] (0.5 bounces, 2 is overdamped), friction U[0.6, 1.2]. The
# controllers were not tuned on any of it (they were on solref [0.005, 1], friction 0.9). Run with
# `rcbf stress --scenario-dir config/contact`.
base: ../experiment.yaml
plant:
  kind: mujoco
uncertainty:
  contact:
    time_constant: {min: 0.002, max: 0.02}  # s, solref[0]
    damping_ratio: {min: 0.5, max: 2.0}     # solref[1]
    friction: {min: 0.6, max: 1.2}          # Coulomb mu of foot on ground
