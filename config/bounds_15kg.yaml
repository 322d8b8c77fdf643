# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (7657a20-dirty)
method: control::estimateUncertainty (eqs. 24, 49-51) between the nominal 32 kg model and loaded models (7 loads 0..15 kg at the torso, position torso_com) over 1512 states (every 5th control sample) of walks with the CLF-QP (no footstep barriers), then the robust CBF-CLF-QP with the first-pass bounds, the last 0.2 s before a failure left out (2 terrains per load, seeds from 1000); barrier rows on each step's window; raw maxima times margin 1.2
load_max: 15
loads: [0, 2.5, 5, 7.5, 10, 12.5, 15]
load_position: torso_com
n_states: 1512
margin: 1.2
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 35.704545702001809
  delta_G_max: 0.41200190014154608
  barrier_delta1: [15.133237190229785, 7.1231647998861245, 16.0100637431538]
  barrier_delta2: [0.011327147283007655, 0.002525567128835515, 0.016733437358784898]
  constraint_delta1: [504.761809714609, 768.2657863363097, 665.68428180006663]
  constraint_delta2: [0.6408242551672696, 0.099898305583934602, 0.096277809827006414]
raw:
  delta_H_max: 29.75378808500151
  delta_G_max: 0.34333491678462175
  barrier_delta1: [12.611030991858154, 5.9359706665717704, 13.341719785961502]
  barrier_delta2: [0.0094392894025063789, 0.0021046392740295961, 0.013944531132320748]
  constraint_delta1: [420.63484142884084, 640.22148861359142, 554.73690150005552]
  constraint_delta2: [0.53402021263939137, 0.083248587986612166, 0.080231508189172018]
