# MuJoCo scenario "stairs-pull": `stairs` on MuJoCo with heights-pull.yaml's gaits and QP row.
base: stairs.yaml
height_gaits: {folder: gaits/heights_grid_pull/m10, min: -0.15, grid: gaits/heights_grid_pull}
controller: {contact_pull_mass: 100}
