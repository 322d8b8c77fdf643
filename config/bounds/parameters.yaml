# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (c272333)
qp_kernel: avx2-fma
method: "control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds (Delta_1, Delta_2) fitted so that the worsening part of (true - nominal row) <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening Delta_1 / (1 - Delta_2), Delta_2 <= 0.900000; between the nominal 32 kg model and loaded models (7 loads 0..15 kg at the torso, position torso_com on a grid of 1 positions, link errors U[-e, e] with e = (mass 0.1, inertia 0.1, com 0.1) drawn per truth, plus 8 random draws of the set; 30 truths with the mirrors of the asymmetric ones) over 95744 samples (every 5th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then 2 pass(es) of the robust CBF-CLF-QP with the bounds so far; the last 0.2 s before a failure left out (2 terrains per load, seeds from 1000); each step on its own gait and barrier window; margin 1.2"
load_max: 15
loads: [0, 2.5, 5, 7.5, 10, 12.5, 15]
load_position: torso_com
link_errors: {mass: 0.10000000000000001, inertia: 0.10000000000000001, com: 0.10000000000000001}
n_truths: 30
n_states: 95744
margin: 1.2
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 66.716775861591202
  delta_G_max: 0.98144853131437071
  barrier_delta1: [2.6022308354034411, 2.2802480440954653, 1.3241796044987291]
  barrier_delta2: [0.0171585, 0.12962699999999999, 0.06178949999999999]
  constraint_delta1: [20.957865363136388, 35.16535130628592, 20.223367490752032]
  constraint_delta2: [0.067918500000000007, 0, 0.078840000000000007]
raw:
  delta_H_max: 55.597313217992671
  delta_G_max: 0.81787377609530898
  barrier_delta1: [2.1685256961695343, 1.9002067034128878, 1.1034830037489409]
  barrier_delta2: [0.014298750000000001, 0.10802250000000001, 0.051491249999999995]
  constraint_delta1: [17.464887802613656, 29.304459421904937, 16.852806242293362]
  constraint_delta2: [0.056598750000000003, 0, 0.065700000000000008]
coverage:
  method: held-out draws of the declared set (never used by the fit), each walked by the robust controller with these bounds on its own terrain; per row the fraction of (sample, truth) pairs whose uncertainty exceeds the bound
  draws: 20
  samples: 25531
  rows:
    delta_H: {exceeded: 0, pairs: 25531, fraction: 0}
    delta_G: {exceeded: 0, pairs: 25531, fraction: 0}
    h1: {exceeded: 0, pairs: 25531, fraction: 0}
    h2: {exceeded: 0, pairs: 25531, fraction: 0}
    h3: {exceeded: 0, pairs: 25531, fraction: 0}
    normal: {exceeded: 0, pairs: 25531, fraction: 0}
    friction_fwd: {exceeded: 0, pairs: 25531, fraction: 0}
    friction_back: {exceeded: 0, pairs: 25531, fraction: 0}
