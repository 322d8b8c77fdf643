# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (f177bb0)
qp_kernel: avx2-fma
method: "control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds (Delta_1, Delta_2) fitted so that the worsening part of (true - nominal row) <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening Delta_1 / (1 - Delta_2), Delta_2 <= 0.900000; between the nominal 32 kg model and loaded models (7 loads 0..15 kg at the torso, position torso_com) over 71680 samples (every 5th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then 2 pass(es) of the robust CBF-CLF-QP with the bounds so far; the last 0.2 s before a failure left out (4 terrains per load, seeds from 1000); each step on its own gait and barrier window; margin 1.2"
load_max: 15
loads: [0, 2.5, 5, 7.5, 10, 12.5, 15]
load_position: torso_com
n_truths: 7
n_states: 71680
margin: 1.2
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 134.30267558576634
  delta_G_max: 1.6232699579523007
  barrier_delta1: [1.1109511858267835, 0, 0.60093665360109938]
  barrier_delta2: [0.018009000000000001, 0.17188200000000003, 0.26842050000000006]
  constraint_delta1: [29.302125432304717, 15.725833498179384, 2.2083181146413176]
  constraint_delta2: [0, 0, 0.22939199999999998]
raw:
  delta_H_max: 111.91889632147196
  delta_G_max: 1.3527249649602506
  barrier_delta1: [0.92579265485565299, 0, 0.50078054466758282]
  barrier_delta2: [0.0150075, 0.14323500000000003, 0.22368375000000004]
  constraint_delta1: [24.418437860253931, 13.10486124848282, 1.8402650955344315]
  constraint_delta2: [0, 0, 0.19116]
coverage:
  method: held-out draws of the declared set (never used by the fit), each walked by the robust controller with these bounds on its own terrain; per row the fraction of (sample, truth) pairs whose uncertainty exceeds the bound
  draws: 20
  samples: 12668
  rows:
    delta_H: {exceeded: 0, pairs: 12668, fraction: 0}
    delta_G: {exceeded: 0, pairs: 12668, fraction: 0}
    h1: {exceeded: 1, pairs: 12668, fraction: 7.8939059046416164e-05}
    h2: {exceeded: 0, pairs: 12668, fraction: 0}
    h3: {exceeded: 0, pairs: 12668, fraction: 0}
    normal: {exceeded: 0, pairs: 12668, fraction: 0}
    friction_fwd: {exceeded: 0, pairs: 12668, fraction: 0}
    friction_back: {exceeded: 2, pairs: 12668, fraction: 0.00015787811809283233}
