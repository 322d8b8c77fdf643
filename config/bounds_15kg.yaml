# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (c1e80fb-dirty)
method: "control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds (Delta_1, Delta_2) fitted so that the worsening part of (true - nominal row) <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening Delta_1 / (1 - Delta_2), Delta_2 <= 0.900000; between the nominal 32 kg model and loaded models (7 loads 0..15 kg at the torso, position torso_com) over 44220 samples (every 5th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then 2 pass(es) of the robust CBF-CLF-QP with the bounds so far; the last 0.2 s before a failure left out (2 terrains per load, seeds from 1000); each step on its own gait and barrier window; margin 1.2"
load_max: 15
loads: [0, 2.5, 5, 7.5, 10, 12.5, 15]
load_position: torso_com
n_states: 44220
margin: 1.2
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 87.686989719284611
  delta_G_max: 0.96991588162079367
  barrier_delta1: [1.1572431931719775, 0, 0.60673097714592239]
  barrier_delta2: [0.018765, 0.032400000000000005, 0.27639900000000001]
  constraint_delta1: [19.498451354388088, 14.281334265778634, 2.9610125632133508]
  constraint_delta2: [0, 0, 0.16190550000000001]
raw:
  delta_H_max: 73.072491432737181
  delta_G_max: 0.80826323468399475
  barrier_delta1: [0.96436932764331462, 0, 0.50560914762160203]
  barrier_delta2: [0.015637500000000002, 0.027000000000000003, 0.23033250000000002]
  constraint_delta1: [16.248709461990074, 11.901111888148861, 2.4675104693444592]
  constraint_delta2: [0, 0, 0.13492125000000002]
