# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.
format: rcbf-bounds-1
version: 0.1.0 (2431fc5)
qp_kernel: avx2-fma
method: "control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds (Delta_1, Delta_2) fitted so that the worsening part of (true - nominal row) <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening Delta_1 / (1 - Delta_2), Delta_2 <= 0.900000; between the nominal 32 kg model and loaded models (7 loads 0..15 kg at the torso, position torso_com) over 53454 samples (every 5th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then 2 pass(es) of the robust CBF-CLF-QP with the bounds so far; the last 0.2 s before a failure left out (2 terrains per load, seeds from 1000); each step on its own gait and barrier window; margin 1.2"
load_max: 15
loads: [0, 2.5, 5, 7.5, 10, 12.5, 15]
load_position: torso_com
n_truths: 7
n_states: 53454
margin: 1.2
rows:
  barriers: [h1, h2, h3]
  constraints: [normal N >= 0.1 m g, F <= k_f N, -F <= k_f N]
bounds:
  delta_H_max: 70.322226607740987
  delta_G_max: 1.0946281828507562
  barrier_delta1: [0.19833114765976359, 0.16885055734365695, 2.7628332465003322]
  barrier_delta2: [0.19364400000000001, 0.55444500000000008, 0.081864000000000006]
  constraint_delta1: [0, 0, 0]
  constraint_delta2: [0, 0, 0]
raw:
  delta_H_max: 58.601855506450825
  delta_G_max: 0.91219015237563028
  barrier_delta1: [0.16527595638313633, 0.14070879778638079, 2.3023610387502771]
  barrier_delta2: [0.16137000000000001, 0.46203750000000005, 0.068220000000000003]
  constraint_delta1: [0, 0, 0]
  constraint_delta2: [0, 0, 0]
coverage:
  method: held-out draws of the declared set (never used by the fit), each walked by the robust controller with these bounds on its own terrain; per row the fraction of (sample, truth) pairs whose uncertainty exceeds the bound
  draws: 20
  samples: 28630
  rows:
    delta_H: {exceeded: 0, pairs: 28630, fraction: 0}
    delta_G: {exceeded: 0, pairs: 28630, fraction: 0}
    h1: {exceeded: 2, pairs: 28630, fraction: 6.9856793573174991e-05}
    h2: {exceeded: 0, pairs: 28630, fraction: 0}
    h3: {exceeded: 0, pairs: 28630, fraction: 0}
    normal: {exceeded: 0, pairs: 28630, fraction: 0}
    friction_fwd: {exceeded: 0, pairs: 28630, fraction: 0}
    friction_back: {exceeded: 0, pairs: 28630, fraction: 0}
