# Loaded-stance scenario "corner-0.02-2": config/contact/touchdown/corner-0.02-2.yaml with the QP's normal-force row at 0.6 m g instead of
# the paper's 0.15 (docs/results.md "Contact the controllers were not tuned on": on a stiff contact MuJoCo holds the
# foot at a depth proportional to its load, a few micrometres at solref [0.002, 0.5], so a foot the gait unloads
# towards the end of the step leaves the ground). Run with `rcbf stress --scenario-dir config/contact/loaded`.
base: ../touchdown/corner-0.02-2.yaml
controller:
  contact_normal_min: 0.6  # QP row N >= 0.6 m g (failure at 0.1)
