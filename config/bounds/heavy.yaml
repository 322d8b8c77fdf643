# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (c272333)
qp_kernel: avx2-fma
method: "control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds (Delta_1, Delta_2) fitted so that the worsening part of (true - nominal row) <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening Delta_1 / (1 - Delta_2), Delta_2 <= 0.900000; between the nominal 32 kg model and loaded models (7 loads 0..20 kg at the torso, position torso_com) over 43338 samples (every 5th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then 2 pass(es) of the robust CBF-CLF-QP with the bounds so far; the last 0.2 s before a failure left out (2 terrains per load, seeds from 1000); each step on its own gait and barrier window; margin 1.2"
load_max: 20
loads: [0, 3.3333333333333335, 6.666666666666667, 10, 13.333333333333334, 16.666666666666668, 20]
load_position: torso_com
n_truths: 7
n_states: 43338
margin: 1.2
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 82.91380391626906
  delta_G_max: 0.9342687935624624
  barrier_delta1: [1.0554948088711444, 0, 0.077902938365403823]
  barrier_delta2: [0.1195695, 0.042282, 0.82082700000000008]
  constraint_delta1: [15.968117358603472, 12.320454839423178, 0]
  constraint_delta2: [0, 0, 0.15985350000000001]
raw:
  delta_H_max: 69.094836596890886
  delta_G_max: 0.77855732796871868
  barrier_delta1: [0.8795790073926204, 0, 0.064919115304503186]
  barrier_delta2: [0.099641250000000001, 0.035235000000000002, 0.68402250000000009]
  constraint_delta1: [13.306764465502894, 10.267045699519315, 0]
  constraint_delta2: [0, 0, 0.13321125]
coverage:
  method: held-out draws of the declared set (never used by the fit), each walked by the robust controller with these bounds on its own terrain; per row the fraction of (sample, truth) pairs whose uncertainty exceeds the bound
  draws: 20
  samples: 25791
  rows:
    delta_H: {exceeded: 0, pairs: 25791, fraction: 0}
    delta_G: {exceeded: 0, pairs: 25791, fraction: 0}
    h1: {exceeded: 0, pairs: 25791, fraction: 0}
    h2: {exceeded: 0, pairs: 25791, fraction: 0}
    h3: {exceeded: 0, pairs: 25791, fraction: 0}
    normal: {exceeded: 0, pairs: 25791, fraction: 0}
    friction_fwd: {exceeded: 0, pairs: 25791, fraction: 0}
    friction_back: {exceeded: 0, pairs: 25791, fraction: 0}
