# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (8289ceb-dirty)
method: "control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds (Delta_1, Delta_2) fitted so that the worsening part of (true - nominal row) <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening Delta_1 / (1 - Delta_2), Delta_2 <= 0.900000; between the nominal 32 kg model and loaded models (7 loads 0..15 kg at the torso, position torso_com) over 48820 samples (every 5th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then 2 pass(es) of the robust CBF-CLF-QP with the bounds so far; the last 0.2 s before a failure left out (2 terrains per load, seeds from 1000); each step on its own gait and barrier window; margin 1.2"
load_max: 15
loads: [0, 2.5, 5, 7.5, 10, 12.5, 15]
load_position: torso_com
n_states: 48820
margin: 1.2
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 68.268033000218523
  delta_G_max: 0.76174628996933624
  barrier_delta1: [0.95819684281583828, 0, 0.098204644713783096]
  barrier_delta2: [0.0078165000000000005, 0.093311999999999992, 0.73507500000000014]
  constraint_delta1: [0, 0, 0]
  constraint_delta2: [0, 0, 0]
raw:
  delta_H_max: 56.890027500182107
  delta_G_max: 0.63478857497444685
  barrier_delta1: [0.79849736901319857, 0, 0.08183720392815258]
  barrier_delta2: [0.0065137500000000004, 0.077759999999999996, 0.61256250000000012]
  constraint_delta1: [0, 0, 0]
  constraint_delta2: [0, 0, 0]
