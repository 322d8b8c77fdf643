# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (635a951)
qp_kernel: avx2-fma
method: "control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds (Delta_1, Delta_2) fitted so that the worsening part of (true - nominal row) <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening Delta_1 / (1 - Delta_2), Delta_2 <= 0.900000; between the nominal 32 kg model and loaded models (7 loads 0..7 kg at the torso, position torso_com) over 60947 samples (every 5th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then 2 pass(es) of the robust CBF-CLF-QP with the bounds so far; the last 0.2 s before a failure left out (2 terrains per load, seeds from 1000); each step on its own gait and barrier window; margin 1.2"
load_max: 7
loads: [0, 1.1666666666666667, 2.3333333333333335, 3.5, 4.666666666666667, 5.833333333333333, 7]
load_position: torso_com
n_truths: 7
n_states: 60947
margin: 1.2
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 181.12738386648371
  delta_G_max: 0.60383853322089009
  barrier_delta1: [3.1027660389258354, 0, 1.314930379561994]
  barrier_delta2: [0.041283, 0.23735700000000001, 0.17034299999999999]
  constraint_delta1: [7.6727414994881338, 36.107407743621103, 8.413760566650037]
  constraint_delta2: [0.38353500000000007, 0.16194600000000001, 0.28158299999999997]
raw:
  delta_H_max: 150.93948655540311
  delta_G_max: 0.50319877768407506
  barrier_delta1: [2.5856383657715294, 0, 1.0957753163016617]
  barrier_delta2: [0.034402500000000003, 0.19779750000000001, 0.14195250000000001]
  constraint_delta1: [6.393951249573445, 30.089506453017584, 7.0114671388750311]
  constraint_delta2: [0.31961250000000008, 0.13495500000000002, 0.23465249999999999]
coverage:
  method: held-out draws of the declared set (never used by the fit), each walked by the robust controller with these bounds on its own terrain; per row the fraction of (sample, truth) pairs whose uncertainty exceeds the bound
  draws: 20
  samples: 27597
  rows:
    delta_H: {exceeded: 0, pairs: 27597, fraction: 0}
    delta_G: {exceeded: 0, pairs: 27597, fraction: 0}
    h1: {exceeded: 0, pairs: 27597, fraction: 0}
    h2: {exceeded: 0, pairs: 27597, fraction: 0}
    h3: {exceeded: 1, pairs: 27597, fraction: 3.6235822734355186e-05}
    normal: {exceeded: 0, pairs: 27597, fraction: 0}
    friction_fwd: {exceeded: 0, pairs: 27597, fraction: 0}
    friction_back: {exceeded: 0, pairs: 27597, fraction: 0}
