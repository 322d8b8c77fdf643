# MuJoCo scenario "heights-pull": `heights` on MuJoCo with the step-height libraries whose stance foot keeps
# N >= 200 kg a_c (a_c the stance foot's velocity-product acceleration, the pull that lifts a turning stance leg's foot
# off MuJoCo's soft contact: docs/mujoco.md "A turning stance leg on the soft contact") and lands without forward speed
# (gaits/heights_grid_pull: `rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-count 8
# --step-spacing 0.05 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --friction 0.5
# --torso-max 0.6 --speed-min 0.3 --reach-r1 0.5 --contact-pull-mass 200 --touchdown-forward 0 --loads 0,5,10,15,20`,
# two cells of m10 re-optimised, feasibility.txt), heights down to -0.15 m (the band full in every load), and the QP's
# normal row N >= 0.15 m g + 100 kg a_c(x). An experiment, not a met target (docs/results.md).
base: heights.yaml
height_gaits: {folder: gaits/heights_grid_pull/m10, min: -0.15, grid: gaits/heights_grid_pull}
controller: {contact_pull_mass: 100}
