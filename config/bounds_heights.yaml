# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (e2a947f-dirty)
qp_kernel: avx2-fma
method: "control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds (Delta_1, Delta_2) fitted so that the worsening part of (true - nominal row) <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening Delta_1 / (1 - Delta_2), Delta_2 <= 0.900000; between the nominal 32 kg model and loaded models (7 loads 0..15 kg at the torso, position torso_com) over 79265 samples (every 5th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then 2 pass(es) of the robust CBF-CLF-QP with the bounds so far; the last 0.2 s before a failure left out (4 terrains per load, seeds from 1000); each step on its own gait and barrier window; margin 1.2"
load_max: 15
loads: [0, 2.5, 5, 7.5, 10, 12.5, 15]
load_position: torso_com
n_truths: 7
n_states: 79265
margin: 1.2
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 311.8719038371114
  delta_G_max: 1.2994933957771
  barrier_delta1: [4.9882402964499395, 8.6031718780592819, 1.6721195861389988]
  barrier_delta2: [0.050503500000000007, 0, 0.026594999999999997]
  constraint_delta1: [31.591677407323246, 5.1187366920820683, 23.767301994821562]
  constraint_delta2: [0, 0.022720500000000001, 0.19830150000000002]
raw:
  delta_H_max: 259.89325319759286
  delta_G_max: 1.0829111631475834
  barrier_delta1: [4.1568669137082832, 7.1693098983827355, 1.3934329884491656]
  barrier_delta2: [0.042086250000000006, 0, 0.022162499999999998]
  constraint_delta1: [26.326397839436041, 4.2656139100683905, 19.806084995684635]
  constraint_delta2: [0, 0.018933750000000003, 0.16525125000000002]
coverage:
  method: held-out draws of the declared set (never used by the fit), each walked by the robust controller with these bounds on its own terrain; per row the fraction of (sample, truth) pairs whose uncertainty exceeds the bound
  draws: 20
  samples: 27342
  rows:
    delta_H: {exceeded: 0, pairs: 27342, fraction: 0}
    delta_G: {exceeded: 0, pairs: 27342, fraction: 0}
    h1: {exceeded: 0, pairs: 27342, fraction: 0}
    h2: {exceeded: 0, pairs: 27342, fraction: 0}
    h3: {exceeded: 0, pairs: 27342, fraction: 0}
    normal: {exceeded: 0, pairs: 27342, fraction: 0}
    friction_fwd: {exceeded: 3, pairs: 27342, fraction: 0.00010972130787798991}
    friction_back: {exceeded: 0, pairs: 27342, fraction: 0}
