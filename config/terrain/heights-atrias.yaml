# Terrain scenario "heights-atrias": the discrete terrain of Nguyen et al.'s ATRIAS experiments scaled to RABBIT's
# 0.8 m legs: steps 0.30-0.65 m, tops changing by U[-0.20, 0.20] m from one stone to the next, the paper's load.
base: ../experiment.yaml
terrain:
  step_min: 0.30
  step_max: 0.65
  height: {min: -0.20, max: 0.20}
  drift_max: 0.6         # m, tops within +-0.6 m of the start stone (reflected): the floor 2 m down stays below them
# The step-height library designed for the load set's centre (10 kg at the torso COM; design margins |F/N| <= 0.5,
# torso pitch |q1| <= 0.6 rad, speed >= 0.3 m/s), each step the transition from the previous step's gait to the next
# one's, and the bounds fitted over `heights` (docs/results.md "Stones at different heights").
height_gaits: {folder: gaits/heights_grid/m10, min: -0.20, max: 0.10, transition: true,
               grid: gaits/heights_grid, masses: [0, 5, 10, 15, 20]}
# The adaptive controller: the step-height libraries of its load estimate (height_gaits.grid) and its estimated
# model in the rows.
adaptive: {estimated_model: true}
bounds: config/bounds_heights.yaml
# The robust CLF's slack weights (eqs. 42, 59) 1 instead of 100: after a change of rise the post-impact state is
# farther from the step's gait than on flat ground, and a CLF that gives way sooner leaves the contact rows their
# room (docs/results.md "Stones at different heights").
controller: {p1: 1, p2: 1}
