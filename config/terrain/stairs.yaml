# Terrain scenario "stairs": five steps up by 0.10 m, then five down (steps of 0.45 m), the paper's load.
base: ../experiment.yaml
terrain: {kind: stairs, rise: 0.10, up: 5}
# The step-height library designed for the load set's centre (10 kg at the torso COM; |F/N| <= 0.5 design margin)
# and the bounds fitted over this terrain (docs/results.md "Stones at different heights").
height_gaits: {folder: gaits/heights_10kg, min: -0.15, max: 0.10}
bounds: config/bounds_heights.yaml
