# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (0007b52)
qp_kernel: avx2-fma
method: "control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds (Delta_1, Delta_2) fitted so that the worsening part of (true - nominal row) <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening Delta_1 / (1 - Delta_2), Delta_2 <= 0.900000; between the nominal 32 kg model and loaded models (7 loads 0..15 kg at the torso, position torso_com) over 29083 samples (every 5th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then 2 pass(es) of the robust CBF-CLF-QP with the bounds so far; the last 0.2 s before a failure left out (2 terrains per load, seeds from 1000); each step on its own gait and barrier window; margin 1.2"
load_max: 15
loads: [0, 2.5, 5, 7.5, 10, 12.5, 15]
load_position: torso_com
n_truths: 7
n_states: 29083
margin: 1.2
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 58.085954258528517
  delta_G_max: 0.71948066669840327
  barrier_delta1: [0, 0, 0.1998938032384798]
  barrier_delta2: [0.40868550000000003, 0.42453450000000004, 0.67228650000000001]
  constraint_delta1: [13.545385060582024, 36.799619000750631, 42.241864583285356]
  constraint_delta2: [0.90000000000000002, 0.90000000000000002, 0.90000000000000002]
raw:
  delta_H_max: 48.404961882107102
  delta_G_max: 0.59956722224866943
  barrier_delta1: [0, 0, 0.16657816936539985]
  barrier_delta2: [0.34057125000000005, 0.35377875000000003, 0.56023875000000001]
  constraint_delta1: [11.287820883818354, 30.666349167292196, 35.201553819404467]
  constraint_delta2: [0.85137750000000001, 0.90000000000000002, 0.90000000000000002]
coverage:
  method: held-out draws of the declared set (never used by the fit), each walked by the robust controller with these bounds on its own terrain; per row the fraction of (sample, truth) pairs whose uncertainty exceeds the bound
  draws: 20
  samples: 0
  rows:
    delta_H: {exceeded: 0, pairs: 0, fraction: 0}
    delta_G: {exceeded: 0, pairs: 0, fraction: 0}
    h1: {exceeded: 0, pairs: 0, fraction: 0}
    h2: {exceeded: 0, pairs: 0, fraction: 0}
    h3: {exceeded: 0, pairs: 0, fraction: 0}
    normal: {exceeded: 0, pairs: 0, fraction: 0}
    friction_fwd: {exceeded: 0, pairs: 0, fraction: 0}
    friction_back: {exceeded: 0, pairs: 0, fraction: 0}
