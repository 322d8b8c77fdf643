# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (c272333)
qp_kernel: avx2-fma
method: "control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds (Delta_1, Delta_2) fitted so that the worsening part of (true - nominal row) <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening Delta_1 / (1 - Delta_2), Delta_2 <= 0.900000; between the nominal 32 kg model and loaded models (7 loads 0..15 kg at the torso, position torso_com) over 42799 samples (every 5th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then 2 pass(es) of the robust CBF-CLF-QP with the bounds so far; the last 0.2 s before a failure left out (2 terrains per load, seeds from 1000); each step on its own gait and barrier window; margin 1.2"
load_max: 15
loads: [0, 2.5, 5, 7.5, 10, 12.5, 15]
load_position: torso_com
n_truths: 7
n_states: 42799
margin: 1.2
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 79.117304473424582
  delta_G_max: 1.1422756977810962
  barrier_delta1: [0.92502140112583298, 0, 1.0484228334933505]
  barrier_delta2: [0.034519500000000002, 0.078408000000000005, 0.014553]
  constraint_delta1: [0.59882544568997831, 10.357198570922906, 6.9762030174098379]
  constraint_delta2: [0.1243215, 0, 0.051718499999999994]
raw:
  delta_H_max: 65.931087061187156
  delta_G_max: 0.95189641481758014
  barrier_delta1: [0.77085116760486083, 0, 0.8736856945777921]
  barrier_delta2: [0.028766250000000004, 0.065340000000000009, 0.012127500000000001]
  constraint_delta1: [0.49902120474164857, 8.6309988091024223, 5.8135025145081984]
  constraint_delta2: [0.10360125000000001, 0, 0.043098749999999998]
coverage:
  method: held-out draws of the declared set (never used by the fit), each walked by the robust controller with these bounds on its own terrain; per row the fraction of (sample, truth) pairs whose uncertainty exceeds the bound
  draws: 20
  samples: 22481
  rows:
    delta_H: {exceeded: 0, pairs: 22481, fraction: 0}
    delta_G: {exceeded: 0, pairs: 22481, fraction: 0}
    h1: {exceeded: 0, pairs: 22481, fraction: 0}
    h2: {exceeded: 0, pairs: 22481, fraction: 0}
    h3: {exceeded: 0, pairs: 22481, fraction: 0}
    normal: {exceeded: 0, pairs: 22481, fraction: 0}
    friction_fwd: {exceeded: 1, pairs: 22481, fraction: 4.4482007028157108e-05}
    friction_back: {exceeded: 1, pairs: 22481, fraction: 4.4482007028157108e-05}
