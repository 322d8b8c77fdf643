# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (e4d74ab-dirty)
qp_kernel: avx2-fma
method: "control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds (Delta_1, Delta_2) fitted so that the worsening part of (true - nominal row) <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening Delta_1 / (1 - Delta_2), Delta_2 <= 0.900000; between the nominal 32 kg model and loaded models (7 loads 0..15 kg at the torso, position torso_com) over 52241 samples (every 5th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then 2 pass(es) of the robust CBF-CLF-QP with the bounds so far; the last 0.2 s before a failure left out (2 terrains per load, seeds from 1000); each step on its own gait and barrier window; margin 1.2"
load_max: 15
loads: [0, 2.5, 5, 7.5, 10, 12.5, 15]
load_position: torso_com
n_truths: 7
n_states: 52241
margin: 1.2
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 189.74147977239008
  delta_G_max: 1.4758038063757826
  barrier_delta1: [0, 0, 1.9943761733145924]
  barrier_delta2: [0.49522050000000001, 0.44711999999999996, 0.1000215]
  constraint_delta1: [12.462573856164084, 10.073125906090805, 0.32720522382570588]
  constraint_delta2: [0.021087000000000002, 0, 0.102627]
raw:
  delta_H_max: 158.11789981032507
  delta_G_max: 1.2298365053131521
  barrier_delta1: [0, 0, 1.6619801444288271]
  barrier_delta2: [0.41268375000000002, 0.37259999999999999, 0.083351250000000002]
  constraint_delta1: [10.385478213470071, 8.3942715884090049, 0.27267101985475489]
  constraint_delta2: [0.017572500000000001, 0, 0.085522500000000001]
coverage:
  method: held-out draws of the declared set (never used by the fit), each walked by the robust controller with these bounds on its own terrain; per row the fraction of (sample, truth) pairs whose uncertainty exceeds the bound
  draws: 20
  samples: 32965
  rows:
    delta_H: {exceeded: 0, pairs: 32965, fraction: 0}
    delta_G: {exceeded: 0, pairs: 32965, fraction: 0}
    h1: {exceeded: 2, pairs: 32965, fraction: 6.067040800849386e-05}
    h2: {exceeded: 0, pairs: 32965, fraction: 0}
    h3: {exceeded: 0, pairs: 32965, fraction: 0}
    normal: {exceeded: 1, pairs: 32965, fraction: 3.033520400424693e-05}
    friction_fwd: {exceeded: 1, pairs: 32965, fraction: 3.033520400424693e-05}
    friction_back: {exceeded: 0, pairs: 32965, fraction: 0}
