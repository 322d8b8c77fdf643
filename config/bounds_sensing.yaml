# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (19ab03e-dirty)
qp_kernel: avx2-fma
method: "control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds (Delta_1, Delta_2) fitted so that the worsening part of (true - nominal row) <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening Delta_1 / (1 - Delta_2), Delta_2 <= 0.900000; between the nominal 32 kg model and loaded models (7 loads 0..15 kg at the torso, position torso_com) over 28895 samples (every 5th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then 2 pass(es) of the robust CBF-CLF-QP with the bounds so far; the last 0.2 s before a failure left out (2 terrains per load, seeds from 1000); each step on its own gait and barrier window; margin 1.2"
load_max: 15
loads: [0, 2.5, 5, 7.5, 10, 12.5, 15]
load_position: torso_com
n_truths: 7
n_states: 28895
margin: 1.2
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 57.754030021453879
  delta_G_max: 0.7145330091517984
  barrier_delta1: [0, 0, 0.18990019237773029]
  barrier_delta2: [0.44328600000000001, 0.90000000000000002, 0.67845600000000006]
  constraint_delta1: [9.894260940739743, 24.328162260537738, 92.367167499797119]
  constraint_delta2: [0.90000000000000002, 0.90000000000000002, 0.90000000000000002]
raw:
  delta_H_max: 48.128358351211567
  delta_G_max: 0.59544417429316532
  barrier_delta1: [0, 0, 0.15825016031477523]
  barrier_delta2: [0.36940500000000004, 0.83623500000000006, 0.5653800000000001]
  constraint_delta1: [8.2452174506164528, 20.273468550448115, 76.972639583164266]
  constraint_delta2: [0.81634499999999999, 0.90000000000000002, 0.80786250000000004]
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
