# Touch-down scenario "corner-0.02-0.5": config/contact/corner-0.02-0.5.yaml with the library whose swing foot lands with no forward speed
# over the ground (gaits/touchdown) and its bounds; see paper.yaml here.
base: ../corner-0.02-0.5.yaml
gaits: [gaits/touchdown/rabbit_0.30.yaml, gaits/touchdown/rabbit_0.35.yaml, gaits/touchdown/rabbit_0.40.yaml,
        gaits/touchdown/rabbit_0.45.yaml, gaits/touchdown/rabbit_0.50.yaml, gaits/touchdown/rabbit_0.55.yaml,
        gaits/touchdown/rabbit_0.60.yaml]
bounds: config/bounds_touchdown.yaml
