# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (c272333)
qp_kernel: avx2-fma
method: "control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds (Delta_1, Delta_2) fitted so that the worsening part of (true - nominal row) <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening Delta_1 / (1 - Delta_2), Delta_2 <= 0.900000; between the nominal 32 kg model and loaded models (7 loads 0..15 kg at the torso, position torso_com) over 47380 samples (every 5th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then 2 pass(es) of the robust CBF-CLF-QP with the bounds so far; the last 0.2 s before a failure left out (2 terrains per load, seeds from 1000); each step on its own gait and barrier window; margin 1.2"
load_max: 15
loads: [0, 2.5, 5, 7.5, 10, 12.5, 15]
load_position: torso_com
n_truths: 7
n_states: 47380
margin: lots
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 64.770196772466946
  delta_G_max: 0.73652591354556785
  barrier_delta1: [0.95819684280757933, 0, 0.080568694702131044]
  barrier_delta2: [0.0078165000000000005, 0.017037, 0.74596950000000017]
  constraint_delta1: [0, 0, 0]
  constraint_delta2: [0, 0, 0]
raw:
  delta_H_max: 53.975163977055786
  delta_G_max: 0.61377159462130659
  barrier_delta1: [0.79849736900631618, 0, 0.067140578918442537]
  barrier_delta2: [0.0065137500000000004, 0.0141975, 0.62164125000000015]
  constraint_delta1: [0, 0, 0]
  constraint_delta2: [0, 0, 0]
coverage:
  method: held-out draws of the declared set (never used by the fit), each walked by the robust controller with these bounds on its own terrain; per row the fraction of (sample, truth) pairs whose uncertainty exceeds the bound
  draws: 20
  samples: 25036
  rows:
    delta_H: {exceeded: 0, pairs: 25036, fraction: 0}
    delta_G: {exceeded: 0, pairs: 25036, fraction: 0}
    h1: {exceeded: 0, pairs: 25036, fraction: 0}
    h2: {exceeded: 0, pairs: 25036, fraction: 0}
    h3: {exceeded: 0, pairs: 25036, fraction: 0}
    normal: {exceeded: 0, pairs: 25036, fraction: 0}
    friction_fwd: {exceeded: 0, pairs: 25036, fraction: 0}
    friction_back: {exceeded: 0, pairs: 25036, fraction: 0}
