# Touch-down scenario "paper": the paper's set on the rigid plant, each step tracking the library whose swing foot
# lands with no forward speed over the ground (gaits/touchdown, `rcbf gait library --touchdown-forward 0`), with
# the bounds fitted for it (config/bounds_touchdown.yaml, `rcbf bounds --config config/contact/touchdown/paper.yaml
# --load-max 15 --out config/bounds_touchdown.yaml`). The controllers are the paper's; the adaptive controller's
# gaits stay the grid's (gaits/grid). Run with `rcbf stress --scenario-dir config/contact/touchdown`.
base: ../../scenarios/paper.yaml
gaits: [gaits/touchdown/rabbit_0.30.yaml, gaits/touchdown/rabbit_0.35.yaml, gaits/touchdown/rabbit_0.40.yaml,
        gaits/touchdown/rabbit_0.45.yaml, gaits/touchdown/rabbit_0.50.yaml, gaits/touchdown/rabbit_0.55.yaml,
        gaits/touchdown/rabbit_0.60.yaml]
bounds: config/bounds_touchdown.yaml
