# The stress scenario config/scenarios/parameters.yaml (rigid plant) with the library whose swing foot lands with no forward
# speed over the ground (gaits/touchdown) and its bounds (config/contact/touchdown/paper.yaml): the touch-down
# library on the sets the project's library was measured on. Run with
# `rcbf stress --scenario-dir config/contact/touchdown-rigid`.
base: ../../scenarios/parameters.yaml
gaits: [gaits/touchdown/rabbit_0.30.yaml, gaits/touchdown/rabbit_0.35.yaml, gaits/touchdown/rabbit_0.40.yaml,
        gaits/touchdown/rabbit_0.45.yaml, gaits/touchdown/rabbit_0.50.yaml, gaits/touchdown/rabbit_0.55.yaml,
        gaits/touchdown/rabbit_0.60.yaml]
bounds: config/bounds_touchdown.yaml
