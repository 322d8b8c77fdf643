# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (c272333)
qp_kernel: avx2-fma
method: "control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds (Delta_1, Delta_2) fitted so that the worsening part of (true - nominal row) <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening Delta_1 / (1 - Delta_2), Delta_2 <= 0.900000; between the nominal 32 kg model and loaded models (7 loads 0..15 kg at the torso, position U[0.000000, 0.630000] on a grid of 3 positions, link errors U[-e, e] with e = (mass 0, inertia 0, com 0) drawn per truth, plus 8 random draws of the set; 29 truths with the mirrors of the asymmetric ones) over 194078 samples (every 5th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then 2 pass(es) of the robust CBF-CLF-QP with the bounds so far; the last 0.2 s before a failure left out (2 terrains per load, seeds from 1000); each step on its own gait and barrier window; margin 1.2"
load_max: 15
loads: [0, 2.5, 5, 7.5, 10, 12.5, 15]
load_position: U[0.000000, 0.630000]
n_truths: 29
n_states: 194078
margin: 1.2
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 110.11190576183124
  delta_G_max: 1.9138875974695444
  barrier_delta1: [2.9097319303410112, 0.75815889860464736, 1.5355254542017069]
  barrier_delta2: [0.22446449999999998, 0.114885, 0.076909500000000006]
  constraint_delta1: [0, 6.9913118246910004, 0]
  constraint_delta2: [0.076666500000000012, 0.0065475000000000012, 0.104949]
raw:
  delta_H_max: 91.759921468192701
  delta_G_max: 1.5949063312246203
  barrier_delta1: [2.4247766086175093, 0.63179908217053948, 1.2796045451680891]
  barrier_delta2: [0.18705374999999999, 0.095737500000000003, 0.064091250000000002]
  constraint_delta1: [0, 5.8260931872425008, 0]
  constraint_delta2: [0.063888750000000008, 0.005456250000000001, 0.087457500000000007]
coverage:
  method: held-out draws of the declared set (never used by the fit), each walked by the robust controller with these bounds on its own terrain; per row the fraction of (sample, truth) pairs whose uncertainty exceeds the bound
  draws: 20
  samples: 18329
  rows:
    delta_H: {exceeded: 0, pairs: 18329, fraction: 0}
    delta_G: {exceeded: 0, pairs: 18329, fraction: 0}
    h1: {exceeded: 0, pairs: 18329, fraction: 0}
    h2: {exceeded: 0, pairs: 18329, fraction: 0}
    h3: {exceeded: 0, pairs: 18329, fraction: 0}
    normal: {exceeded: 0, pairs: 18329, fraction: 0}
    friction_fwd: {exceeded: 0, pairs: 18329, fraction: 0}
    friction_back: {exceeded: 0, pairs: 18329, fraction: 0}
