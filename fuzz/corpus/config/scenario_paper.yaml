# Stress scenario "paper": the paper's set (5-15 kg at the torso COM, steps 0.35-0.55 m), the shipped bounds.
# A scenario is an experiment config (docs/experiment.md): `base` names the config it overrides key by key.
base: ../experiment.yaml
