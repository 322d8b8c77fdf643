# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (c272333)
qp_kernel: avx2-fma
method: "control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds (Delta_1, Delta_2) fitted so that the worsening part of (true - nominal row) <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening Delta_1 / (1 - Delta_2), Delta_2 <= 0.900000; between the nominal 32 kg model and loaded models (7 loads 0..20 kg at the torso, position U[0.000000, 0.630000] on a grid of 3 positions, link errors U[-e, e] with e = (mass 0.1, inertia 0.1, com 0.1) drawn per truth, plus 8 random draws of the set; 58 truths with the mirrors of the asymmetric ones) over 91947 samples (every 5th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then 2 pass(es) of the robust CBF-CLF-QP with the bounds so far; the last 0.2 s before a failure left out (2 terrains per load, seeds from 1000); each step on its own gait and barrier window; margin 1.2"
load_max: 20
loads: [0, 3.3333333333333335, 6.666666666666667, 10, 13.333333333333334, 16.666666666666668, 20]
load_position: U[0.000000, 0.630000]
link_errors: {mass: 0.10000000000000001, inertia: 0.10000000000000001, com: 0.10000000000000001}
n_truths: 58
n_states: 91947
margin: 1.2
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 216.41655815585844
  delta_G_max: 2.8385784992830447
  barrier_delta1: [7.9952625968459898, 5.8835215011810096, 2.8150514770020085]
  barrier_delta2: [0.3580605, 0.32098950000000009, 0.50345549999999994]
  constraint_delta1: [194.63528618931841, 149.24419709840751, 123.24520356663818]
  constraint_delta2: [0, 0, 0]
raw:
  delta_H_max: 180.34713179654869
  delta_G_max: 2.3654820827358707
  barrier_delta1: [6.6627188307049918, 4.9029345843175083, 2.3458762308350072]
  barrier_delta2: [0.29838375, 0.26749125000000007, 0.41954625000000001]
  constraint_delta1: [162.19607182443201, 124.37016424867292, 102.70433630553183]
  constraint_delta2: [0, 0, 0]
coverage:
  method: held-out draws of the declared set (never used by the fit), each walked by the robust controller with these bounds on its own terrain; per row the fraction of (sample, truth) pairs whose uncertainty exceeds the bound
  draws: 20
  samples: 3722
  rows:
    delta_H: {exceeded: 0, pairs: 3722, fraction: 0}
    delta_G: {exceeded: 0, pairs: 3722, fraction: 0}
    h1: {exceeded: 0, pairs: 3722, fraction: 0}
    h2: {exceeded: 0, pairs: 3722, fraction: 0}
    h3: {exceeded: 0, pairs: 3722, fraction: 0}
    normal: {exceeded: 0, pairs: 3722, fraction: 0}
    friction_fwd: {exceeded: 0, pairs: 3722, fraction: 0}
    friction_back: {exceeded: 0, pairs: 3722, fraction: 0}
