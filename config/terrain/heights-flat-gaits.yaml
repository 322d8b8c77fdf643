# Ablation of "heights": the same terrain with the step-length library alone (the height axis off: flat gaits,
# the barriers in x and z alone).
base: heights.yaml
height_gaits: {folder: "", min: -0.2, max: 0.2, grid: "", masses: []}
